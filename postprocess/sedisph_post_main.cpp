// sedisph-post: post-processing of run folders (reads RUN/run.pvd and its frames).
// Exit codes: 0 success, 1 a compare tolerance was exceeded, 2 bad input (the message names
// the file) or bad command line. See docs/postprocess.md.
#include "commands.hpp"
#include "csv.hpp"
#include "expect.hpp"
#include "metrics.hpp"
#include "run_reader.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sedisph::post;

namespace {

std::vector<double> parse_list(const std::string& s, const std::string& what) {
    std::vector<double> v;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double d = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0')
            throw PostError(what + ": \"" + item + "\" is not a number (in \"" + s + "\")");
        if (!std::isfinite(d))
            throw PostError(what + ": \"" + item + "\" is not a finite number (in \"" + s + "\")");
        v.push_back(d);
    }
    if (v.empty())
        throw PostError(what + ": empty list");
    return v;
}

/// A CLI11 check of a number option: fails (exit 2) with "OPTION: must be RULE (got VALUE)"
/// unless the value is a number for which ok holds (ours, because CLI::PositiveNumber and
/// CLI::NonNegativeNumber let nan through).
CLI::Validator number_check(const std::string& name, const std::string& rule, bool (*ok)(double)) {
    return CLI::Validator(
        [rule, ok](std::string& s) -> std::string {
            char* end = nullptr;
            const double d = std::strtod(s.c_str(), &end);
            if (s.empty() || *end != '\0' || !ok(d))
                return "must be " + rule + " (got \"" + s + "\")";
            return {};
        },
        name);
}
const CLI::Validator finite_number =
    number_check("FINITE", "a finite number", [](double d) { return std::isfinite(d); });
const CLI::Validator positive_number = number_check(
    "POSITIVE", "a finite number > 0", [](double d) { return std::isfinite(d) && d > 0; });
const CLI::Validator non_negative_number = number_check(
    "NONNEGATIVE", "a finite number >= 0", [](double d) { return std::isfinite(d) && d >= 0; });

std::vector<std::array<double, 2>> parse_points(const std::string& s) {
    std::vector<std::array<double, 2>> pts;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ';')) {
        const auto v = parse_list(item, "--at");
        if (v.size() != 2)
            throw PostError("--at: each point is x,y (got \"" + item + "\")");
        pts.push_back({v[0], v[1]});
    }
    if (pts.empty())
        throw PostError("--at: no points");
    return pts;
}

std::vector<std::string> split_names(const std::string& s) {
    std::vector<std::string> v;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty())
            v.push_back(item);
    return v;
}

/// The names of a comma-separated list, every one non-empty ("--fields pressure,,velocity" and
/// "--fields \"\"" are errors here or in probe_table).
std::vector<std::string> split_names_strict(const std::string& s, const std::string& what) {
    std::vector<std::string> v;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        v.push_back(item);
    if (!s.empty() && s.back() == ',')
        v.emplace_back();
    for (const auto& n : v)
        if (n.empty())
            throw PostError(what + ": an empty name in \"" + s + "\"");
    return v;
}

/// Say the warnings of a command (also with -q: a likely mistake) and its notes (not with -q)
/// on standard error.
void say(const std::vector<std::string>& warnings, const std::vector<std::string>& notes,
         bool quiet) {
    for (const auto& w : warnings)
        std::cerr << "sedisph-post: warning: " << w << "\n";
    if (!quiet)
        for (const auto& n : notes)
            std::cerr << "sedisph-post: note: " << n << "\n";
}

/// The reference points a comparison used: none is an error; fewer than half, a warning that
/// the metrics cover only that part (a run that ends before the reference does is measured on
/// the part it covers, and a score on a quiet start can look perfect while the event itself
/// was never reached). range: the run curve's x column.
void check_coverage(const Metrics& m, const std::string& reference, const std::string& range,
                    bool quiet) {
    if (m.n == 0)
        throw PostError(reference + ": no reference point lies inside the run curve's " + range +
                        " range" +
                        (m.n_gap ? " (" + std::to_string(m.n_gap) +
                                       " fall in gaps of the run curve, where it is nan)"
                                 : ""));
    if (const std::size_t all = m.n + m.n_outside + m.n_gap; 2 * m.n < all)
        say({reference + ": only " + std::to_string(m.n) + " of its " + std::to_string(all) +
             " points lie inside the run curve's " + range +
             " range (the rest are outside it or in its gaps); the metrics cover that part only"},
            {}, quiet);
}

