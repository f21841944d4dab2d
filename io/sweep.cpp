#include "sweep.hpp"

#include "atomic_file.hpp"
#include "run.hpp"
#include "scene_reader.hpp"

#include "postprocess/expect.hpp"
#include "postprocess/metrics.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace sedisph::io {

namespace fs = std::filesystem;

namespace {

struct Metric {
    std::string name;
    std::vector<std::string> curve; // sedisph-post arguments, {run} = the run folder
    std::string x_column, y_column;
    fs::path reference;
    std::string error = "rmse";
};

struct Vary {
    std::string key;
    std::vector<std::string> values;
};

struct Case {
    std::string name;                               // r000, r001, ...
    std::vector<std::string> values;                // one per Vary
    std::vector<std::string> sets;                  // key=value
    fs::path dir;                                   // SWEEP_DIR/runs/rNNN
    std::vector<std::vector<std::string>> commands; // run, then the metric steps
    int run_exit = -1;                              // -1: not run by this process
    double process_seconds = NAN;
    bool metric_failed = false;
    std::string expected; // resolved_toml of the case's scene, without the revision
};

const auto& metric_keys = post::metric_names; // one column per metric, in this order

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

/// A CSV field (RFC 4180): as it is, or in double quotes with its quotes doubled when it
/// holds a comma, a quote or a line break.
std::string csv_field(const std::string& v) {
    if (v.find_first_of(",\"\r\n") == std::string::npos)
        return v;
    std::string q = "\"";
    for (const char ch : v)
        q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

/// A value as one cell of a GitHub-flavoured Markdown table: a '|' would end the cell,
/// a line break the row.
std::string md_cell(const std::string& v) {
    std::string c;
    for (const char ch : v)
        c += ch == '|'                  ? std::string("\\|")
             : ch == '\n' || ch == '\r' ? std::string(" ")
                                        : std::string(1, ch);
    return c;
}

std::string shell_quote(const std::string& s) {
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) ||
               std::string("-_./=:,+@%").find(c) != std::string::npos;
    });
    if (plain)
        return s;
    std::string o = "'";
    for (char c : s)
        o += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return o + "'";
}

std::string join_command(const std::vector<std::string>& argv) {
    std::string o;
    for (const auto& a : argv)
        o += (o.empty() ? "" : " ") + shell_quote(a);
    return o;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream o;
    o << in.rdbuf();
    return o.str();
}

/// The warnings a run printed (its log's lines that start with "warning: ", without that
/// prefix): a geometry that a varied value changed, e.g. a spacing that leaves a gap at a
/// gate, shows in the sweep's table rather than only in a log nobody opens.
std::vector<std::string> log_warnings(const fs::path& log) {
    std::vector<std::string> out;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("warning: ", 0) == 0)
            out.push_back(line.substr(9));
    return out;
}

/// The value after "key": in a flat JSON object (summary.json, compare --json).
std::optional<std::string> json_raw(const std::string& text, const std::string& key) {
    const std::string k = "\"" + key + "\"";
    auto pos = text.find(k);
    if (pos == std::string::npos)
        return std::nullopt;
    pos = text.find(':', pos + k.size());
    if (pos == std::string::npos)
        return std::nullopt;
    ++pos;
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
        ++pos;
    if (pos < text.size() && text[pos] == '"') {
        std::string s;
        for (++pos; pos < text.size() && text[pos] != '"'; ++pos) {
            if (text[pos] == '\\' && pos + 1 < text.size())
                ++pos;
            s += text[pos];
        }
        return s;
    }
    const auto end = text.find_first_of(",}\n", pos);
    return trim(text.substr(pos, end - pos));
}

double json_number(const std::string& text, const std::string& key) {
    const auto v = json_raw(text, key);
    if (!v)
        return NAN;
    char* end = nullptr;
    const double d = std::strtod(v->c_str(), &end);
    return end != v->c_str() ? d : NAN;
}

std::string fmt(double v, int sig = 4) {
    if (!std::isfinite(v))
        return "nan";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", sig, v);
    return b;
}

