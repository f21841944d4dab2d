#include "run.hpp"

#include "atomic_file.hpp"
#include "solver/simulation.hpp"
#include "vtu_writer.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

#ifndef SEDISPH_GIT_REVISION
#define SEDISPH_GIT_REVISION "unknown"
#endif

namespace sedisph::io {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

std::string git_revision() {
    return SEDISPH_GIT_REVISION;
}

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
    g_signal.store(sig);
}

std::string num(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string json_string(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            o += '\\';
        o += c;
    }
    return o + "\"";
}

std::string hms(double s) {
    if (!std::isfinite(s) || s < 0)
        return "--:--";
    const long t = std::lround(s);
    char buf[32];
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

long peak_rss_bytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss * 1024L;
}

/// Prepare the run folder: refuse to clobber anything that is not an earlier run.
void prepare_folder(const fs::path& dir, bool overwrite) {
    if (fs::exists(dir)) {
        if (!fs::is_directory(dir))
            throw WriteError(dir.string() + " exists and is not a folder");
        const bool empty = fs::is_empty(dir);
        const bool is_run = fs::exists(dir / "run.pvd") || fs::exists(dir / "scene.resolved.toml");
        if (!empty && !overwrite)
            throw WriteError("run folder " + dir.string() +
                             " already exists and is not empty; pass --overwrite to replace "
                             "an earlier run, or choose another -o");
        if (!empty && !is_run)
            throw WriteError("refusing to overwrite " + dir.string() +
                             ": it does not look like a run folder (no run.pvd)");
        if (!empty) {
            for (const char* name : {"run.pvd", "scene.resolved.toml", "log.csv", "summary.json"})
                fs::remove(dir / name);
            fs::remove_all(dir / "frames");
        }
    }
    std::error_code ec;
    fs::create_directories(dir / "frames", ec);
    if (ec)
        throw WriteError("cannot create run folder " + dir.string() + ": " + ec.message());
}

} // namespace

