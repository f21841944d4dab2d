#include "run.hpp"

#include "atomic_file.hpp"
#include "checkpoint.hpp"
#include "solver/parallel.hpp"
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
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace sedisph::io {

extern const char* const built_git_revision; // build/generated/git_revision.cpp

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

std::string git_revision() {
    return built_git_revision;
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

/// The command line asks for a run folder that may not be used (exit 2, not 3: nothing
/// failed to be written, the request was refused).
struct FolderRefused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Prepare the run folder: refuse to clobber anything that is not an earlier run.
void prepare_folder(const fs::path& dir, bool overwrite) {
    if (fs::exists(dir)) {
        if (!fs::is_directory(dir))
            throw FolderRefused(dir.string() + " exists and is not a folder");
        const bool empty = fs::is_empty(dir);
        const bool is_run = fs::exists(dir / "run.pvd") || fs::exists(dir / "scene.resolved.toml");
        if (!empty && !overwrite)
            throw FolderRefused("run folder " + dir.string() +
                                " already exists and is not empty; pass --overwrite to replace "
                                "an earlier run, or choose another -o");
        if (!empty && !is_run)
            throw FolderRefused("refusing to overwrite " + dir.string() +
                                ": it does not look like a run folder (no run.pvd)");
        if (!empty) {
            for (const char* name :
                 {"run.pvd", "scene.resolved.toml", "log.csv", "summary.json", "checkpoint.bin"})
                fs::remove(dir / name);
            fs::remove_all(dir / "frames");
        }
    }
    std::error_code ec;
    fs::create_directories(dir / "frames", ec);
    if (ec)
        throw WriteError("cannot create run folder " + dir.string() + ": " + ec.message());
}

constexpr const char* checkpoint_name = "checkpoint.bin";
constexpr const char* log_header =
    "time,dt,dt_limit,step,fluid_particles,removed,kinetic_energy,max_speed,total_mass,"
    "min_density_ratio,max_density_ratio,wall_seconds\n";

/// What a checkpoint must agree with: the resolved scene except time.end (which resume
/// may extend) and the provenance.
std::uint64_t scene_fingerprint(SceneSpec s) {
    s.end_time = 0;
    const std::string t = resolved_toml(s, "");
    return fnv1a64(t.data(), t.size());
}

/// The first fluid particle (in index order) whose rho/rho0 is outside the scene's limits.
std::optional<StateFault> density_fault(const Simulation& sim) {
    const Particles& P = sim.particles();
    const SceneSpec& sc = sim.scene();
    const auto b = density_breach(P, sc);
    if (!b)
        return std::nullopt;
    return StateFault{P.id[b->index],
                      b->above ? "density ratio rho/rho0 above limits.max_density_ratio = " +
                                     num(sc.max_density_ratio) + ":"
                               : "density ratio rho/rho0 below limits.min_density_ratio = " +
                                     num(sc.min_density_ratio) + ":",
                      b->ratio,
                      {P.x[b->index], P.y[b->index]}};
}

/// Which particle sets the smallest step (for a dt_min fault): the rates of the current
/// state, without advancing it.
std::string limiting_particle(Simulation& sim) {
    const Rates& r = sim.compute_rates();
    const Particles& P = sim.particles();
    const real h = sim.scene().h();
    const real cfl = sim.scene().cfl;
    // The three limits of Simulation::stable_dt, per particle: cfl sqrt(h/|a|),
    // cfl h/(c0 + max_mu) and, where the rheology gives each particle its own viscosity,
    // 0.125 h^2 rho/eta, and with a nonlocal phase the fluidity bound 1/k. The particle
    // named is the one with the smallest of them.
    enum class Why { force, acoustic, viscous, fluidity } why = Why::acoustic;
    const bool per_particle_k = r.dg_stiffness.size() == P.size();
    const bool per_particle_eta = r.eta.size() == P.size();
    std::size_t worst = P.size();
    real worst_dt = std::numeric_limits<real>::infinity();
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid)
            continue;
        const real a = std::hypot(r.ax[i], r.ay[i]);
        if (!std::isfinite(a)) {
            worst = i;
            why = Why::force;
            break;
        }
        const real dt_f = a > 0 ? cfl * std::sqrt(h / a) : std::numeric_limits<real>::infinity();
        const real dt_c = cfl * h / (sim.scene().phases[P.phase[i]].c0 + r.max_mu[i]);
        const real dt_v = per_particle_eta && r.eta[i] > 0
                              ? real(0.125) * h * h * P.rho[i] / r.eta[i]
                              : std::numeric_limits<real>::infinity();
        const real dt_g = per_particle_k && r.dg_stiffness[i] > 0
                              ? 1 / r.dg_stiffness[i]
                              : std::numeric_limits<real>::infinity();
        const real dt_i = std::min({dt_f, dt_c, dt_v, dt_g});
        if (dt_i < worst_dt) {
            worst = i;
            worst_dt = dt_i;
            why = dt_i == dt_g   ? Why::fluidity
                  : dt_i == dt_v ? Why::viscous
                  : dt_i == dt_f ? Why::force
                                 : Why::acoustic;
        }
    }
    if (worst == P.size())
        return "";
    std::ostringstream o;
    o << "; the smallest step is set by particle id " << P.id[worst] << " at (" << P.x[worst]
      << ", " << P.y[worst] << "): ";
    switch (why) {
    case Why::force:
        o << "acceleration " << std::hypot(r.ax[worst], r.ay[worst]) << " m/s^2";
        break;
    case Why::acoustic:
        o << "signal speed c0 + max_mu " << cfl * h / worst_dt << " m/s";
        break;
    case Why::viscous:
        o << "effective viscosity " << r.eta[worst] << " Pa s (eta/rho "
          << r.eta[worst] / P.rho[worst] << " m^2/s)";
        break;
    case Why::fluidity:
        o << "fluidity rate k " << r.dg_stiffness[worst] << " 1/s (nonlocal law)";
        break;
    }
    return o.str();
}