/// The metrics of CASE/expect.toml, read (strictly) as `sedisph-post compare --case` reads
/// them (postprocess/expect.hpp).
std::vector<Metric> read_expect(const fs::path& case_dir) {
    std::vector<Metric> out;
    for (post::ExpectMetric& e : post::read_expect(case_dir / "expect.toml"))
        out.push_back({e.name, std::move(e.curve), e.x_column, e.y_column, e.reference, e.error});
    return out;
}

// SIGINT/SIGTERM to the sweep: no further run starts, the signal is passed on to the runs in
// progress (which finish their step, write a last frame and a checkpoint, and exit 130),
// and the sweep tabulates what it has and exits 130. A Ctrl-C reaches the runs directly as
// well (one process group); `kill -INT PID` of the sweep alone reaches them through here.
volatile std::sig_atomic_t g_stop = 0;
std::atomic<bool> g_forwarding{false}; // while the runs go: pass the signal on
constexpr std::size_t max_children = 256;
std::atomic<pid_t> g_children[max_children]; // running child pids, 0: free slot

extern "C" void on_stop_signal(int sig) {
    g_stop = sig;
    if (!g_forwarding.load())
        return;
    for (auto& c : g_children)
        if (const pid_t pid = c.load(); pid > 0)
            kill(pid, sig);
}

/// Run argv with stdout and stderr appended to log; the exit code (128 + signal).
int spawn_wait(const std::vector<std::string>& argv, const fs::path& log) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return 127;
    std::atomic<pid_t>* slot = nullptr;
    for (auto& c : g_children) {
        pid_t free = 0;
        if (c.compare_exchange_strong(free, pid)) {
            slot = &c;
            break;
        }
    }
    if (g_forwarding.load() && g_stop && slot) // the signal came before the registration
        kill(pid, g_stop);
    int status = 0;
    int w = 0;
    while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
    if (slot)
        slot->store(0);
    if (w < 0)
        return 127;
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

fs::path self_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path(".") : exe.parent_path();
}

// The Pareto figure: the headline error against wall time, the front joined.
const char* pareto_py =
    R"PY(# Written by `sedisph sweep`: the Pareto figure of sweep.csv (error against wall time).
# Usage: /usr/bin/python3 pareto.py sweep.csv pareto.png
import csv, os, sys, textwrap
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker

src, out = sys.argv[1], sys.argv[2]
rows = [r for r in csv.DictReader(open(src)) if r["error"] not in ("", "nan")]
first = open(src).readline().strip().split(",")
vary = first[1:first.index("status")]
# Label each point with the values that change across the sweep only.
vary = [k for k in vary if len({r[k] for r in rows}) > 1] or vary
# Left: wall time (noisy on a shared machine); right: the work, particles x steps x 2
# force evaluations x mean neighbours (deterministic), each with its own Pareto front.
fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
e = [float(r["error"]) for r in rows]
name = rows[0]["error_name"] if rows else "error"
for ax, col, xlabel in [(axes[0], "wall_seconds", "wall time [s]"),
                        (axes[1], "pair_evaluations", "pair evaluations (deterministic work)")]:
    t = [float(r[col]) for r in rows]
    front = [not any((tj <= ti and ej <= ei and (tj < ti or ej < ei))
                     for tj, ej in zip(t, e)) for ti, ei in zip(t, e)]
    ax.scatter(t, e, c=["C3" if f else "C0" for f in front], zorder=3)
    for r, ti, ei in zip(rows, t, e):
        label = ", ".join(f"{k.split('.')[-1]}={r[k]}" for k in vary)
        ax.annotate(label, (ti, ei), fontsize=7, xytext=(4, 3), textcoords="offset points")
    pf = sorted((ti, ei) for ti, ei, f in zip(t, e, front) if f)
    if pf:
        ax.plot([p[0] for p in pf], [p[1] for p in pf], "C3--", lw=1, label="Pareto front")
        ax.legend()
    if t and max(t) > 10 * min(t):
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel(xlabel)
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_ylabel(name)
title = os.path.join(os.path.dirname(os.path.abspath(src)), "title.txt")
if os.path.exists(title):
    fig.suptitle(textwrap.fill(open(title).read().strip(), 150), fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=120)
)PY";

} // namespace

