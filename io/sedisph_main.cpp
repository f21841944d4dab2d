// sedisph: the solver's command line. Subcommands: run, resume, check, sweep (README.md, "Use").
#include "allocator.hpp"
#include "run.hpp"
#include "scene_reader.hpp"
#include "solver/registry.hpp"
#include "sweep.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

using namespace sedisph;

int main(int argc, char** argv) {
    io::configure_allocator();
    CLI::App app{"sedisph: 2D weakly-compressible SPH for water-sediment flows.\n"
                 "Scene format: docs/scene-format.md; run folder: docs/output-format.md."};
    app.set_version_flag("--version", "sedisph " + io::git_revision());
    app.require_subcommand(1);

    std::string scene_path;
    std::vector<std::string> sets;
    io::RunOptions opt;
    std::string out_dir;

    CLI::App* run = app.add_subcommand("run", "Run a scene and write a run folder that ParaView "
                                              "opens (RUN/run.pvd)");
    run->add_option("scene", scene_path, "Scene file (TOML)")->required();
    run->add_option("-o,--output", out_dir, "Run folder to create")->required();
    run->add_option("--set", sets,
                    "Override a scene value, e.g. --set time.end=0.2 --set phase[0].c0=30 "
                    "(repeatable; values are TOML, bare words are strings)")
        ->allow_extra_args(false); // one value each, so `--set k=v SCENE` leaves SCENE alone
    run->add_option("--threads", opt.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    run->add_flag("--overwrite", opt.overwrite, "Replace an earlier run in the same folder");
    run->add_flag("-q,--quiet", opt.quiet, "Print nothing but errors");
    run->add_option("--checkpoint-every", opt.checkpoint_every,
                    "Write RUN/checkpoint.bin every T simulated seconds (one is always written "
                    "at the end, on a fault and on SIGINT/SIGTERM); see `sedisph resume`")
        ->check(CLI::PositiveNumber);

    io::ResumeOptions resume_opt;
    double resume_end = 0, resume_every = 0;
    CLI::App* resume = app.add_subcommand(
        "resume", "Continue a stopped run from RUN/checkpoint.bin, appending to the same "
                  "run.pvd; the frames are bitwise those of an uninterrupted run");
    resume->add_option("run", resume_opt.dir, "Run folder (holds checkpoint.bin)")->required();
    resume->add_option("--threads", resume_opt.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    CLI::Option* resume_end_opt =
        resume->add_option("--end", resume_end, "Extend the run to this time.end [s]")
            ->check(CLI::PositiveNumber);
    CLI::Option* resume_every_opt =
        resume
            ->add_option("--checkpoint-every", resume_every,
                         "Checkpoint interval [simulated s] (default: the run's own)")
            ->check(CLI::PositiveNumber);
    resume->add_flag("-q,--quiet", resume_opt.quiet, "Print nothing but errors");

    CLI::App* check = app.add_subcommand(
        "check", "Validate a scene, build its particles, and print the resolved scene");
    check->add_option("scene", scene_path, "Scene file (TOML)")->required();
    check->add_option("--set", sets, "Override a scene value (as for run)")
        ->allow_extra_args(false);
    io::SweepOptions sweep_opt;
    CLI::App* sweep = io::add_sweep_subcommand(app, sweep_opt);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : io::exit_bad_input;
    }
    if (*resume) {
        if (resume_end_opt->count())
            resume_opt.end = resume_end;
        if (resume_every_opt->count())
            resume_opt.checkpoint_every = resume_every;
        return io::resume_run(resume_opt);
    }
    if (*sweep)
        return io::run_sweep(sweep_opt);

    try {
        const io::LoadedScene scene = io::read_scene(scene_path, sets);
        for (const std::string& w : scene.warnings)
            std::cerr << "warning: " << w << "\n";
        if (*check) {
            const BuiltScene built = io::build_checked(scene);
            for (const std::string& w : io::geometry_warnings(scene, built))
                std::cerr << "warning: " << w << "\n";
            // The values the run will use: the wall spacing, layers and still-water level
            // that the scene left to the builder, as scene.resolved.toml will hold them.
            std::cout << io::resolved_toml(io::resolve_built(scene.spec, built),
                                           io::git_revision());
            std::cout << "\n# particles: " << built.particles.size() << " (" << built.fluid_count
                      << " fluid, " << built.wall_count << " wall)\n";
            for (std::size_t r = 0; r < built.region_count.size(); ++r) {
                const double filled =
                    static_cast<double>(built.region_count[r]) * scene.spec.dx * scene.spec.dx;
                std::cout << "# fluid[" << r << "]: " << built.region_count[r]
                          << " particles, lattice area " << filled << " m^2 of "
                          << built.region_area[r] << " m^2\n";
            }
            std::cout << "# h = " << scene.spec.h() << " m, wall spacing " << built.wall_spacing
                      << " m";
            if (scene.spec.boundary == BoundaryKind::dynamic)
                std::cout << ", " << built.wall_layers << " wall layers";
            else
                std::cout << ", still water level " << built.still_water_level << " m";
            std::cout << "\n";
            return 0;
        }
        opt.out_dir = out_dir;
        return io::run_scene(scene, opt);
    } catch (const io::SceneError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return io::exit_bad_input;
    }
}