/// Write the table (write_table) and say its warnings and notes.
void write_and_say(const fs::path& file, const Table& t, bool quiet) {
    write_table(file, t);
    say(t.warnings, t.notes, quiet);
}

/// The column called name of t (read from file); PostError listing the columns otherwise.
std::size_t column_of(const Table& t, const std::string& name, const fs::path& file) {
    const int c = t.column(name);
    if (c < 0) {
        std::string known;
        for (const auto& n : t.names)
            known += (known.empty() ? "" : ", ") + n;
        throw PostError(file.string() + ": no column \"" + name + "\" (columns: " + known + ")");
    }
    return static_cast<std::size_t>(c);
}

/// The smallest x of the points of columns cx, cy of t with both finite; PostError naming the
/// file if there is none (a curve with nothing to draw).
double smallest_finite_x(const Table& t, std::size_t cx, std::size_t cy, const fs::path& file) {
    double x_min = HUGE_VAL;
    for (const auto& r : t.rows)
        if (std::isfinite(r[cx]) && std::isfinite(r[cy]))
            x_min = std::min(x_min, r[cx]);
    if (!std::isfinite(x_min))
        throw PostError(file.string() + ": no point with finite " + t.names[cx] + " and " +
                        t.names[cy] + " (every row is nan?): nothing to draw");
    return x_min;
}

struct ScalingArgs {
    std::string nondim;
    double a = 0.05715, g = 9.81, scale_x = 0, scale_t = 0;
    void add(CLI::App* c) {
        auto* nd = c->add_option("--nondim", nondim,
                                 "Add dimensionless columns T, Z, H: martin-moyce (T = t "
                                 "sqrt(2g/a), Z = x/a, H = height/a)")
                       ->check(CLI::IsMember({"martin-moyce"}));
        c->add_option("--a", a, "Length a of --nondim martin-moyce [m]")
            ->capture_default_str()
            ->check(positive_number)
            ->needs(nd);
        c->add_option("--g", g, "Gravity of --nondim martin-moyce [m/s^2]")
            ->capture_default_str()
            ->check(positive_number)
            ->needs(nd);
        auto* sx =
            c->add_option("--scale-x", scale_x, "Add T, Z, H columns with Z = x / scale-x [m]")
                ->check(positive_number)
                ->excludes(nd);
        auto* st = c->add_option("--scale-t", scale_t, "... and T = t / scale-t [s]")
                       ->check(positive_number)
                       ->excludes(nd);
        sx->needs(st);
        st->needs(sx);
    }
    Scaling get() const {
        if (!nondim.empty())
            return martin_moyce(a, g);
        Scaling s;
        if (scale_x > 0 || scale_t > 0) {
            if (!(scale_x > 0 && scale_t > 0))
                throw PostError("--scale-x and --scale-t must be given together, both > 0");
            s.x_scale = scale_x;
            s.t_scale = scale_t;
            s.description = "T = t / " + fmt(scale_t) + " s, Z = x_front / " + fmt(scale_x) +
                            " m, H = height / " + fmt(scale_x) + " m";
        }
        return s;
    }
};

std::string json_number(double v) {
    return std::isfinite(v) ? fmt(v) : "null";
}

fs::path figures_script() {
    if (const char* env = std::getenv("SEDISPH_POST_FIGURES"))
        return env;
    return SEDISPH_POST_FIGURES_PY;
}