std::vector<std::string> split_values(const std::string& list) {
    std::vector<std::string> out;
    std::string cur;
    int depth = 0;
    char quote = 0;
    for (char c : list) {
        if (quote) {
            if (c == quote)
                quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && depth == 0) {
            out.push_back(trim(cur));
            cur.clear();
            continue;
        }
        cur += c;
    }
    out.push_back(trim(cur));
    return out;
}

CLI::App* add_sweep_subcommand(CLI::App& app, SweepOptions& o) {
    CLI::App* s = app.add_subcommand(
        "sweep", "Run every combination of --vary values as its own `sedisph run`, measure each "
                 "against the case's reference (expect.toml), and write sweep.csv, sweep.md and "
                 "pareto.png (without an expect.toml: the runs are timed only, no pareto.png; "
                 "docs/speed-accuracy.md)");
    s->add_option("scene", o.scene, "Scene file (TOML)")->required();
    s->add_option("--vary", o.vary,
                  "key=v1,v2,... (repeatable; every combination is run; values are TOML as "
                  "for run --set, commas inside [] or quotes do not split)")
        ->required()
        ->allow_extra_args(false);
    s->add_option("-o,--output", o.out_dir, "Sweep folder (runs/rNNN, sweep.csv, ...)")->required();
    s->add_option("--jobs", o.jobs, "Runs at the same time (default 1)")->check(CLI::Range(1, 256));
    s->add_option("--threads", o.threads, "--threads of each run (default: all cores)")
        ->check(CLI::Range(1, 1024));
    s->add_option("--metrics", o.metrics_dir,
                  "Case folder holding expect.toml (default: the scene's folder, if it has one)");
    s->add_option("--python", o.python, "Python with matplotlib for pareto.png")
        ->capture_default_str();
    s->add_flag("--list-commands", o.list_commands,
                "Print one shell command per run (run + metrics) and run nothing; afterwards "
                "`sedisph sweep ... --collect` writes the tables");
    s->add_flag("--collect", o.collect, "Run nothing: tabulate the runs already in the folder");
    s->add_flag("--overwrite", o.overwrite,
                "Replace the runs of an earlier sweep in the folder (each run gets --overwrite)");
    s->footer("Example: sedisph sweep cases/hydrostatic/scene.toml --vary discretisation.dx=0.04,"
              "0.02 --vary time.cfl=0.1,0.2 -o runs/sweep_hs --jobs 1");
    return s;
}

