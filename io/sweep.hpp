// `sedisph sweep`: run every combination of scene overrides as an independent
// `sedisph run` process and tabulate cost against accuracy (docs/speed-accuracy.md).
//
//   sedisph sweep SCENE.toml --vary key=v1,v2 [--vary ...] -o SWEEP_DIR [--jobs N]
//                 [--threads T] [--list-commands] [--collect] [--metrics CASE_DIR]
//
// For combination k it runs, in SWEEP_DIR/runs/rKKK:
//   sedisph run SCENE -o RUN -q --set key=value ...
// then, for every [[metric]] of CASE_DIR/expect.toml (CASE_DIR: --metrics, or the
// scene's folder), the curve `sedisph-post <curve args> -o RUN/metric_NAME.csv` and
// `sedisph-post compare --curve ... --reference CASE_DIR/<reference> --json
// RUN/metric_NAME.json`. It then writes SWEEP_DIR/sweep.csv, sweep.md and pareto.png
// (the headline error against wall time, drawn by SWEEP_DIR/pareto.py with
// /usr/bin/python3 + matplotlib).
//
// expect.toml:
//   [[metric]]
//   name = "front"                       # column prefix in sweep.csv
//   curve = ["front", "{run}", "--phase", "water", "--nondim", "martin-moyce"]
//   x_column = "T"                       # optional: columns of the curve to compare
//   y_column = "Z"
//   reference = "reference.csv"          # relative to CASE_DIR
//   error = "rmse"                       # rmse | max_abs | mean_rel | max_rel (headline)
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sedisph::io {

struct SweepOptions {
    std::string scene;
    std::vector<std::string> vary; // "key=v1,v2,..."
    std::string out_dir;
    std::string metrics_dir; // empty: the scene's folder, if it holds expect.toml
    std::string python = "/usr/bin/python3";
    int jobs = 1;
    int threads = 0; // 0: let each run use every core
    bool list_commands = false;
    bool collect = false; // only tabulate existing runs
    bool overwrite = false;
};

/// Register `sweep` on the sedisph command line.
CLI::App* add_sweep_subcommand(CLI::App& app, SweepOptions& options);

/// Run (or list, or collect) the sweep. Exit code: 0 every run completed and was
/// measured; 1 a run or a metric failed (the tables still say which); 2 bad input;
/// 3 the tables could not be written.
int run_sweep(const SweepOptions& options);

/// Split "v1,v2,[a,b],'x,y'" at the commas outside brackets and quotes.
std::vector<std::string> split_values(const std::string& list);

} // namespace sedisph::io
