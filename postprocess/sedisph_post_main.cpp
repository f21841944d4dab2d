// sedisph-post: post-processing of run folders (reads RUN/run.pvd and its frames).
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"sedisph-post: extract lines, fields, probes and error metrics from SediSPH "
                 "run folders (docs/postprocess.md)"};
    app.require_subcommand(1);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