int run_sweep(const SweepOptions& o) {
    // Parse the axes and check every combination before anything runs.
    std::vector<Vary> axes;
    for (const auto& v : o.vary) {
        const auto eq = v.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == v.size()) {
            std::cerr << "error: --vary " << v << ": expected key=v1,v2,...\n";
            return exit_bad_input;
        }
        Vary a{trim(v.substr(0, eq)), split_values(v.substr(eq + 1))};
        for (const auto& x : a.values)
            if (x.empty()) {
                std::cerr << "error: --vary " << v << ": empty value\n";
                return exit_bad_input;
            }
        for (const auto& b : axes)
            if (b.key == a.key) {
                std::cerr << "error: --vary " << a.key << " given twice\n";
                return exit_bad_input;
            }
        axes.push_back(std::move(a));
    }
    std::size_t total = 1;
    for (const auto& a : axes)
        total *= a.values.size();

    const fs::path scene_path = fs::absolute(o.scene);
    const fs::path out = fs::absolute(o.out_dir);
    std::vector<Metric> metrics;
    try {
        const fs::path case_dir =
            o.metrics_dir.empty() ? scene_path.parent_path() : fs::absolute(o.metrics_dir);
        if (!o.metrics_dir.empty() || fs::exists(case_dir / "expect.toml"))
            metrics = read_expect(case_dir);
        else if (!o.list_commands)
            std::cout << "sweep: no expect.toml in " << case_dir.string()
                      << " and no --metrics: runs are timed, not measured (no error columns, "
                         "no pareto.png)"
                      << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_bad_input;
    }

    const fs::path bin = self_dir();
    const std::string sedisph = (bin / "sedisph").string();
    const std::string post = (bin / "sedisph-post").string();
    std::vector<Case> cases(total);
    for (std::size_t k = 0; k < total; ++k) {
        Case& c = cases[k];
        char name[32];
        std::snprintf(name, sizeof name, "r%03zu", k);
        c.name = name;
        c.dir = out / "runs" / c.name;
        std::size_t rest = k;
        c.values.resize(axes.size());
        for (std::size_t a = axes.size(); a-- > 0;) { // the last axis varies fastest
            c.values[a] = axes[a].values[rest % axes[a].values.size()];
            rest /= axes[a].values.size();
        }
        for (std::size_t a = 0; a < axes.size(); ++a)
            c.sets.push_back(axes[a].key + "=" + c.values[a]);
        try {
            const LoadedScene loaded = read_scene(scene_path.string(), c.sets);
            // What the run's scene.resolved.toml will say.
            c.expected = resolved_toml(resolve_built(loaded.spec, build_checked(loaded)), "");
        } catch (const SceneError& e) {
            std::cerr << "error: " << c.name << ": " << e.what() << "\n";
            return exit_bad_input;
        }
        std::vector<std::string> run{sedisph, "run",          scene_path.string(),
                                     "-o",    c.dir.string(), "-q"};
        if (o.overwrite)
            run.emplace_back("--overwrite");
        if (o.threads > 0) {
            run.emplace_back("--threads");
            run.push_back(std::to_string(o.threads));
        }
        for (const auto& s : c.sets) {
            run.emplace_back("--set");
            run.push_back(s);
        }
        c.commands.push_back(run);
        for (const Metric& m : metrics) {
            const std::string csv = (c.dir / ("metric_" + m.name + ".csv")).string();
            std::vector<std::string> curve{post, "-q"};
            for (const auto& a : m.curve)
                curve.push_back(a == "{run}" ? c.dir.string() : a);
            curve.insert(curve.end(), {"-o", csv});
            c.commands.push_back(curve);
            std::vector<std::string> cmp{post, "-q",          "compare",           "--curve",
                                         csv,  "--reference", m.reference.string()};
            if (!m.x_column.empty())
                cmp.insert(cmp.end(), {"--x-column", m.x_column});
            if (!m.y_column.empty())
                cmp.insert(cmp.end(), {"--y-column", m.y_column});
            cmp.insert(cmp.end(), {"--json", (c.dir / ("metric_" + m.name + ".json")).string()});
            c.commands.push_back(cmp);
        }
    }

    if (o.list_commands) {
        for (const Case& c : cases) {
            std::string line;
            for (const auto& cmd : c.commands)
                line += (line.empty() ? "" : " && ") + join_command(cmd);
            std::cout << line << "\n";
        }
        return exit_ok;
    }

    std::error_code ec;
    // Runs of an earlier sweep in the folder would be refused one by one and then
    // tabulated under this sweep's labels: refuse the sweep instead.
    if (!o.collect && !o.overwrite && fs::is_directory(out / "runs", ec) &&
        !fs::is_empty(out / "runs", ec)) {
        std::cerr << "error: " << (out / "runs").string()
                  << " holds runs of an earlier sweep; pass --overwrite to replace them, "
                     "--collect to tabulate them, or choose another -o\n";
        return exit_bad_input;
    }
    if (!o.collect && o.overwrite && fs::is_directory(out / "runs", ec)) {
        // Run folders of an earlier, larger sweep that this one does not replace.
        std::set<std::string> ours;
        for (const Case& c : cases)
            ours.insert(c.name);
        for (const auto& e : fs::directory_iterator(out / "runs", ec))
            if (!ours.count(e.path().filename().string()) &&
                (fs::exists(e.path() / "run.pvd") || fs::exists(e.path() / "scene.resolved.toml")))
                fs::remove_all(e.path(), ec);
    }
    fs::create_directories(out / "logs", ec);
    if (ec) {
        std::cerr << "error: cannot create " << (out / "logs").string() << ": " << ec.message()
                  << "\n";
        return exit_io;
    }

    if (!o.collect) {
        g_stop = 0;
        struct sigaction sa {
        }, old_int{}, old_term{};
        sa.sa_handler = on_stop_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int);
        sigaction(SIGTERM, &sa, &old_term);
        g_forwarding = true;
        std::atomic<std::size_t> next{0};
        std::mutex print;
        auto worker = [&] {
            for (std::size_t k; !g_stop && (k = next.fetch_add(1)) < cases.size();) {
                Case& c = cases[k];
                const fs::path log = out / "logs" / (c.name + ".log");
                fs::remove(log, ec);
                const auto t0 = std::chrono::steady_clock::now();
                c.run_exit = spawn_wait(c.commands[0], log);
                c.process_seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                // Metrics of a faulted run still measure the valid frames it wrote; an
                // interrupted one is not measured.
                if (c.run_exit == exit_ok || c.run_exit == exit_fault)
                    for (std::size_t s = 1; s < c.commands.size(); ++s)
                        if (spawn_wait(c.commands[s], log) != 0)
                            c.metric_failed = true;
                const std::size_t nw = log_warnings(log).size();
                std::lock_guard lock(print);
                std::cout << "sweep: " << c.name << " (" << k + 1 << "/" << cases.size() << ")";
                for (const auto& s : c.sets)
                    std::cout << " " << s;
                std::cout << ": exit " << c.run_exit << ", " << fmt(c.process_seconds, 3) << " s"
                          << (c.metric_failed ? ", metric failed (see logs/" + c.name + ".log)"
                                              : "")
                          << (nw > 0 ? ", " + std::to_string(nw) + " warning(s) (see logs/" +
                                           c.name + ".log and sweep.md)"
                                     : "")
                          << std::endl;
            }
        };
        std::vector<std::thread> pool;
        for (int j = 0; j < std::min<int>(o.jobs, static_cast<int>(cases.size())); ++j)
            pool.emplace_back(worker);
        for (auto& t : pool)
            t.join();
        g_forwarding = false;
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
        if (g_stop)
            std::cerr << "sweep: stopped by signal " << g_stop << " after "
                      << std::min(next.load(), cases.size()) << " of " << cases.size()
                      << " run(s) started; tabulating what there is\n";
    }

    // A run folder belongs to its case only if its resolved scene is the one the case makes.
    auto label_mismatch = [&](const Case& c) -> std::string {
        const std::string resolved = (c.dir / "scene.resolved.toml").string();
        try {
            if (resolved_toml(read_scene(resolved).spec, "") != c.expected)
                return resolved + " was not made with this case's values";
        } catch (const std::exception& e) {
            return std::string("cannot read its resolved scene: ") + e.what();
        }
        return "";
    };
    // --collect with metrics the runs were not measured with (a --metrics given only now):
    // measure them now, as a live sweep would have, rather than tabulate nan.
    if (o.collect && !metrics.empty())
        for (Case& c : cases) {
            const fs::path sj = c.dir / "summary.json";
            bool unmeasured = false;
            for (const Metric& m : metrics)
                unmeasured = unmeasured || !fs::exists(c.dir / ("metric_" + m.name + ".json"));
            if (!unmeasured || !fs::exists(sj) || !label_mismatch(c).empty())
                continue;
            const std::string status = json_raw(read_text(sj), "status").value_or("");
            if (status != "completed" && status != "fault")
                continue;
            fs::create_directories(out / "logs", ec);
            const fs::path log = out / "logs" / (c.name + ".log");
            for (std::size_t k = 1; k < c.commands.size(); ++k)
                if (spawn_wait(c.commands[k], log) != 0)
                    c.metric_failed = true;
            std::cout << "sweep: " << c.name << ": measured now (no metric file in the run)"
                      << (c.metric_failed ? ", metric failed (see logs/" + c.name + ".log)" : "")
                      << std::endl;
        }

    // Tabulate from the run folders (so --collect and a live sweep give the same table).
    struct Row {
        std::string status;
        double wall = NAN, psps = NAN, rss = NAN, particles = NAN, steps = NAN, nb = NAN,
               out_frac = NAN, removed = NAN;
        std::vector<std::array<double, 5>> m; // rmse, max_abs, mean_rel, max_rel, n
        double error = NAN;
        bool pareto = false;
        /// Deterministic work: particles x steps x force evaluations x mean neighbours.
        double work() const { return particles * steps * 2 * nb; }
    };
    std::vector<Row> rows(cases.size());
    bool all_ok = true;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Case& c = cases[k];
        Row& r = rows[k];
        const fs::path sj = c.dir / "summary.json";
        // A folder is this case's run only if this sweep ran it (a refused run leaves an
        // older one in place) and its resolved scene has the case's values.
        const bool ran = o.collect || c.run_exit == exit_ok || c.run_exit == exit_fault ||
                         c.run_exit == exit_interrupted;
        const std::string mismatch = ran && fs::exists(sj) ? label_mismatch(c) : "";
        if (!mismatch.empty()) {
            r.status = "mismatch";
            std::cerr << "sweep: " << c.name << ": " << mismatch << "; not tabulated\n";
        } else if (ran && fs::exists(sj)) {
            const std::string s = read_text(sj);
            r.status = json_raw(s, "status").value_or("?");
            r.wall = json_number(s, "wall_seconds");
            r.psps = json_number(s, "particle_steps_per_second");
            r.rss = json_number(s, "peak_rss_bytes");
            r.particles = json_number(s, "particles");
            r.steps = json_number(s, "steps");
            r.nb = json_number(s, "mean_neighbours");
            r.out_frac = json_number(s, "output_fraction");
            r.removed = json_number(s, "removed_particles");
        } else {
            r.status = c.run_exit >= 0 ? "exit " + std::to_string(c.run_exit) : "missing";
        }
        const bool own = ran && mismatch.empty() && fs::exists(sj);
        if (r.status != "completed" || c.metric_failed)
            all_ok = false;
        for (std::size_t mi = 0; mi < metrics.size(); ++mi) {
            std::array<double, 5> v{NAN, NAN, NAN, NAN, NAN};
            const fs::path mj = c.dir / ("metric_" + metrics[mi].name + ".json");
            if (own && fs::exists(mj)) {
                const std::string s = read_text(mj);
                for (int q = 0; q < 4; ++q)
                    v[static_cast<std::size_t>(q)] = json_number(s, metric_keys[q]);
                v[4] = json_number(s, "n");
            } else if (!metrics.empty()) {
                all_ok = false;
            }
            r.m.push_back(v);
        }
        if (!metrics.empty()) {
            const auto* it =
                std::find(std::begin(metric_keys), std::end(metric_keys), metrics[0].error);
            r.error = r.m[0][static_cast<std::size_t>(it - std::begin(metric_keys))];
        }
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!std::isfinite(rows[i].error) || !std::isfinite(rows[i].wall) ||
            rows[i].status != "completed")
            continue;
        bool dominated = false;
        for (std::size_t j = 0; j < rows.size() && !dominated; ++j)
            dominated = j != i && rows[j].status == "completed" && rows[j].wall <= rows[i].wall &&
                        rows[j].error <= rows[i].error &&
                        (rows[j].wall < rows[i].wall || rows[j].error < rows[i].error);
        rows[i].pareto = !dominated;
    }

    const std::string error_name = metrics.empty() ? "" : metrics[0].name + "_" + metrics[0].error;
    std::ostringstream csv, md;
    csv << "run";
    for (const auto& a : axes)
        csv << "," << a.key;
    csv << ",status,particles,steps,wall_seconds,particle_steps_per_second,peak_rss_bytes,"
           "mean_neighbours,output_fraction,pair_evaluations,removed_particles";
    for (const auto& m : metrics)
        for (const char* q : {"rmse", "max_abs", "mean_rel", "max_rel", "n"})
            csv << "," << m.name << "_" << q;
    csv << ",error_name,error,pareto\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Row& r = rows[k];
        csv << cases[k].name;
        for (const auto& v : cases[k].values)
            csv << "," << csv_field(v);
        csv << "," << r.status << "," << fmt(r.particles, 10) << "," << fmt(r.steps, 10) << ","
            << fmt(r.wall, 6) << "," << fmt(r.psps, 6) << "," << fmt(r.rss, 10) << ","
            << fmt(r.nb, 4) << "," << fmt(r.out_frac, 3) << "," << fmt(r.work(), 6) << ","
            << fmt(r.removed, 10);
        for (const auto& m : r.m)
            for (double v : m)
                csv << "," << fmt(v, 6);
        csv << "," << error_name << "," << fmt(r.error, 6) << "," << (r.pareto ? 1 : 0) << "\n";
    }

    std::string cmdline = "sedisph sweep " + shell_quote(o.scene);
    for (const auto& v : o.vary)
        cmdline += " --vary " + shell_quote(v);
    cmdline += " -o " + shell_quote(o.out_dir) + " --jobs " + std::to_string(o.jobs);
    if (o.threads > 0)
        cmdline += " --threads " + std::to_string(o.threads);
    md << "Sweep of `" << o.scene << "`: `" << cmdline << "`. Wall time and throughput from each "
       << "run's summary.json (" << (o.threads > 0 ? std::to_string(o.threads) : "all")
       << " thread(s) per run, " << o.jobs << " run(s) at a time).";
    if (!metrics.empty())
        md << " Error: `" << error_name << "` (sedisph-post compare against "
           << metrics[0].reference.filename().string() << ").";
    md << " Pair evaluations: particles x steps x 2 force evaluations x mean neighbours, the "
          "deterministic work (wall times on a shared machine are noisy). Removed: particles that "
          "left the domain (fluid, or a moving wall's: a run that loses fluid is not comparable). "
          "P: on the Pareto front "
          "of wall time (no other run is both faster and more accurate).\n\n|";
    for (const auto& a : axes)
        md << " " << md_cell(a.key) << " |";
    md << " status | particles | removed | steps | pair evaluations | wall [s] | particle-steps/s "
          "| "
          "peak RSS [MB] |";
    for (const auto& m : metrics)
        md << " " << m.name << " " << m.error << " | " << m.name << " max_rel |";
    md << " P |\n|";
    for (std::size_t i = 0; i < axes.size() + 8 + 2 * metrics.size() + 1; ++i)
        md << "---|";
    md << "\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Row& r = rows[k];
        md << "|";
        for (const auto& v : cases[k].values)
            md << " " << md_cell(v) << " |";
        md << " " << r.status << " | " << fmt(r.particles, 10) << " | " << fmt(r.removed, 10)
           << " | " << fmt(r.steps, 10) << " | " << fmt(r.work(), 3) << " | " << fmt(r.wall, 3)
           << " | " << fmt(r.psps, 3) << " | " << fmt(r.rss / 1e6, 3) << " |";
        for (std::size_t mi = 0; mi < metrics.size(); ++mi) {
            const auto* it =
                std::find(std::begin(metric_keys), std::end(metric_keys), metrics[mi].error);
            const double e = r.m[mi][static_cast<std::size_t>(it - std::begin(metric_keys))];
            md << " " << fmt(e, 3) << " | " << fmt(100 * r.m[mi][3], 3) << " % |";
        }
        md << " " << (r.pareto ? "P" : "") << " |\n";
    }
    // The runs' warnings (geometry, lost fluid), each run's in full: a row whose scene drew
    // a warning may not be comparable with the others.
    bool warned = false;
    for (const Case& c : cases)
        for (const std::string& w : log_warnings(out / "logs" / (c.name + ".log"))) {
            if (!warned)
                md << "\nWarnings in the runs' logs (logs/RUN.log):\n\n";
            warned = true;
            md << "- " << c.name << ": " << w << "\n";
        }
    try {
        write_text_atomically(out / "sweep.csv", csv.str());
        write_text_atomically(out / "sweep.md", md.str());
        write_text_atomically(out / "pareto.py", pareto_py);
        write_text_atomically(out / "title.txt", cmdline + "\n");
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_io;
    }
    if (!metrics.empty()) {
        const int rc = spawn_wait({o.python, (out / "pareto.py").string(),
                                   (out / "sweep.csv").string(), (out / "pareto.png").string()},
                                  out / "logs" / "pareto.log");
        if (rc != 0) {
            std::cerr << "error: the Pareto figure failed (" << o.python << " exit " << rc
                      << "; see " << (out / "logs" / "pareto.log").string() << ")\n";
            return exit_io;
        }
    }
    std::cout << "sweep: " << cases.size() << " run(s) -> " << (out / "sweep.csv").string()
              << ", sweep.md" << (metrics.empty() ? "" : ", pareto.png") << std::endl;
    return g_stop ? exit_interrupted : all_ok ? exit_ok : exit_fault;
}

} // namespace sedisph::io