/// The time loop shared by `run` (fresh: writes frame 0) and `resume` (continues the
/// schedule of a checkpoint). Returns the exit code.
int run_loop(Simulation& sim, const fs::path& dir, bool quiet, int threads, RunSchedule s,
             bool fresh, std::uint64_t fingerprint) {
    g_signal.store(0);
    auto old_int = std::signal(SIGINT, on_signal);
    auto old_term = std::signal(SIGTERM, on_signal);

    const SceneSpec& sc = sim.scene();
    const bool tty = !quiet && isatty(STDOUT_FILENO);
    const auto t_start = clock_type::now();
    const double wall_before = s.wall_seconds;
    const long steps_before = sim.steps();
    auto wall = [&] {
        return wall_before + std::chrono::duration<double>(clock_type::now() - t_start).count();
    };

    // The state at the last finished frame: what a fault or a write error leaves as the
    // checkpoint, so that resume restarts from a valid state and a consistent schedule.
    Checkpoint last_good;
    auto make_checkpoint = [&](const char* status, bool copy_particles = true) {
        Checkpoint c = capture_checkpoint(sim, git_revision(), fingerprint, status, copy_particles);
        c.schedule = s;
        c.schedule.wall_seconds = wall();
        return c;
    };
    // Frames, run.pvd and log.csv are flushed and renamed into place on this queue's
    // thread, in order, while the run goes on; a checkpoint (which names the frames
    // written so far) and summary.json wait for it.
    CommitQueue commits;
    // log.csv is written whole once (at the start, and again from the checkpoint's copy
    // on resume); every later row is appended, so a row costs its own bytes, not the
    // whole log's (a run logging every few steps wrote O(rows^2) bytes before).
    bool log_in_place = false;
    double checkpoint_time = -1;
    auto save_checkpoint = [&](const Checkpoint& c) {
        commits.wait();
        write_checkpoint(dir / checkpoint_name, c);
        checkpoint_time = c.time;
    };
    // The live state, written without a copy of it (the peak memory of a run).
    auto save_current = [&](const char* status) {
        commits.wait();
        write_checkpoint(dir / checkpoint_name, make_checkpoint(status, false), sim.particles());
        checkpoint_time = sim.time();
    };
    // last_good holds one copy of the state; the old copy goes before the new one is made,
    // so that two never coexist.
    auto keep_last_good = [&] {
        last_good = Checkpoint{};
        last_good = make_checkpoint("fault");
    };

    auto write_log_line = [&] {
        const Diagnostics d = sim.diagnostics();
        std::ostringstream row;
        row << num(sim.time()) << "," << num(sim.last_dt()) << ","
            << (sim.steps() ? to_string(sim.last_limit()) : "none") << "," << sim.steps() << ","
            << sim.fluid_count() << "," << sim.removed() << "," << num(d.kinetic_energy) << ","
            << num(d.max_speed) << "," << num(d.total_mass) << "," << num(d.min_density_ratio)
            << "," << num(d.max_density_ratio) << "," << num(wall()) << "\n";
        const std::string line = row.str();
        s.log += line;
        if (log_in_place)
            commits.append(dir / "log.csv", line);
        else
            write_text_atomically(dir / "log.csv", s.log, &commits);
        log_in_place = true;
    };
    auto write_frame_file = [&](const std::string& name) {
        const Rates* rheology =
            sc.non_newtonian() || sc.multiphase() ? &sim.compute_rates() : nullptr;
        sim.release_step_scratch(); // the frame is the run's memory peak
        write_vtu(dir / name, sim.particles(), sc, {sim.time(), sc.fields, sc.compress, rheology},
                  &commits);
    };
    auto write_frame = [&] {
        const auto t0 = clock_type::now();
        // The previous frame's files are in place before this one is written (they had a
        // whole output interval): at most one frame is in flight, so the state kept for
        // a fault (last_good) is never more than that one frame ahead of the disk.
        commits.wait();
        char name[64];
        std::snprintf(name, sizeof name, "frames/particles_%06zu.vtu", s.frames.size());
        write_frame_file(name);
        s.frames.emplace_back(sim.time(), name);
        write_pvd(dir / "run.pvd", s.frames, &commits);
        s.output_seconds += std::chrono::duration<double>(clock_type::now() - t0).count();
    };

    std::string status = "completed";
    int code = exit_ok;
    const std::size_t removed_at_start = sim.removed(), fluid_at_start = sim.fluid_count();
    bool warned_fluid_removed = false, told_wall_removed = false;
    std::string fault_message;
    try {
        if (fresh) {
            s.log = log_header;
            write_frame();
            write_log_line();
        } else {
            // A checkpoint taken at a frame (that of a fault or a write error) lists that
            // frame; if its file never reached the disk (its flush failed while the run
            // went on), it is written again from the same state: the series has no hole.
            if (!s.frames.empty() && s.frames.back().first == sim.time() &&
                !fs::exists(dir / s.frames.back().second))
                write_frame_file(s.frames.back().second);
            write_pvd(dir / "run.pvd", s.frames, &commits);
            write_text_atomically(dir / "log.csv", s.log, &commits);
            log_in_place = true;
        }
        keep_last_good();
        const real interval = sc.output_interval;
        const real log_interval = sc.log_interval > 0 ? sc.log_interval : interval;
        const real eps_t = real(1e-9) * interval;
        auto last_print = clock_type::now();
        if (!quiet && !tty)
            std::cout << "sedisph: " << sc.name << ": " << sim.particles().size() << " particles ("
                      << sim.built().fluid_count << " fluid), "
                      << (fresh ? "" : "resuming at t = " + num(sim.time()) + " s, ")
                      << "to t = " << num(sc.end_time) << " s, output every " << num(interval)
                      << " s -> " << dir.string() << std::endl;
        while (sim.time() < sc.end_time - eps_t) {
            // Frames land on k * interval exactly (so a run extended by resume lands where
            // a longer run would); only a last, partial interval ends at time.end. Log rows
            // do not shorten the step: a row is written at the first step that reaches its
            // time, so the solution does not depend on log_interval (a log row every 1e-4
            // s made a tank run take 2.7x the steps it needed).
            const real t_sched = static_cast<real>(s.next_frame) * interval;
            const real t_frame = t_sched > sc.end_time + eps_t ? sc.end_time : t_sched;
            const real t_log = static_cast<real>(s.next_log) * log_interval;
            try {
                sim.step(t_frame - sim.time());
            } catch (const SimulationFault& e) {
                throw SimulationFault(e.what() + limiting_particle(sim));
            }
            s.particle_steps += static_cast<double>(sim.particles().size());
            ++s.limit_counts[to_string(sim.last_limit())];
            const bool at_frame = sim.time() >= t_frame - eps_t;
            const bool at_log = sim.time() >= t_log - eps_t;
            const bool at_checkpoint =
                s.checkpoint_every > 0 &&
                sim.time() >= static_cast<double>(s.next_checkpoint) * s.checkpoint_every - eps_t;
            if (at_frame || at_log || at_checkpoint) {
                // Removal is not a fault, but a flow that leaves the domain usually means the
                // domain is too small: said once, when it first happens (and at the end). A
                // moving wall (a lifted gate) that leaves it is out of the flow: a note.
                const std::size_t fluid_lost = fluid_at_start - sim.fluid_count();
                const std::size_t wall_lost = sim.removed() - removed_at_start - fluid_lost;
                if (!warned_fluid_removed && fluid_lost > 0) {
                    warned_fluid_removed = true;
                    std::cerr << "warning: by t = " << num(sim.time()) << " s " << fluid_lost
                              << " fluid particle(s) left the domain and were removed (log.csv "
                                 "`removed`, with fluid_particles); enlarge [domain] if the flow "
                                 "should stay in it"
                              << std::endl;
                }
                if (!told_wall_removed && wall_lost > 0) {
                    told_wall_removed = true;
                    if (!quiet)
                        std::cerr << "note: by t = " << num(sim.time()) << " s " << wall_lost
                                  << " particle(s) of a moving wall left the domain and were "
                                     "removed (log.csv `removed`)"
                                  << std::endl;
                }
                auto f = sim.check_state();
                const bool invalid = f.has_value();
                if (!f)
                    f = density_fault(sim);
                if (f) {
                    std::ostringstream o;
                    o << (invalid ? "non-finite or invalid " : "") << f->quantity << " " << f->value
                      << " on particle id " << f->id << " at (" << f->position.x << ", "
                      << f->position.y << ") at t = " << sim.time() << " s, step " << sim.steps()
                      << "; the last valid frame is kept";
                    throw SimulationFault(o.str());
                }
            }
            if (at_frame) {
                write_frame();
                if (sim.time() >= t_sched - eps_t)
                    ++s.next_frame;
            }
            if (at_log || at_frame) {
                write_log_line();
                while (static_cast<real>(s.next_log) * log_interval <= sim.time() + eps_t)
                    ++s.next_log;
            }
            if (at_frame)
                keep_last_good();
            if (at_checkpoint) {
                while (static_cast<double>(s.next_checkpoint) * s.checkpoint_every <=
                       sim.time() + eps_t)
                    ++s.next_checkpoint;
                save_current("running");
            }
            if (at_frame && !quiet && !tty)
                std::cout << "  t = " << sim.time() << " s, step " << sim.steps() << ", frame "
                          << s.frames.size() - 1 << ", " << hms(wall()) << " wall" << std::endl;
            if (tty && (clock_type::now() - last_print > std::chrono::milliseconds(200) ||
                        sim.time() >= sc.end_time - eps_t)) {
                last_print = clock_type::now();
                const double frac = sim.time() / sc.end_time;
                const double w = wall();
                const int bar = static_cast<int>(frac * 30);
                std::printf("\r t = %.4f / %.4f s [%-30s] %5.1f%%  %.0f steps/s  ETA %s   ",
                            sim.time(), sc.end_time,
                            std::string(static_cast<std::size_t>(bar), '#').c_str(), 100 * frac,
                            static_cast<double>(sim.steps()) / std::max(w, 1e-9),
                            hms(frac > 0 ? w * (1 - frac) / frac : NAN).c_str());
                std::fflush(stdout);
            }
            if (int sig = g_signal.load()) {
                // The checkpoint is the state of this step with the schedule as it is, so
                // resume goes on as if nothing had happened; the frame written now (when
                // this step is not an output time) is a courtesy that resume replaces.
                const Checkpoint c = make_checkpoint("interrupted");
                if (!at_frame)
                    write_frame();
                if (!at_frame && !at_log)
                    write_log_line();
                save_checkpoint(c);
                status = std::string("interrupted by signal ") + std::to_string(sig);
                code = exit_interrupted;
                break;
            }
        }
        if (code == exit_ok)
            save_current("completed");
    } catch (const SimulationFault& e) {
        status = "fault";
        fault_message = e.what();
        code = exit_fault;
    } catch (const WriteError& e) {
        status = "write_error";
        fault_message = e.what();
        code = exit_io;
    }
    // However the run ended, what was committed is in place (or its failure reported)
    // before a checkpoint or summary.json is written.
    try {
        commits.wait();
    } catch (const WriteError& e) {
        if (code == exit_fault) {
            fault_message += std::string("; then: ") + e.what();
        } else {
            status = "write_error";
            fault_message = e.what();
            code = exit_io;
        }
    }
    if (code == exit_fault || code == exit_io) {
        last_good.status = status;
        try {
            if (!last_good.particles.x.empty())
                save_checkpoint(last_good);
        } catch (const WriteError& e) {
            std::cerr << "warning: no checkpoint written: " << e.what() << "\n";
        }
    }
    if (tty)
        std::printf("\n");
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);

    const double wall_s = wall();
    const double psps = s.particle_steps / std::max(wall_s, 1e-12);
    std::ostringstream js;
    js << "{\n  \"scene\": " << json_string(sc.name) << ",\n  \"status\": " << json_string(status)
       << ",\n  \"message\": " << json_string(fault_message)
       << ",\n  \"git_revision\": " << json_string(git_revision())
       << ",\n  \"particles\": " << sim.particles().size()
       << ",\n  \"fluid_particles\": " << sim.fluid_count()
       << ",\n  \"wall_particles\": " << sim.built().wall_count
       << ",\n  \"removed_particles\": " << sim.removed() << ",\n  \"steps\": " << sim.steps()
       << ",\n  \"simulated_time\": " << num(sim.time()) << ",\n  \"frames\": " << s.frames.size()
       << ",\n  \"checkpoint_time\": "
       << (checkpoint_time >= 0 ? num(checkpoint_time) : std::string("null"))
       << ",\n  \"resumed_at_step\": "
       << (fresh ? std::string("null") : std::to_string(steps_before))
       << ",\n  \"wall_seconds\": " << num(wall_s)
       << ",\n  \"output_seconds\": " << num(s.output_seconds)
       << ",\n  \"output_fraction\": " << num(s.output_seconds / std::max(wall_s, 1e-12))
       << ",\n  \"threads\": " << threads
       << ",\n  \"instruction_set\": " << json_string(loop_instruction_set())
       << ",\n  \"particle_steps_per_second\": " << num(psps)
       << ",\n  \"force_evaluations_per_step\": " << Simulation::force_evaluations_per_step
       << ",\n  \"mean_neighbours\": " << num(sim.mean_neighbours())
       << ",\n  \"pair_evaluations_per_second\": "
       << num(psps * Simulation::force_evaluations_per_step * sim.mean_neighbours())
       << ",\n  \"peak_rss_bytes\": " << peak_rss_bytes()
       << ",\n  \"bytes_per_particle_state\": " << num(sim.particles().state_bytes_per_particle())
       << ",\n  \"dt_limit_steps\": {";
    bool first = true;
    for (const auto& [k, v] : s.limit_counts) {
        js << (first ? "" : ", ") << json_string(k) << ": " << v;
        first = false;
    }
    js << "},\n  \"active_terms\": [";
    first = true;
    for (const auto& t : sim.active_terms()) {
        js << (first ? "" : ", ") << json_string(t);
        first = false;
    }
    js << "]\n}\n";
    try {
        write_text_atomically(dir / "summary.json", js.str());
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        if (code == exit_io)
            std::cerr << "error: " << fault_message << "\n";
        return exit_io;
    }
    if (code == exit_fault || code == exit_io)
        std::cerr << "error: " << fault_message << "\n";
    if (!quiet)
        std::cout << "sedisph: " << status << ": " << sim.steps() << " steps, " << s.frames.size()
                  << " frames, "
                  << (sim.removed() > 0
                          ? std::to_string(sim.removed()) + " particle(s) left the domain (" +
                                std::to_string(sim.built().fluid_count - sim.fluid_count()) +
                                " fluid), "
                          : std::string())
                  << hms(wall_s) << " wall, " << num(std::round(psps)) << " particle-steps/s on "
                  << threads << " thread(s) -> " << dir.string() << "/run.pvd" << std::endl;
    return code;
}