/// Run this program again with args (for the curve steps of compare --case); returns its
/// exit code.
int run_self(std::vector<std::string> args) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
        throw PostError("cannot find the sedisph-post executable: " + ec.message());
    args.insert(args.begin(), self.string());
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    const pid_t pid = fork();
    if (pid < 0)
        throw PostError("cannot start " + self.string());
    if (pid == 0) {
        execv(self.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}

/// compare RUN --case CASE: every [[metric]] of CASE/expect.toml (curve subcommand, columns,
/// reference file of the case, headline metric, optional tolerance; read strictly by
/// read_expect, expect.hpp); writes the metrics of all of them as one JSON object (default
/// RUN/metrics.json). Exit 1 if a tolerance fails.
int compare_case(const fs::path& run, const fs::path& case_dir, fs::path json_out) {
    const fs::path expect = case_dir / "expect.toml";
    const std::vector<ExpectMetric> metrics = read_expect(expect);
    if (json_out.empty())
        json_out = run / "metrics.json";
    fs::create_directories(run / "metrics");
    std::ostringstream j;
    j << "{\n  \"run\": \"" << run.string() << "\",\n  \"case\": \"" << case_dir.string()
      << "\",\n  \"metrics\": {";
    bool all_pass = true, first = true;
    for (const ExpectMetric& m : metrics) {
        const std::string& name = m.name;
        const std::string& error = m.error;
        const double tolerance = m.tolerance;
        std::vector<std::string> args{"-q"};
        for (const std::string& v : m.curve)
            args.push_back(v == "{run}" ? run.string() : v);
        const fs::path curve_csv = run / "metrics" / (name + ".csv");
        args.insert(args.end(), {"-o", curve_csv.string()});
        if (run_self(args) != 0)
            throw PostError(m.where + ": the curve of metric " + name + " failed");
        const Table rc = read_csv(curve_csv);
        const fs::path& ref_path = m.reference;
        const Table ref = read_csv(ref_path);
        const int cx = rc.column(m.x_column), cy = rc.column(m.y_column);
        if (cx < 0 || cy < 0)
            throw PostError(curve_csv.string() + ": no column " +
                            (cx < 0 ? m.x_column : m.y_column));
        const Metrics r =
            compare_curves(rc.values(static_cast<std::size_t>(cx)),
                           rc.values(static_cast<std::size_t>(cy)), ref.values(0), ref.values(1));
        check_coverage(r, ref_path.string(), m.x_column, false);
        const double value = metric_value(r, error);
        const bool pass = std::isnan(tolerance) || value <= tolerance;
        all_pass = all_pass && pass;
        // The verdict is the command's result, not progress: -q does not hide it.
        std::cout << "compare --case: " << name << ": " << error << " " << fmt(value)
                  << (std::isnan(tolerance) ? ""
                                            : (pass ? " <= " : " > ") + std::string("tolerance ") +
                                                  fmt(tolerance) + (pass ? " PASS" : " FAIL"))
                  << " (" << r.n << " points"
                  << (r.n_gap ? ", " + std::to_string(r.n_gap) + " in gaps of the run curve" : "")
                  << (r.n_ref_nan ? ", " + std::to_string(r.n_ref_nan) + " nan in the reference"
                                  : "")
                  << ")\n";
        j << (first ? "" : ",") << "\n    \"" << name << "\": {\"n\": " << r.n
          << ", \"n_outside\": " << r.n_outside << ", \"n_gap\": " << r.n_gap
          << ", \"n_ref_nan\": " << r.n_ref_nan << ", \"rmse\": " << json_number(r.rmse)
          << ", \"max_abs\": " << json_number(r.max_abs)
          << ", \"mean_rel\": " << json_number(r.mean_rel)
          << ", \"max_rel\": " << json_number(r.max_rel) << ", \"error\": \"" << error
          << "\", \"value\": " << json_number(value)
          << ", \"tolerance\": " << json_number(tolerance)
          << ", \"pass\": " << (pass ? "true" : "false") << "}";
        first = false;
    }
    j << "\n  },\n  \"pass\": " << (all_pass ? "true" : "false") << "\n}\n";
    write_text_atomically(json_out, j.str());
    return all_pass ? 0 : 1;
}

int run_python(const std::string& python, std::vector<std::string> args) {
    const fs::path script = figures_script();
    if (!fs::exists(script))
        throw PostError(script.string() +
                        ": the figure script is missing (set SEDISPH_POST_FIGURES)");
    if (!fs::exists(python))
        throw PostError(python + ": no such Python (use --python)");
    args.insert(args.begin(), {python, script.string()});
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    const pid_t pid = fork();
    if (pid < 0)
        throw PostError("cannot start " + python);
    if (pid == 0) {
        execv(python.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status))
        throw PostError(script.string() + " was killed");
    const int rc = WEXITSTATUS(status);
    if (rc == 127)
        throw PostError("cannot run " + python);
    return rc == 0 ? 0 : 2;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"sedisph-post: extract lines, fields, probes and error metrics from SediSPH "
                 "run folders (docs/postprocess.md)"};
    app.require_subcommand(1);
    app.fallthrough(); // -q is accepted after the subcommand too
    app.footer("Exit codes: 0 ok, 1 compare tolerance exceeded, 2 bad input or command line.");
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet, "No progress messages on standard error");
    int exit_code = 0;

    // ---- front
    std::string run_dir, phase = "water", out;
    FrontOptions fo;
    double bed_y = std::nan(""), back_x = std::nan("");
    ScalingArgs front_scaling;
    auto* front = app.add_subcommand(
        "front", "Front position at the bed and height at the back wall of a phase, per frame");
    front->add_option("RUN", run_dir, "Run folder (holding run.pvd)")->required();
    front->add_option("--phase", phase, "Phase name")->capture_default_str();
    front->add_option("-o,--output", out, "Output CSV (default: standard output)");
    // The method options of front, also of compare --quantity.
    auto add_front_options = [&](CLI::App* c) {
        return std::vector<CLI::Option*>{
            c->add_option("--max-gap", fo.max_gap_dx, "Bridge dry gaps up to this many dx")
                ->capture_default_str()
                ->check(non_negative_number),
            c->add_option("--bed-y", bed_y,
                          "A level bed [m] (default: the walls' surface under the phase; "
                          "docs/postprocess.md)")
                ->check(finite_number),
            c->add_option("--back-x", back_x, "Back wall x [m] (default: leftmost particle - dx/2)")
                ->check(finite_number)};
    };
    add_front_options(front);
    front_scaling.add(front);
    front->footer("Example: sedisph-post front /tmp/post_mm --phase water --nondim martin-moyce "
                  "--a 0.05715 -o front.csv");
    auto fill_front = [&] {
        fo.phase = phase;
        fo.scaling = front_scaling.get();
        if (!std::isnan(bed_y))
            fo.bed_y = bed_y;
        if (!std::isnan(back_x))
            fo.back_x = back_x;
    };
    front->callback([&] {
        fill_front();
        write_and_say(out, front_table(open_run(run_dir), fo, !quiet), quiet);
    });

    // ---- compare
    std::string reference, quantity, curve, xcol, ycol, rxcol, rycol, json, metric = "rmse";
    double tolerance = std::nan("");
    auto* compare = app.add_subcommand(
        "compare", "Error metrics of a run curve against reference points (exit 1 if above "
                   "--tolerance)");
    compare->add_option("RUN", run_dir, "Run folder (with --quantity)");
    compare->add_option("--reference", reference,
                        "Reference CSV ('#' comments, header line); required without --case");
    auto* compare_quantity =
        compare->add_option("--quantity", quantity, "Compute the run curve: front or height")
            ->check(CLI::IsMember({"front", "height"}));
    compare->add_option("--curve", curve, "Or read the run curve from a CSV (e.g. from front)");
    compare->add_option("--phase", phase, "Phase for --quantity")->capture_default_str();
    compare->add_option("--x-column", xcol, "Run curve abscissa column");
    compare->add_option("--y-column", ycol, "Run curve value column");
    compare->add_option("--ref-x-column", rxcol, "Reference abscissa (default: first column)");
    compare->add_option("--ref-y-column", rycol, "Reference value (default: second column)");
    compare->add_option("--tolerance", tolerance, "Fail (exit 1) if the metric exceeds this")
        ->check(non_negative_number);
    compare->add_option("--metric", metric, "Metric checked by --tolerance")
        ->capture_default_str()
        ->check(CLI::IsMember(std::vector<std::string>(metric_names.begin(), metric_names.end())));
    compare->add_option("--json", json, "Also write the metrics as JSON");
    std::string case_dir;
    compare->add_option("--case", case_dir,
                        "Run every comparison of CASE/expect.toml on RUN; writes RUN/metrics.json "
                        "(or --json), exit 1 if a tolerance there fails");
    for (CLI::Option* opt : add_front_options(compare))
        opt->needs(compare_quantity)->description(opt->get_description() + " (as front)");
    ScalingArgs compare_scaling;
    compare_scaling.add(compare);
    compare->footer(
        "Example: sedisph-post compare /tmp/post_mm --quantity front --nondim martin-moyce "
        "--reference cases/dambreak_martin_moyce/"
        "damBreak_MartinMoyce1952_Table2_front_n2eq2_a2.25in.csv --json front_error.json");
    compare->callback([&] {
        if (!case_dir.empty()) {
            if (run_dir.empty())
                throw PostError("compare --case needs the RUN folder");
            exit_code = compare_case(run_dir, case_dir, json);
            return;
        }
        if (curve.empty() == quantity.empty())
            throw PostError("compare: give either RUN --quantity front|height or --curve FILE");
        if (reference.empty())
            throw PostError("compare: --reference FILE is required (or --case CASE)");
        const Table ref = read_csv(reference);
        const auto col = column_of;
        if (ref.names.size() < 2 && (rxcol.empty() || rycol.empty()))
            throw PostError(reference + ": needs at least two columns");
        const std::string rx = rxcol.empty() ? ref.names[0] : rxcol;
        const std::string ry = rycol.empty() ? ref.names[1] : rycol;
        Table run_curve;
        fs::path run_file;
        std::string dx = "time_s", dy;
        if (!curve.empty()) {
            run_curve = read_csv(curve);
            run_file = curve;
            dx = run_curve.names[0];
            // The second column, passing over kernel sums: a probe CSV's first value column is
            // p0_kernel_sum (how wet the probe is), not a quantity to compare.
            dy = run_curve.names.size() > 1 ? run_curve.names[1] : run_curve.names[0];
            for (std::size_t c = 1; c < run_curve.names.size(); ++c)
                if (!run_curve.names[c].ends_with("kernel_sum")) {
                    dy = run_curve.names[c];
                    break;
                }
        } else {
            if (run_dir.empty())
                throw PostError("compare --quantity needs the RUN folder");
            fill_front();
            fo.scaling = compare_scaling.get();
            run_curve = front_table(open_run(run_dir), fo, !quiet);
            say(run_curve.warnings, run_curve.notes, quiet);
            run_file = fs::path(run_dir) / "run.pvd";
            dy = quantity == "front" ? "x_front_m" : "height_back_m";
        }
        // Default: the reference's column names if the run curve has them.
        const std::string cx = !xcol.empty() ? xcol : run_curve.column(rx) >= 0 ? rx : dx;
        const std::string cy = !ycol.empty() ? ycol : run_curve.column(ry) >= 0 ? ry : dy;
        // A reference whose columns the run curve does not have is compared with the curve's
        // first columns: say so, since those may be another quantity (another gauge).
        std::vector<std::string> fallback;
        if (!curve.empty() && xcol.empty() && cx != rx)
            fallback.push_back(curve + " has no column \"" + rx +
                               "\" (the reference's x): using \"" + cx +
                               "\"; name it with --x-column");
        if (!curve.empty() && ycol.empty() && cy != ry)
            fallback.push_back(curve + " has no column \"" + ry +
                               "\" (the reference's y): using \"" + cy +
                               "\"; name it with --y-column");
        say(fallback, {}, quiet);
        const Metrics m = compare_curves(run_curve.values(col(run_curve, cx, run_file)),
                                         run_curve.values(col(run_curve, cy, run_file)),
                                         ref.values(col(ref, rx, reference)),
                                         ref.values(col(ref, ry, reference)));
        check_coverage(m, reference, cx, quiet);
        const double value = metric_value(m, metric);
        const bool checked = !std::isnan(tolerance);
        const bool pass = !checked || value <= tolerance;
        std::cout << "compare: run " << cy << "(" << cx << ") from " << run_file.string()
                  << "\n         reference " << ry << "(" << rx << ") from " << reference << "\n"
                  << "  points used     " << m.n << " (outside the run range: " << m.n_outside
                  << (m.n_gap ? ", in gaps of the run curve: " + std::to_string(m.n_gap) : "")
                  << (m.n_ref_nan ? ", not numbers in the reference: " + std::to_string(m.n_ref_nan)
                                  : "")
                  << ")\n"
                  << "  rmse            " << fmt(m.rmse) << "\n"
                  << "  max_abs         " << fmt(m.max_abs) << "\n"
                  << "  mean_rel        " << fmt(m.mean_rel) << "\n"
                  << "  max_rel         " << fmt(m.max_rel) << "\n"
                  << "  peak run        " << fmt(m.run_peak_y) << " at " << fmt(m.run_peak_x)
                  << "\n"
                  << "  peak reference  " << fmt(m.ref_peak_y) << " at " << fmt(m.ref_peak_x)
                  << "\n";
        if (checked)
            std::cout << "  " << metric << " " << fmt(value) << (pass ? " <= " : " > ")
                      << "tolerance " << fmt(tolerance) << ": " << (pass ? "PASS" : "FAIL") << "\n";
        if (!json.empty()) {
            std::ostringstream j;
            j << "{\n  \"run\": \"" << run_file.string() << "\",\n  \"reference\": \"" << reference
              << "\",\n  \"run_columns\": [\"" << cx << "\", \"" << cy
              << "\"],\n  \"reference_columns\": [\"" << rx << "\", \"" << ry << "\"],\n"
              << "  \"n\": " << m.n << ",\n  \"n_outside\": " << m.n_outside << ",\n"
              << "  \"n_gap\": " << m.n_gap << ",\n  \"n_ref_nan\": " << m.n_ref_nan << ",\n"
              << "  \"rmse\": " << json_number(m.rmse) << ",\n"
              << "  \"max_abs\": " << json_number(m.max_abs) << ",\n"
              << "  \"mean_rel\": " << json_number(m.mean_rel) << ",\n"
              << "  \"max_rel\": " << json_number(m.max_rel) << ",\n"
              << "  \"run_peak\": {\"x\": " << json_number(m.run_peak_x)
              << ", \"y\": " << json_number(m.run_peak_y) << "},\n"
              << "  \"reference_peak\": {\"x\": " << json_number(m.ref_peak_x)
              << ", \"y\": " << json_number(m.ref_peak_y) << "},\n"
              << "  \"metric\": \"" << metric << "\",\n  \"tolerance\": " << json_number(tolerance)
              << ",\n  \"pass\": " << (pass ? "true" : "false") << "\n}\n";
            write_text_atomically(json, j.str());
        }
        if (!pass)
            exit_code = 1;
    });

    // ---- surface and interface
    std::string times_s, between;
    bool all = false;
    // The frame selection both subcommands share: --times t1,t2,... or --all.
    auto add_frame_options = [&](CLI::App* sub, const std::string& times_help) {
        auto* t = sub->add_option("--times", times_s, times_help);
        sub->add_flag("--all", all, "Every frame")->excludes(t);
    };
    auto selected_times = [&](const std::string& command) {
        if (!all && times_s.empty())
            throw PostError(command + ": give --times t1,t2,... or --all");
        return all ? std::vector<double>{} : parse_list(times_s, "--times");
    };
    auto* surface = app.add_subcommand("surface", "Free-surface polylines of a phase");
    surface->add_option("RUN", run_dir, "Run folder")->required();
    surface->add_option("--phase", phase, "Phase name")->capture_default_str();
    add_frame_options(surface, "Times t1,t2,... [s] (nearest frames)");
    surface->add_option("-o,--output", out, "Output CSV")->required();
    surface->footer("Example: sedisph-post surface /tmp/post_mm --phase water --times "
                    "0.05,0.1 -o surface.csv");
    surface->callback([&] {
        write_and_say(
            out, surface_table(open_run(run_dir), phase, selected_times("surface"), !quiet), quiet);
    });

    auto* interface = app.add_subcommand("interface", "Polylines between two phases");
    interface->add_option("RUN", run_dir, "Run folder")->required();
    interface->add_option("--between", between, "Two phases A,B (e.g. sediment,water)")->required();
    add_frame_options(interface, "Times t1,t2,... [s] (nearest frames)");
    interface->add_option("-o,--output", out, "Output CSV")->required();
    interface->footer("Example: sedisph-post interface RUN --between sediment,water --all -o "
                      "interface.csv");
    interface->callback([&] {
        const auto names = split_names(between);
        if (names.size() != 2)
            throw PostError("--between: give two phase names A,B");
        write_and_say(out,
                      interface_table(open_run(run_dir), names[0], names[1],
                                      selected_times("interface"), !quiet),
                      quiet);
    });

    // ---- probe
    std::string at, fields = "pressure,velocity", gauge;
    auto* probe = app.add_subcommand("probe", "Time series at fixed points, or wave gauges");
    probe->add_option("RUN", run_dir, "Run folder")->required();
    auto* pa = probe->add_option("--at", at, "Points x,y;x,y;... [m]");
    probe->add_option("--fields", fields, "pressure,velocity,density")->capture_default_str();
    auto* pg = probe->add_option("--gauge", gauge, "Wave gauges at x1,x2,... [m]");
    pa->excludes(pg);
    probe->add_option("-o,--output", out, "Output CSV (default: standard output)");
    probe->footer("Example: sedisph-post probe /tmp/post_mm --at \"0.2,0.005;0.05,0.01\" "
                  "--fields pressure,velocity -o probes.csv\n"
                  "         sedisph-post probe /tmp/post_mm --gauge 0.1,0.2 -o gauges.csv");
    probe->callback([&] {
        if (at.empty() == gauge.empty())
            throw PostError("probe: give --at x,y;... or --gauge x,...");
        const Run run = open_run(run_dir);
        if (!at.empty())
            write_and_say(
                out,
                probe_table(run, parse_points(at), split_names_strict(fields, "--fields"), !quiet),
                quiet);
        else
            write_and_say(out, gauge_table(run, parse_list(gauge, "--gauge"), !quiet), quiet);
    });

    // ---- field
    FieldOptions fdo;
    std::string box;
    auto* field =
        app.add_subcommand("field", "Velocity, pressure, fractions on a grid (.vti+.csv)");
    field->add_option("RUN", run_dir, "Run folder")->required();
    field->add_option("--time", fdo.time, "Time [s] (nearest frame)")
        ->required()
        ->check(finite_number);
    field->add_option("--grid", fdo.spacing, "Grid spacing [m]")
        ->required()
        ->check(positive_number);
    field->add_option("--box", box, "x0,y0,x1,y1 [m] (default: all particles)");
    field->add_option("-o,--output", out, "Output .vti (a .csv is written beside it)")->required();
    field->footer("Example: sedisph-post field /tmp/post_mm --time 0.1 --grid 0.002 -o f.vti");
    field->callback([&] {
        if (!box.empty()) {
            const auto b = parse_list(box, "--box");
            if (b.size() != 4 || !(b[2] > b[0]) || !(b[3] > b[1]))
                throw PostError("--box: give x0,y0,x1,y1 with x1 > x0 and y1 > y0");
            fdo.box = std::array<double, 4>{b[0], b[1], b[2], b[3]};
        }
        fdo.quiet = quiet;
        say(write_field(open_run(run_dir), fdo, out), {}, quiet);
    });

    // ---- figure
    std::string python = "/usr/bin/python3", fig_curve, fig_ref;
    double fig_time = std::nan("");
    auto* figure = app.add_subcommand("figure", "PNG figures (Python + matplotlib)");
    figure->require_subcommand(1);
    figure->add_option("--python", python, "Python with numpy, matplotlib, vtk")
        ->capture_default_str();
    std::vector<std::string> fig_curves, fig_labels, fig_refs;
    double fig_x_max = std::nan("");
    auto* ffront = figure->add_subcommand("front", "Run curves over reference points");
    ffront->add_option("--curve", fig_curves, "Run curve CSV (from front); repeat for several")
        ->required();
    ffront->add_option("--label", fig_labels,
                       "Legend label of each --curve, in order (default: the file names)");
    ffront->add_option("--reference", fig_refs, "Reference CSV (points); repeat for several");
    ffront->add_option("--x-column", xcol, "Curve abscissa (default: reference's or first)");
    ffront->add_option("--y-column", ycol, "Curve value (default: reference's or second)");
    ffront->add_option("--x-max", fig_x_max, "Right end of the x axis (default: the data)")
        ->check(finite_number);
    ffront->add_option("-o,--output", out, "Output PNG")->required();
    ffront->footer("Example: sedisph-post figure front --curve a20/front.csv --label a/20 "
                   "--curve a40/front.csv --label a/40 --x-column T --y-column Z --reference "
                   "cases/dambreak_martin_moyce/"
                   "damBreak_MartinMoyce1952_Table2_front_n2eq2_a2.25in.csv -o front.png");
    ffront->callback([&] {
        // The columns figures.py draws: a reference's first two, a curve's --x-column and
        // --y-column, else the first reference's names if it has them, else its first two.
        std::vector<std::string> a{"front", "-o", out};
        std::string rx, ry;
        double x_min = HUGE_VAL;
        fs::path x_min_file;
        const auto lowest = [&](double x, const fs::path& file) {
            if (x < x_min) {
                x_min = x;
                x_min_file = file;
            }
        };
        for (const std::string& r : fig_refs) {
            const Table t = read_csv(r);
            if (t.names.size() < 2)
                throw PostError(r + ": a reference needs two columns (x, y)");
            if (rx.empty()) {
                rx = t.names[0];
                ry = t.names[1];
            }
            lowest(smallest_finite_x(t, 0, 1, r), r);
        }
        for (const std::string& c : fig_curves) {
            const Table t = read_csv(c);
            const std::size_t x_default = t.column(rx) >= 0 ? column_of(t, rx, c) : 0;
            const std::size_t y_default = t.column(ry) >= 0 ? column_of(t, ry, c) : 1;
            if (y_default >= t.names.size() && ycol.empty())
                throw PostError(c + ": a curve needs two columns (x, y) or --y-column");
            const std::size_t cx = xcol.empty() ? x_default : column_of(t, xcol, c);
            const std::size_t cy = ycol.empty() ? y_default : column_of(t, ycol, c);
            lowest(smallest_finite_x(t, cx, cy, c), c);
            a.insert(a.end(), {"--curve", c});
        }
        if (!std::isnan(fig_x_max) && !(fig_x_max > x_min))
            throw PostError("--x-max " + fmt(fig_x_max) +
                            ": must be above the smallest x of the data, " + fmt(x_min) + " (in " +
                            x_min_file.string() + ")");
        for (const std::string& l : fig_labels)
            a.insert(a.end(), {"--label", l});
        for (const std::string& r : fig_refs)
            a.insert(a.end(), {"--reference", r});
        if (!xcol.empty())
            a.insert(a.end(), {"--x-column", xcol});
        if (!ycol.empty())
            a.insert(a.end(), {"--y-column", ycol});
        if (!std::isnan(fig_x_max))
            a.insert(a.end(), {"--x-max", fmt(fig_x_max)});
        exit_code = run_python(python, a);
    });
    auto* fsurf = figure->add_subcommand("surface", "Surface polylines (from surface/interface)");
    fsurf->add_option("--curve", fig_curve, "Polyline CSV (time_s,line,x_m,y_m)")->required();
    fsurf->add_option("--reference", fig_ref, "Reference points CSV (x, y columns)");
    fsurf->add_option("-o,--output", out, "Output PNG")->required();
    fsurf->footer("Example: sedisph-post figure surface --curve surface.csv -o surface.png");
    fsurf->callback([&] {
        read_csv(fig_curve);
        std::vector<std::string> a{"surface", "--curve", fig_curve, "-o", out};
        if (!fig_ref.empty()) {
            read_csv(fig_ref);
            a.insert(a.end(), {"--reference", fig_ref});
        }
        exit_code = run_python(python, a);
    });
    auto* fsnap = figure->add_subcommand(
        "snapshot", "Particles coloured by velocity magnitude (one colour map per phase)");
    fsnap->add_option("RUN", run_dir, "Run folder")->required();
    fsnap->add_option("--time", fig_time, "Time [s] (nearest frame; default: last)")
        ->check(finite_number);
    fsnap->add_option("-o,--output", out, "Output PNG")->required();
    fsnap->footer("Example: sedisph-post figure snapshot /tmp/post_mm --time 0.1 -o snap.png");
    fsnap->callback([&] {
        const Run run = open_run(run_dir);
        const std::size_t k =
            std::isnan(fig_time) ? run.frames.size() - 1 : nearest_frame(run, fig_time);
        const Frame f = read_frame(run.frames[k].file); // validates before Python sees it
        exit_code = run_python(python, {"snapshot", "--frame", f.file.string(), "-o", out});
    });

    // ---- paraview
    auto* paraview = app.add_subcommand("paraview", "Write RUN/view.py, a ParaView script");
    paraview->add_option("RUN", run_dir, "Run folder")->required();
    paraview->footer("Example: sedisph-post paraview /tmp/post_mm && pvbatch /tmp/post_mm/view.py "
                     "--screenshot view.png");
    paraview->callback([&] {
        const Run run = open_run(run_dir);
        const fs::path file = run.dir / "view.py";
        write_text_atomically(file, paraview_script(run));
        // Debian 12's python3-paraview cannot be installed beside libvtk9-dev, so
        // scripts/install-deps.sh unpacks it under /opt/sedisph; pvbatch finds its modules
        // only through PYTHONPATH, and a screenshot without a display needs xvfb-run.
        const fs::path site = "/opt/sedisph/python3-paraview/usr/lib/python3/dist-packages";
        const std::string env =
            fs::is_directory(site) ? "PYTHONPATH=" + site.string() + " " : std::string();
        std::cout << "wrote " << file.string() << "\n  paraview --script=" << file.string()
                  << "\n  " << env << "pvbatch " << file.string() << " --check"
                  << "\n  xvfb-run -a env " << env << "pvbatch " << file.string()
                  << " --screenshot out.png [--time T]\n";
    });

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const PostError& e) {
        std::cerr << "sedisph-post: error: " << e.what() << std::endl;
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sedisph-post: error: " << e.what() << std::endl;
        return 2;
    }
    return exit_code;
}