int run_scene(const LoadedScene& loaded, const RunOptions& opt) {
    const int threads =
        opt.threads > 0 ? opt.threads : static_cast<int>(tbb::info::default_concurrency());
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));

    // Everything that can reject the input happens before the folder is touched.
    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(loaded.spec);
    } catch (const GeometryError& e) {
        try {
            build_checked(loaded); // rethrows as a located SceneError
        } catch (const SceneError& se) {
            std::cerr << "error: " << se.what() << "\n";
            return exit_bad_input;
        }
        std::cerr << "error: " << loaded.path << ": " << e.what() << "\n";
        return exit_bad_input;
    }
    SceneSpec resolved = loaded.spec;
    resolved.wall_spacing = sim->built().wall_spacing;
    if (resolved.boundary == BoundaryKind::dynamic)
        resolved.wall_layers = sim->built().wall_layers;
    if (resolved.boundary == BoundaryKind::repulsive)
        resolved.still_water_level = sim->built().still_water_level;

    const fs::path dir = opt.out_dir;
    try {
        prepare_folder(dir, opt.overwrite);
        write_text_atomically(dir / "scene.resolved.toml", resolved_toml(resolved, git_revision()));
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_io;
    }

    g_signal.store(0);
    auto old_int = std::signal(SIGINT, on_signal);
    auto old_term = std::signal(SIGTERM, on_signal);

    const SceneSpec& sc = sim->scene();
    const bool tty = !opt.quiet && isatty(STDOUT_FILENO);
    std::vector<std::pair<double, std::string>> frames;
    std::ostringstream log;
    log << "time,dt,dt_limit,step,fluid_particles,removed,kinetic_energy,max_speed,total_mass,"
           "min_density_ratio,max_density_ratio,wall_seconds\n";
    const auto t_start = clock_type::now();
    double output_seconds = 0;
    std::map<std::string, long> limit_counts;
    auto wall = [&] { return std::chrono::duration<double>(clock_type::now() - t_start).count(); };

    auto write_log_line = [&] {
        const Diagnostics d = sim->diagnostics();
        log << num(sim->time()) << "," << num(sim->last_dt()) << ","
            << (sim->steps() ? to_string(sim->last_limit()) : "none") << "," << sim->steps() << ","
            << sim->fluid_count() << "," << sim->removed() << "," << num(d.kinetic_energy) << ","
            << num(d.max_speed) << "," << num(d.total_mass) << "," << num(d.min_density_ratio)
            << "," << num(d.max_density_ratio) << "," << num(wall()) << "\n";
        write_text_atomically(dir / "log.csv", log.str());
    };
    auto write_frame = [&] {
        const auto t0 = clock_type::now();
        char name[64];
        std::snprintf(name, sizeof name, "frames/particles_%06zu.vtu", frames.size());
        write_vtu(dir / name, sim->particles(), sc, {sim->time(), sc.fields, sc.compress});
        frames.emplace_back(sim->time(), name);
        write_pvd(dir / "run.pvd", frames);
        output_seconds += std::chrono::duration<double>(clock_type::now() - t0).count();
    };

    std::string status = "completed";
    int code = exit_ok;
    std::string fault_message;
    double particle_steps = 0;
    try {
        write_frame();
        write_log_line();
        const real interval = sc.output_interval;
        const real log_interval = sc.log_interval > 0 ? sc.log_interval : interval;
        long next_frame = 1;
        long next_log = 1;
        const real eps_t = 1e-9 * interval;
        auto last_print = clock_type::now();
        if (!opt.quiet && !tty)
            std::cout << "sedisph: " << sc.name << ": " << sim->particles().size() << " particles ("
                      << sim->built().fluid_count << " fluid), to t = " << sc.end_time
                      << " s, output every " << interval << " s -> " << dir.string() << std::endl;
        while (sim->time() < sc.end_time - eps_t) {
            const real t_frame =
                std::min<real>(static_cast<real>(next_frame) * interval, sc.end_time);
            const real t_log = static_cast<real>(next_log) * log_interval;
            const real t_target = std::min(t_frame, t_log);
            sim->step(t_target - sim->time());
            particle_steps += static_cast<double>(sim->particles().size());
            ++limit_counts[to_string(sim->last_limit())];
            const bool at_frame = sim->time() >= t_frame - eps_t;
            const bool at_log = sim->time() >= t_log - eps_t;
            if (at_frame || at_log) {
                if (auto f = sim->check_state()) {
                    std::ostringstream o;
                    o << "non-finite or invalid " << f->quantity << " = " << f->value
                      << " on particle id " << f->id << " at (" << f->position.x << ", "
                      << f->position.y << ") at t = " << sim->time() << " s, step " << sim->steps()
                      << "; the last valid frame is kept";
                    throw SimulationFault(o.str());
                }
            }
            if (at_frame) {
                write_frame();
                ++next_frame;
            }
            if (at_log || at_frame) {
                write_log_line();
                while (static_cast<real>(next_log) * log_interval <= sim->time() + eps_t)
                    ++next_log;
            }
            if (at_frame && !opt.quiet && !tty)
                std::cout << "t = " << num(sim->time()) << " s  step " << sim->steps() << "  dt "
                          << sim->last_dt() << " s (" << to_string(sim->last_limit()) << ")  "
                          << "frame " << frames.size() - 1 << "  wall " << hms(wall()) << std::endl;
            if (tty && (clock_type::now() - last_print > std::chrono::milliseconds(200) ||
                        sim->time() >= sc.end_time - eps_t)) {
                last_print = clock_type::now();
                const double frac = sim->time() / sc.end_time;
                const double w = wall();
                const int bar = static_cast<int>(frac * 30);
                std::printf("\r t = %.4f / %.4f s [%-30s] %5.1f%%  %.0f steps/s  ETA %s   ",
                            sim->time(), sc.end_time,
                            std::string(static_cast<std::size_t>(bar), '#').c_str(), 100 * frac,
                            static_cast<double>(sim->steps()) / std::max(w, 1e-9),
                            hms(frac > 0 ? w * (1 - frac) / frac : NAN).c_str());
                std::fflush(stdout);
            }
            if (int sig = g_signal.load()) {
                if (!at_frame)
                    write_frame();
                write_log_line();
                status = std::string("interrupted by signal ") + std::to_string(sig);
                code = exit_interrupted;
                break;
            }
        }
    } catch (const SimulationFault& e) {
        status = "fault";
        fault_message = e.what();
        code = exit_fault;
    } catch (const WriteError& e) {
        status = "write_error";
        fault_message = e.what();
        code = exit_io;
    }
    if (tty)
        std::printf("\n");
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);

    const double wall_s = wall();
    const double psps = particle_steps / std::max(wall_s, 1e-12);
    std::ostringstream js;
    js << "{\n  \"scene\": " << json_string(sc.name) << ",\n  \"status\": " << json_string(status)
       << ",\n  \"message\": " << json_string(fault_message)
       << ",\n  \"git_revision\": " << json_string(git_revision())
       << ",\n  \"particles\": " << sim->particles().size()
       << ",\n  \"fluid_particles\": " << sim->fluid_count()
       << ",\n  \"wall_particles\": " << sim->built().wall_count
       << ",\n  \"removed_particles\": " << sim->removed() << ",\n  \"steps\": " << sim->steps()
       << ",\n  \"simulated_time\": " << num(sim->time()) << ",\n  \"frames\": " << frames.size()
       << ",\n  \"wall_seconds\": " << num(wall_s)
       << ",\n  \"output_seconds\": " << num(output_seconds)
       << ",\n  \"output_fraction\": " << num(output_seconds / std::max(wall_s, 1e-12))
       << ",\n  \"threads\": " << threads << ",\n  \"particle_steps_per_second\": " << num(psps)
       << ",\n  \"force_evaluations_per_step\": " << Simulation::force_evaluations_per_step
       << ",\n  \"mean_neighbours\": " << num(sim->mean_neighbours())
       << ",\n  \"pair_evaluations_per_second\": "
       << num(psps * Simulation::force_evaluations_per_step * sim->mean_neighbours())
       << ",\n  \"peak_rss_bytes\": " << peak_rss_bytes()
       << ",\n  \"bytes_per_particle_state\": " << Particles::bytes_per_particle()
       << ",\n  \"dt_limit_steps\": {";
    bool first = true;
    for (const auto& [k, v] : limit_counts) {
        js << (first ? "" : ", ") << json_string(k) << ": " << v;
        first = false;
    }
    js << "},\n  \"active_terms\": [";
    first = true;
    for (const auto& t : sim->active_terms()) {
        js << (first ? "" : ", ") << json_string(t);
        first = false;
    }
    js << "]\n}\n";
    try {
        write_text_atomically(dir / "summary.json", js.str());
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_io;
    }
    if (code == exit_fault || code == exit_io)
        std::cerr << "error: " << fault_message << "\n";
    if (!opt.quiet)
        std::cout << "sedisph: " << status << ": " << sim->steps() << " steps, " << frames.size()
                  << " frames, " << hms(wall_s) << " wall, " << num(std::round(psps))
                  << " particle-steps/s on " << threads << " thread(s) -> " << dir.string()
                  << "/run.pvd" << std::endl;
    return code;
}

} // namespace sedisph::io