int thread_count(int requested) {
    return requested > 0 ? requested : static_cast<int>(tbb::info::default_concurrency());
}

} // namespace

int run_scene(const LoadedScene& loaded, const RunOptions& opt) {
    const int threads = thread_count(opt.threads);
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
    const SceneSpec resolved = resolve_built(loaded.spec, sim->built());
    for (const std::string& w : geometry_warnings(loaded, sim->built()))
        std::cerr << "warning: " << w << "\n";
    try {
        check_initial_state(loaded, sim->particles());
    } catch (const SceneError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_bad_input;
    }

    const fs::path dir = opt.out_dir;
    try {
        prepare_folder(dir, opt.overwrite);
        write_text_atomically(dir / "scene.resolved.toml", resolved_toml(resolved, git_revision()));
    } catch (const FolderRefused& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_io;
    }
    RunSchedule s;
    s.checkpoint_every = opt.checkpoint_every;
    return run_loop(*sim, dir, opt.quiet, threads, std::move(s), true, scene_fingerprint(resolved));
}

int resume_run(const ResumeOptions& opt) {
    const int threads = thread_count(opt.threads);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    const fs::path dir = opt.dir;
    auto bad = [](const std::string& msg) {
        std::cerr << "error: " << msg << "\n";
        return exit_bad_input;
    };
    if (!fs::is_directory(dir))
        return bad(dir.string() + " is not a run folder");
    if (!fs::exists(dir / checkpoint_name))
        return bad(dir.string() + " has no " + checkpoint_name +
                   " (a run writes one at the end, on a fault, on SIGINT/SIGTERM and every "
                   "--checkpoint-every simulated seconds)");
    Checkpoint c;
    std::unique_ptr<Simulation> sim;
    std::optional<double> end = opt.end;
    try {
        c = read_checkpoint(dir / checkpoint_name);
        const std::string resolved_path = (dir / "scene.resolved.toml").string();
        LoadedScene loaded = read_scene(resolved_path);
        // --end extends the run: the run's own end again is no extension (a run extended to
        // 0.7 s may hold 0.7000000000000001), an earlier one is refused, and the new end
        // must pass every check of the scene (output interval, frame count).
        const real end_now = loaded.spec.end_time;
        if (end && std::abs(*end - end_now) <= 1e-9 * loaded.spec.output_interval)
            end.reset();
        if (end) {
            if (*end < end_now)
                return bad("--end " + num(*end) +
                           " is before the run's time.end = " + num(end_now) + " s (" +
                           resolved_path + "): --end extends a run, it does not shorten one");
            if (!(*end > c.time))
                return bad("--end " + num(*end) + " is not after the checkpoint time " +
                           num(c.time) + " s");
            try {
                loaded = read_scene(resolved_path, {"time.end=" + num(*end)});
            } catch (const SceneError& e) {
                return bad("--end " + num(*end) + ": " + e.message + " (" + resolved_path + ")");
            }
        }
        sim = std::make_unique<Simulation>(loaded.spec);
        if (scene_fingerprint(resolve_built(loaded.spec, sim->built())) != c.scene_fingerprint)
            return bad((dir / "scene.resolved.toml").string() +
                       " differs from the scene the checkpoint was written with (only "
                       "time.end may change, through resume --end)");
    } catch (const CheckpointError& e) {
        return bad(e.what());
    } catch (const SceneError& e) {
        return bad(e.what());
    } catch (const GeometryError& e) {
        return bad((dir / "scene.resolved.toml").string() + ": " + e.what());
    }
    // A checkpoint that passed its checksum is trusted for sizes, but indices that the
    // solver uses to address tables are checked, so a foreign file cannot crash it.
    const SceneSpec& sc = sim->scene();
    const Particles& P = c.particles;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.phase[i] >= sc.phases.size() ||
            (P.kind[i] != Kind::fluid && P.kind[i] != Kind::wall) ||
            (P.kind[i] == Kind::wall &&
             (P.id[i] < P.wall_id0 || P.wall_index(i) >= P.walls.size())) ||
            (P.kind[i] == Kind::fluid && P.id[i] >= P.wall_id0))
            return bad((dir / checkpoint_name).string() + ": particle " + std::to_string(i) +
                       " has a phase, kind or id the scene does not define");
    if (P.fluidity.size() != (sc.nonlocal() ? P.size() : 0))
        return bad((dir / checkpoint_name).string() + ": " +
                   (sc.nonlocal() ? "the scene has a friction_law = \"nonlocal\" phase but the "
                                    "checkpoint has no fluidity"
                                  : "the checkpoint has a fluidity the scene does not use"));
    for (std::size_t w = 0; w < P.walls.size(); ++w)
        if (static_cast<int>(P.walls.motion[w]) >= static_cast<int>(sc.motions.size()))
            return bad((dir / checkpoint_name).string() + ": wall particle " + std::to_string(w) +
                       " has a motion the scene does not define");
    if (c.git_revision != git_revision())
        std::cerr << "warning: the checkpoint was written by sedisph " << c.git_revision
                  << ", this is " << git_revision()
                  << ": the continuation may differ from an uninterrupted run\n";
    const real eps_t = real(1e-9) * sc.output_interval;
    if (c.time >= sc.end_time - eps_t) {
        if (!opt.quiet)
            std::cout << "sedisph: " << dir.string() << " is complete at t = " << num(c.time)
                      << " s; pass --end T to extend it" << std::endl;
        return exit_ok;
    }

    RunSchedule s = c.schedule;
    // run.pvd will list every frame before the checkpoint again: each must still be there
    // (the one at the checkpoint's own time is written again below if it is missing).
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
        const auto& [t, name] = s.frames[k];
        const bool rewritten = k + 1 == s.frames.size() && t == c.time;
        if (!rewritten && !fs::exists(dir / name))
            return bad((dir / name).string() + " (the frame at t = " + num(t) +
                       " s) is missing: resume appends to a run whose earlier frames are in "
                       "place; put it back, or run the scene again");
    }
    if (opt.checkpoint_every) {
        s.checkpoint_every = *opt.checkpoint_every;
        s.next_checkpoint = static_cast<long>(std::floor(c.time / s.checkpoint_every + 1e-9)) + 1;
    }
    try {
        if (end)
            write_text_atomically(dir / "scene.resolved.toml",
                                  resolved_toml(resolve_built(sc, sim->built()), git_revision()));
        // Frames after the checkpoint (written before a crash, or at an interrupt) are
        // replaced; none is listed in run.pvd any more once it is rewritten.
        for (const auto& e : fs::directory_iterator(dir / "frames")) {
            const std::string n = e.path().filename().string();
            const bool tmp = e.path().extension() == ".tmp";
            std::size_t index = 0;
            const bool frame = std::sscanf(n.c_str(), "particles_%zu.vtu", &index) == 1;
            if (tmp || (frame && index >= s.frames.size()))
                fs::remove(e.path());
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_io;
    }
    sim->state() = c.particles;
    sim->restore_clock(static_cast<real>(c.time), c.steps, static_cast<std::size_t>(c.removed),
                       static_cast<real>(c.last_dt), static_cast<DtLimit>(c.last_limit));
    return run_loop(*sim, dir, opt.quiet, threads, std::move(s), false, c.scene_fingerprint);
}

SceneSpec resolve_built(const SceneSpec& spec, const BuiltScene& built) {
    SceneSpec resolved = spec;
    resolved.wall_spacing = built.wall_spacing;
    if (resolved.boundary == BoundaryKind::dynamic)
        resolved.wall_layers = built.wall_layers;
    if (resolved.boundary == BoundaryKind::repulsive)
        resolved.still_water_level = built.still_water_level;
    return resolved;
}

} // namespace sedisph::io
