// sedisph-post on synthetic run folders with known answers (see synthetic_run.hpp).
#include "commands.hpp"
#include "csv.hpp"
#include "expect.hpp"
#include "metrics.hpp"
#include "run_reader.hpp"
#include "synthetic_run.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sedisph::post;

namespace {

// One scratch folder per test process, removed at exit.
struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("sedisph_post_test_" + std::to_string(::getpid()));
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

fs::path scratch(const std::string& name) {
    static Scratch s;
    fs::create_directories(s.dir);
    return s.dir / name;
}

constexpr double dx = 0.01, L = 0.2, H = 0.1;

// Water rectangle [0, L] x [0, H] in a tank (walls below y = 0 and left of x = 0), with
// velocity u = 0.1 + 0.5 x + 0.2 y, v = -0.3 x + 0.1 y and pressure 1000 g (H - y).
std::array<double, 3> linear(double x, double y) {
    return {0.1 + 0.5 * x + 0.2 * y, -0.3 * x + 0.1 * y, 1000 * 9.81 * (H - y)};
}

synth::Run rectangle_run(double slope = 0) {
    synth::Run r;
    r.dx = dx;
    r.h = 1.3 * dx;
    for (int f = 0; f < 2; ++f) {
        synth::Frame fr;
        fr.time = 0.1 * f;
        fr.particles = synth::lattice(
            dx, 20, 40, [&](double x, double y) { return y < H + slope * x && x < L; }, 0, linear);
        const auto w = synth::tank_walls(dx, L + 0.1, 0.3);
        fr.particles.insert(fr.particles.end(), w.begin(), w.end());
        r.frames.push_back(fr);
    }
    return r;
}

struct Result {
    int code;
    std::string err;
};

Result run_cli(const std::string& args, bool quiet = true) {
    const fs::path err = scratch("stderr.txt");
    const std::string cmd = std::string(SEDISPH_POST_EXE) + (quiet ? " -q " : " ") + args +
                            " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

double distance_to_rectangle_top_and_side(double x, double y) {
    // The free surface of the rectangle: top y = H (0 <= x <= L) and side x = L (0 <= y <= H).
    const double top = std::hypot(x - std::clamp(x, 0.0, L), y - H);
    const double side = std::hypot(x - L, y - std::clamp(y, 0.0, H));
    return std::min(top, side);
}

} // namespace

TEST_CASE("post: kernels are normalised and have support 2h", "[post]") {
    for (auto k : {KernelType::wendland_c2, KernelType::cubic_spline}) {
        const double h = 0.7;
        double sum = 0;
        const double dr = 1e-4;
        for (double r = dr / 2; r < 2 * h; r += dr)
            sum += kernel_w(k, r, h) * 2 * M_PI * r * dr;
        CHECK(sum == Approx(1.0).epsilon(1e-6));
        CHECK(kernel_w(k, 2 * h, h) == 0.0);
    }
}

TEST_CASE("post: reader reads a synthetic frame and its arrays", "[post]") {
    const fs::path dir = scratch("reader");
    synth::write(dir, rectangle_run());
    const Run run = open_run(dir);
    REQUIRE(run.frames.size() == 2);
    CHECK(run.frames[1].time == Approx(0.1));
    const Frame f = read_frame(run.frames[0].file);
    CHECK(f.dx == dx);
    CHECK(f.kernel == "wendland_c2");
    CHECK(f.has_kind);
    CHECK(f.phase_index("water") == 0);
    CHECK_THROWS_WITH(f.phase_index("mud"),
                      Catch::Contains("no phase called \"mud\"") && Catch::Contains(".vtu"));
    CHECK(f.volume(0) == Approx(dx * dx));
}

TEST_CASE("post: surface of a flat rectangle lies within 0.5 dx of the truth", "[post]") {
    const fs::path dir = scratch("surface");
    synth::write(dir, rectangle_run());
    const Frame f = read_frame(open_run(dir).frames[0].file);
    const auto lines = surface_of(f, 0);
    REQUIRE(!lines.empty());
    double worst = 0, xmin = 1, ymin = 1;
    for (const auto& l : lines)
        for (const auto& p : l) {
            worst = std::max(worst, distance_to_rectangle_top_and_side(p[0], p[1]));
            xmin = std::min(xmin, p[0]);
            ymin = std::min(ymin, p[1]);
        }
    INFO("worst distance / dx = " << worst / dx);
    CHECK(worst < 0.5 * dx);
    // It spans the top from the back wall to the side down to the bed, and nothing else
    // (no line along the wetted walls or the bed).
    CHECK(xmin < 2 * dx);
    CHECK(ymin < 2 * dx);
    CHECK(lines.size() == 1);
}

TEST_CASE("post: surface of a sloped free surface lies within 0.5 dx of the truth", "[post]") {
    const double slope = 0.25;
    const fs::path dir = scratch("slope");
    synth::write(dir, rectangle_run(slope));
    const Frame f = read_frame(open_run(dir).frames[0].file);
    const auto lines = surface_of(f, 0);
    REQUIRE(!lines.empty());
    std::size_t on_top = 0;
    for (const auto& l : lines)
        for (const auto& p : l) {
            if (p[0] > L - 3 * dx || p[0] < 3 * dx)
                continue; // the side wall and the corners are not on the slope
            // distance to the line y = H + slope x
            const double d = std::abs(p[1] - H - slope * p[0]) / std::hypot(1.0, slope);
            CHECK(d < 0.5 * dx);
            ++on_top;
        }
    CHECK(on_top > 10);
}

TEST_CASE("post: front and back-wall height of a rectangle within 0.5 dx", "[post]") {
    const fs::path dir = scratch("front");
    synth::write(dir, rectangle_run());
    FrontOptions o;
    o.phase = "water";
    o.scaling = martin_moyce(0.05715, 9.81);
    const Table t = front_table(open_run(dir), o, false);
    REQUIRE(t.rows.size() == 2);
    const auto& r = t.rows[0];
    CHECK(std::abs(r[t.column("x_front_m")] - L) < 0.5 * dx);
    CHECK(std::abs(r[t.column("height_back_m")] - H) < 0.5 * dx);
    // The bed is the walls' c_wall = 0.5 level: the wall line itself on this lattice, to the
    // bisection's dx/64.
    CHECK(r[t.column("y_bed_m")] == Approx(0).margin(dx / 50));
    CHECK(r[t.column("Z")] == Approx(r[t.column("x_front_m")] / 0.05715));
    CHECK(t.rows[1][t.column("T")] == Approx(0.1 * std::sqrt(2 * 9.81 / 0.05715)));
}

TEST_CASE("post: front ignores a detached droplet and survives a hovering tongue", "[post]") {
    synth::Run r = rectangle_run();
    auto& ps = r.frames[0].particles;
    // a droplet 6 dx ahead of the front, sitting on the bed
    synth::P drop = ps[0];
    drop.x = L + 6 * dx;
    drop.y = 0.5 * dx;
    ps.push_back(drop);
    // and lift the whole fluid by one spacing (the boundary gap of a real run)
    for (auto& p : r.frames[1].particles)
        if (p.kind == 0)
            p.y += dx;
    const fs::path dir = scratch("droplet");
    synth::write(dir, r);
    FrontOptions o;
    o.phase = "water";
    const Table t = front_table(open_run(dir), o, false);
    CHECK(std::abs(t.rows[0][1] - L) < 0.5 * dx);
    CHECK(std::abs(t.rows[1][1] - L) < 0.5 * dx);
}

TEST_CASE("post: main_wet_end takes the run holding the most, first_wet_end the first", "[post]") {
    // samples 0.1 apart: a short stretch left behind (0.2-0.3), the main body (1.0-2.0) with
    // a one-sample dry gap inside it, and a droplet ahead (3.0)
    std::vector<double> s, f;
    for (int k = 0; k <= 40; ++k) {
        const double x = 0.1 * k;
        s.push_back(x);
        const bool wet = (x > 0.15 && x < 0.35) ||
                         (x > 0.95 && x < 2.05 && std::abs(x - 1.5) > 0.05) ||
                         std::abs(x - 3.0) < 0.05;
        f.push_back(wet ? 1.0 : 0.0);
    }
    CHECK(first_wet_end(s, f, 0.5, 0.25) == Approx(0.35));
    CHECK(main_wet_end(s, f, 0.5, 0.25) == Approx(2.05)); // the gap at 1.5 is bridged
    CHECK(main_wet_end(s, f, 0.5, 0.05) == Approx(1.45)); // not bridged: a tie, the first kept
    CHECK(std::isnan(main_wet_end(s, std::vector<double>(s.size(), 0.0), 0.5, 0.25)));
}

// A block of sediment lying on a 45-degree slope that runs down to a level bed: the bed the
// front is measured along is the slope, not a level line through the block's lowest particle
// (which put the front at the block's lowest corner region and jumped as the block slid).
TEST_CASE("post: front of a block on a slope follows the slope", "[post]") {
    const double y0 = 0.3; // slope y = y0 - x down to the level bed y = 0 at x = y0
    const double T = 0.05; // block thickness normal to the slope
    auto dist = [&](double x, double y) { return (y - (y0 - x)) / std::sqrt(2.0); };
    for (const double x_end : {0.15, 0.22}) {
        synth::Run r;
        r.dx = dx;
        r.h = 1.3 * dx;
        r.phases = {"water", "sand"};
        r.rho0 = {1000, 1950};
        synth::Frame fr;
        fr.particles = synth::lattice(
            dx, 60, 40,
            [&](double x, double y) {
                const double d = dist(x, y);
                // the block, and a few grains left behind 3 spacings up the slope
                return ((x > 0.05 && x < x_end) || x < 0.02) && d >= 0.5 * dx && d < T;
            },
            1);
        // three wall layers under the slope and under the bed beyond its foot
        for (int k = 0; k < 3; ++k) {
            const double off = (k + 0.5) * dx;
            for (double u = 0; u < y0 * std::sqrt(2.0); u += dx) {
                synth::P w;
                w.x = u / std::sqrt(2.0) - off / std::sqrt(2.0);
                w.y = y0 - u / std::sqrt(2.0) - off / std::sqrt(2.0);
                w.m = w.rho * dx * dx;
                w.kind = 1;
                fr.particles.push_back(w);
            }
            for (double x = y0 + dx / 2; x < 0.6; x += dx) {
                synth::P w;
                w.x = x;
                w.y = -off;
                w.m = w.rho * dx * dx;
                w.kind = 1;
                fr.particles.push_back(w);
            }
        }
        r.frames.push_back(fr);
        const fs::path dir = scratch("slope_front");
        synth::write(dir, r);
        FrontOptions o;
        o.phase = "sand";
        const Table t = front_table(open_run(dir), o, false);
        REQUIRE(t.rows.size() == 1);
        // The block ends at x_end (a vertical face): the front is there within half a
        // spacing, as on a level bed, and the bed under it is the slope. The grains behind
        // are not the front (the first wet stretch from the back is theirs).
        CHECK(std::abs(t.rows[0][t.column("x_front_m")] - x_end) < 0.5 * dx);
        CHECK(std::abs(t.rows[0][t.column("y_bed_m")] - (y0 - x_end)) < 0.5 * dx);
    }
}

TEST_CASE("post: field matches the linear velocity and pressure inside the fluid", "[post]") {
    const fs::path dir = scratch("field");
    synth::write(dir, rectangle_run());
    const Frame f = read_frame(open_run(dir).frames[0].file);
    const Sampler s(f);
    // Off-lattice points at least 2h from the surface and the walls. A Shepard sum
    // reproduces a linear field exactly where the first moment sum V_j W (x_j - x) vanishes.
    // On a uniform lattice with h = 1.3 dx that moment is not zero off the lattice points:
    // like the kernel sum itself (which is 1 to within about 1%, measured 0.990..1.010), it is
    // about 1% of dx (measured 0.7%). Tolerance: 2% of the field's change over one spacing,
    // |grad f| dx, and 2% on the kernel sum. A real error (wrong kernel, wrong volumes,
    // missing normalisation, wall particles included) is far larger than that.
    double worst_u = 0, worst_p = 0;
    for (double x = 3 * dx; x <= L - 3 * dx; x += 0.37 * dx)
        for (double y = 3 * dx; y <= H - 3 * dx; y += 0.41 * dx) {
            const Sample q = s.at(x, y);
            const auto e = linear(x, y);
            worst_u = std::max({worst_u, std::abs(q.u - e[0]), std::abs(q.v - e[1])});
            worst_p = std::max(worst_p, std::abs(q.p - e[2]));
            CHECK(q.fill_fluid() == Approx(1).epsilon(0.02));
        }
    INFO("worst u error " << worst_u << " m/s, worst p error " << worst_p << " Pa");
    CHECK(worst_u < 0.02 * 0.5 * dx);
    CHECK(worst_p < 0.02 * 1000 * 9.81 * dx);

    // The CLI writes a .vti and a .csv beside it with the same values.
    const fs::path out = scratch("field.vti");
    const auto r = run_cli("field " + dir.string() +
                           " --time 0 --grid 0.005 --box "
                           "0.03,0.03,0.17,0.07 -o " +
                           out.string());
    REQUIRE(r.code == 0);
    CHECK(fs::exists(out));
    fs::path csv = out;
    csv.replace_extension(".csv");
    const Table t = read_csv(csv);
    REQUIRE(t.rows.size() == 29 * 9);
    for (const auto& row : t.rows) {
        const auto e = linear(row[0], row[1]);
        CHECK(std::abs(row[t.column("u_m_s")] - e[0]) < 0.02 * 0.5 * dx);
        CHECK(std::abs(row[t.column("pressure_Pa")] - e[2]) < 0.02 * 1000 * 9.81 * dx);
    }
}

TEST_CASE("post: probe and gauge return the known values", "[post]") {
    const fs::path dir = scratch("probe");
    synth::write(dir, rectangle_run());
    const Run run = open_run(dir);
    const Table t = probe_table(run, {{0.1, 0.05}, {0.5, 0.05}}, {"pressure", "velocity"}, false);
    REQUIRE(t.rows.size() == 2);
    const auto e = linear(0.1, 0.05);
    CHECK(t.rows[0][t.column("p0_u")] == Approx(e[0]).epsilon(1e-4));
    CHECK(t.rows[0][t.column("p0_v")] == Approx(e[1]).margin(1e-5));
    CHECK(t.rows[0][t.column("p0_pressure")] == Approx(e[2]).epsilon(1e-4));
    CHECK(std::isnan(t.rows[0][t.column("p1_pressure")])); // in the air: no fluid within 2h
    CHECK(t.rows[0][t.column("p1_kernel_sum")] == 0.0);

    const Table g = gauge_table(run, {0.1, 0.5}, false);
    CHECK(std::abs(g.rows[0][1] - H) < 0.5 * dx);
    CHECK(std::isnan(g.rows[0][2]));
}

TEST_CASE("post: interface between two phases within 0.5 dx", "[post]") {
    synth::Run r;
    r.dx = dx;
    r.h = 1.3 * dx;
    r.phases = {"sediment", "water"};
    r.rho0 = {1800, 1000};
    const double hs = 0.04;
    synth::Frame fr;
    fr.particles = synth::lattice(
        dx, 20, 40, [&](double, double y) { return y < hs; }, 0);
    const auto w = synth::lattice(
        dx, 20, 40, [&](double, double y) { return y > hs && y < H; }, 1);
    fr.particles.insert(fr.particles.end(), w.begin(), w.end());
    const auto walls = synth::tank_walls(dx, L + 0.1, 0.3);
    fr.particles.insert(fr.particles.end(), walls.begin(), walls.end());
    r.frames.push_back(fr);
    const fs::path dir = scratch("interface");
    synth::write(dir, r);
    const Frame f = read_frame(open_run(dir).frames[0].file);
    const auto lines = interface_of(f, 0, 1);
    REQUIRE(lines.size() == 1);
    double xmax = 0;
    for (const auto& p : lines[0]) {
        CHECK(std::abs(p[1] - hs) < 0.5 * dx);
        xmax = std::max(xmax, p[0]);
    }
    CHECK(xmax > L - 3 * dx);
    // the water surface of the same frame is at H, the sediment has none of its own on top
    const auto surf = surface_of(f, 1);
    REQUIRE(!surf.empty());
    for (const auto& p : surf[0])
        CHECK(distance_to_rectangle_top_and_side(p[0], p[1]) < 0.5 * dx + (p[1] < hs ? L : 0));
}

TEST_CASE("post: compare matches a hand-computed RMSE", "[post]") {
    // run y = 2x on x = 0..3; reference (0.5, 1.5), (1.5, 3), (2.5, 5.5), (5, 1) [outside]
    // errors -0.5, 0, -0.5: rmse = sqrt(0.5 / 3), max 0.5, rel 1/3, 0, 1/11
    const Metrics m =
        compare_curves({0, 1, 2, 3}, {0, 2, 4, 6}, {0.5, 1.5, 2.5, 5}, {1.5, 3, 5.5, 1});
    CHECK(m.n == 3);
    CHECK(m.n_outside == 1);
    CHECK(m.rmse == Approx(std::sqrt(0.5 / 3)));
    CHECK(m.max_abs == Approx(0.5));
    CHECK(m.mean_rel == Approx((1.0 / 3 + 1.0 / 11) / 3));
    CHECK(m.max_rel == Approx(1.0 / 3));
    CHECK(m.run_peak_y == 6);
    CHECK(m.run_peak_x == 3);
    CHECK(m.ref_peak_y == 5.5);
    CHECK(m.ref_peak_x == 2.5);

    const fs::path curve = scratch("curve.csv"), ref = scratch("ref.csv"), json = scratch("m.json");
    std::ofstream(curve) << "# a run curve\nT,Z\n0,0\n1,2\n2,4\n3,6\n";
    std::ofstream(ref) << "# reference\n# columns: T, Z\nT,Z\n0.5,1.5\n1.5,3\n2.5,5.5\n5,1\n";
    auto r = run_cli("compare --curve " + curve.string() + " --reference " + ref.string() +
                     " --tolerance 0.5 --json " + json.string());
    CHECK(r.code == 0);
    std::ifstream in(json);
    std::stringstream ss;
    ss << in.rdbuf();
    CHECK_THAT(ss.str(), Catch::Contains("\"rmse\": 0.4082482905"));
    CHECK_THAT(ss.str(), Catch::Contains("\"n\": 3"));
    r = run_cli("compare --curve " + curve.string() + " --reference " + ref.string() +
                " --tolerance 0.3");
    CHECK(r.code == 1);
}

TEST_CASE("post: compare does not interpolate across a gap of the run curve", "[post]") {
    // run y = 2x with no number at x = 2 (a frame without the phase); reference at 1.5 and
    // 2.5 (next to the gap), 0.5 (used), a nan row, and 5 (outside)
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Metrics m = compare_curves({0, 1, 2, 3}, {0, 2, nan, 6}, {0.5, 1.5, 2.5, 3, nan, 5},
                                     {1.5, 3, 5, 6, 1, 1});
    CHECK(m.n == 2); // 0.5 and 3
    CHECK(m.n_gap == 2);
    CHECK(m.n_ref_nan == 1);
    CHECK(m.n_outside == 1);
    CHECK(m.max_abs == Approx(0.5));

    // A byte-order mark (a spreadsheet's UTF-8 export) is not part of the first name, and a
    // reference whose columns the curve lacks is compared with a warning.
    const fs::path curve = scratch("gap_curve.csv"), ref = scratch("bom_ref.csv");
    std::ofstream(curve) << "time_s,eta_a,eta_b\n0,0,5\n1,2,5\n2,4,5\n";
    std::ofstream(ref) << "\xEF\xBB\xBFtime_s,eta_b\n0.5,5\n1.5,5\n";
    CHECK(read_csv(ref).names[0] == "time_s");
    auto r = run_cli("compare --curve " + curve.string() + " --reference " + ref.string() +
                     " --tolerance 1e-9");
    CHECK(r.code == 0); // eta_b against eta_b: exact
    std::ofstream(ref) << "time_s,eta\n0.5,5\n1.5,5\n";
    r = run_cli("compare --curve " + curve.string() + " --reference " + ref.string());
    CHECK(r.code == 0);
    CHECK_THAT(r.err,
               Catch::Contains("has no column \"eta\" (the reference's y): using \"eta_a\""));
    // A probe CSV compared with a reference of another name: its pressure, not the kernel sum
    // that comes first.
    const fs::path probe = scratch("probe_curve.csv");
    std::ofstream(probe) << "time_s,p0_kernel_sum,p0_pressure\n0,1,100\n1,1,100\n";
    std::ofstream(ref) << "t,p\n0.5,100\n";
    r = run_cli("compare --curve " + probe.string() + " --reference " + ref.string() +
                " --tolerance 1e-9");
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("using \"p0_pressure\""));
    // A run that ends before most of the reference: the metric covers a part, and says so.
    std::ofstream(ref) << "time_s,eta_b\n0.5,5\n3,5\n4,5\n";
    r = run_cli("compare --curve " + curve.string() + " --reference " + ref.string());
    CHECK(r.code == 0);
    CHECK_THAT(r.err,
               Catch::Contains("only 1 of its 3 points lie inside the run curve's time_s range"));
}

TEST_CASE("post: bad input exits with code 2 and names the file", "[post]") {
    const fs::path dir = scratch("bad");
    synth::write(dir, rectangle_run());
    const fs::path out = scratch("bad_out.csv");
    fs::remove(out);
    const std::string o = " -o " + out.string();

    SECTION("missing run folder") {
        const auto r = run_cli("front " + dir.string() + "_nope" + o);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("_nope"));
    }
    SECTION("run.pvd pointing at a missing frame") {
        fs::remove(dir / "frames" / "particles_000001.vtu");
        const auto r = run_cli("front " + dir.string() + o);
        CHECK(r.code == 2);
        CHECK_THAT(r.err,
                   Catch::Contains("particles_000001.vtu") && Catch::Contains("does not exist"));
    }
    SECTION("truncated frame") {
        const fs::path f = dir / "frames" / "particles_000001.vtu";
        fs::resize_file(f, fs::file_size(f) / 2);
        const auto r = run_cli("front " + dir.string() + o);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("particles_000001.vtu"));
    }
    SECTION("foreign frame") {
        std::ofstream(dir / "frames" / "particles_000001.vtu") << "hello, not VTK\n";
        const auto r = run_cli("surface " + dir.string() + " --all" + o);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("particles_000001.vtu") &&
                              Catch::Contains("not a VTK XML file"));
    }
    SECTION("unknown phase") {
        const auto r = run_cli("front " + dir.string() + " --phase mud" + o);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("mud") && Catch::Contains("water"));
    }
    SECTION("bad reference row") {
        const fs::path ref = scratch("badref.csv");
        std::ofstream(ref) << "# ref\nT,Z\n0.1,1\n0.2,abc\n";
        const auto r = run_cli("compare " + dir.string() + " --quantity front --reference " +
                               ref.string() + " --json " + out.string());
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("badref.csv:4") && Catch::Contains("abc"));
    }
    SECTION("bad command line") {
        CHECK(run_cli("front").code == 2);
        CHECK(run_cli("nosuchcommand").code == 2);
    }
    CHECK(!fs::exists(out)); // never a half-written output
}

TEST_CASE("post: the CLI writes surface, probe, interface and paraview outputs", "[post]") {
    const fs::path dir = scratch("cli");
    synth::write(dir, rectangle_run());
    const fs::path s = scratch("surface.csv"), p = scratch("probe.csv");
    REQUIRE(run_cli("surface " + dir.string() + " --times 0.04 -o " + s.string()).code == 0);
    const Table t = read_csv(s);
    CHECK(t.names == std::vector<std::string>{"time_s", "line", "x_m", "y_m"});
    CHECK(t.rows[0][0] == 0.0); // nearest frame to 0.04 s is the one at 0 s
    bool said = false;
    for (const auto& c : t.comments)
        said = said || c.find("requested t = 0.04 s -> frame particles_000000.vtu") == 0;
    CHECK(said);
    REQUIRE(run_cli("probe " + dir.string() + " --gauge 0.1 -o " + p.string()).code == 0);
    CHECK(read_csv(p).rows.size() == 2);
    CHECK(run_cli("interface " + dir.string() + " --between water,water --all -o " + s.string())
              .code == 2);
    REQUIRE(run_cli("paraview " + dir.string()).code == 0);
    std::ifstream in(dir / "view.py");
    std::stringstream ss;
    ss << in.rdbuf();
    CHECK_THAT(ss.str(), Catch::Contains("run.pvd") && Catch::Contains("'water'"));
}

namespace {

// The message of the PostError that f throws ("" if it throws none).
template <class F> std::string post_error(F f) {
    try {
        f();
    } catch (const PostError& e) {
        return e.what();
    }
    return "";
}

// A valid expect.toml (lines 1-9: [[metric]] on line 2, name 3, curve 4, x_column 5,
// y_column 6, reference 7, error 8, tolerance 9) beside its reference file; replace ("key =
// value") takes the place of that key's line, extra lines follow from line 10.
fs::path expect_file(const std::string& extra, const std::string& replace = "") {
    const fs::path dir = scratch("case");
    fs::create_directories(dir);
    std::ofstream(dir / "ref.csv") << "T,Z\n0,1\n1,2\n";
    std::vector<std::string> lines = {
        "# a case",
        "[[metric]]",
        "name = \"front\"",
        "curve = [\"front\", \"{run}\", \"--nondim\", \"martin-moyce\"]",
        "x_column = \"T\"",
        "y_column = \"Z\"",
        "reference = \"ref.csv\"",
        "error = \"rmse\"",
        "tolerance = 0.3"};
    if (!replace.empty()) {
        const std::string key = replace.substr(0, replace.find(' ')) + " =";
        for (auto& l : lines)
            if (l.rfind(key, 0) == 0)
                l = replace;
    }
    std::ofstream out(dir / "expect.toml");
    for (const auto& l : lines)
        out << l << "\n";
    out << extra;
    return dir / "expect.toml";
}

Run run_at_times(const std::vector<double>& times) {
    Run r;
    r.dir = "/runs/example";
    for (double t : times)
        r.frames.push_back({t, r.dir / "frames" / "particles_000000.vtu"});
    return r;
}

} // namespace

TEST_CASE("post: expect.toml of every shipped case passes the strict reading", "[post]") {
    const fs::path src = SEDISPH_SOURCE_DIR;
    for (const char* c :
         {"cases/dambreak_martin_moyce", "cases/hydrostatic", "cases/granular_collapse_lajeunesse",
          "cases/submerged_landslide_heinrich", "tests/sweep/tiny"}) {
        INFO(c);
        std::vector<ExpectMetric> m;
        REQUIRE_NOTHROW(m = read_expect(src / c / "expect.toml"));
        REQUIRE(m.size() == 1);
        CHECK(!m[0].curve.empty());
        CHECK(fs::exists(m[0].reference));
    }
    const auto mm = read_expect(src / "cases/dambreak_martin_moyce/expect.toml");
    CHECK(mm[0].name == "front");
    CHECK(mm[0].curve[0] == "front");
    CHECK(mm[0].x_column == "T");
    CHECK(mm[0].y_column == "Z");
    CHECK(mm[0].error == "rmse");
    CHECK(mm[0].tolerance == 0.3);
    const auto tiny = read_expect(src / "tests/sweep/tiny/expect.toml");
    CHECK(std::isnan(tiny[0].tolerance)); // no tolerance: not checked
    CHECK(tiny[0].error == "mean_rel");
}

TEST_CASE("post: expect.toml errors name the file line column and key", "[post]") {
    REQUIRE(post_error([] { read_expect(expect_file("")); }).empty());
    const auto file = expect_file("").string();
    CHECK(read_expect(expect_file("")).front().tolerance == 0.3);
    CHECK(read_expect(expect_file("description = \"d\"\n")).front().description == "d");
    // An integer tolerance is a number too.
    const auto whole = read_expect(expect_file("[[metric]]\nname = \"b\"\ncurve = [\"probe\", "
                                               "\"{run}\"]\nx_column = \"t\"\ny_column = "
                                               "\"p\"\nreference = \"ref.csv\"\ntolerance = 1\n"));
    REQUIRE(whole.size() == 2);
    CHECK(whole[1].tolerance == 1);
    CHECK(whole[1].error == "rmse"); // the default

    struct Bad {
        std::string extra, replace, where, text;
    };
    const std::vector<Bad> bad = {
        {"", "tolerance = \"big\"",
         ":9:13:", "[[metric]] tolerance: must be a finite number >= 0, not a string"},
        {"tolerence = 0.001\n", "", ":10:1:",
         "[[metric]]: unknown key \"tolerence\" (known keys: name, description, curve, x_column, "
         "y_column, reference, error, tolerance)"},
        {"colour = 3\n", "", ":10:1:", "unknown key \"colour\""},
        {"", "error = \"rmsee\"", ":8:9:",
         "[[metric]] error: \"rmsee\" is not a known metric (known: rmse, max_abs, mean_rel, "
         "max_rel)"},
        {"", "error = 1", ":8:9:", "error: must be a string, not an integer"},
        {"", "tolerance = -1", ":9:13:", "tolerance: must be a finite number >= 0 (got -1)"},
        {"", "tolerance = inf", ":9:13:", "tolerance: must be a finite number >= 0 (got inf)"},
        {"", "tolerance = nan", ":9:13:", "tolerance: must be a finite number >= 0 (got nan)"},
        {"", "tolerance = true",
         ":9:13:", "tolerance: must be a finite number >= 0, not a boolean"},
        {"", "x_column = 3", ":5:12:", "x_column: must be a string, not an integer"},
        {"", "y_column = [\"Z\"]", ":6:12:", "y_column: must be a string, not an array"},
        {"description = 2\n", "", ":10:15:", "description: must be a string, not an integer"},
        {"", "curve = \"front\"", ":4:9:", "curve: must be a non-empty array of strings"},
        {"", "curve = []", ":4:9:", "curve: must be a non-empty array of strings"},
        {"", "curve = [\"front\", \"{run}\", 5]",
         ":4:28:", "curve: every element must be a string, not an integer"},
        {"", "curve = [\"frnt\", \"{run}\"]", ":4:10:",
         "curve: \"frnt\" is not a curve subcommand (known: front, surface, interface, probe)"},
        {"", "curve = [\"front\", \"runs/a\"]", ":4:9:", "curve: has no \"{run}\""},
        {"", "curve = [\"front\", \"{run}\", \"-o\", \"x.csv\"]", ":4:28:", "curve: no -o"},
        {"", "reference = \"nope.csv\"", ":7:13:",
         "reference: " + (fs::path(file).parent_path() / "nope.csv").string() + " does not exist"},
        {"", "name = \"a/b\"", ":3:8:", "name: \"a/b\" must be usable as a file name"},
        {"", "name = \"\"", ":3:8:", "name: must not be empty"},
        {"[extra]\n", "",
         ":10:2:", "unknown top-level key \"extra\" (expect.toml holds only [[metric]] tables)"},
        {"[[metric]]\nname = \"front\"\ncurve = [\"probe\", \"{run}\"]\nx_column = \"t\"\n"
         "y_column = \"p\"\nreference = \"ref.csv\"\n",
         "", ":10:1:", "[[metric]] name: \"front\" is already the name of another [[metric]]"},
        {"[[metric]]\nname = \"b\"\ncurve = [\"probe\", \"{run}\"]\nreference = \"ref.csv\"\n", "",
         ":10:1:", "[[metric]] needs x_column (a string)"},
        {"", "tolerance = [0.3", ":9:", ""}, // a TOML syntax error, located by toml++
    };
    for (const Bad& b : bad) {
        const fs::path f = expect_file(b.extra, b.replace);
        const std::string msg = post_error([&] { read_expect(f); });
        INFO("replace: " << b.replace << "\nextra: " << b.extra << "\nmessage: " << msg);
        CHECK_THAT(msg, Catch::StartsWith(f.string() + b.where) && Catch::Contains(b.text));
    }
    CHECK_THAT(post_error([] { read_expect(scratch("nowhere") / "expect.toml"); }),
               Catch::Contains("nowhere/expect.toml: missing"));
    {
        const fs::path f = scratch("case") / "expect.toml";
        std::ofstream(f) << "# nothing\n";
        CHECK(post_error([&] { read_expect(f); }) == f.string() + ": no [[metric]] table");
        std::ofstream(f) << "[metric]\nname = \"x\"\n";
        CHECK(post_error([&] { read_expect(f); }) ==
              f.string() + ":1:1: metric: must be an array of tables, written [[metric]]");
    }
}

TEST_CASE("post: compare --case refuses a typo in expect.toml with exit code 2", "[post]") {
    const fs::path dir = scratch("case_cli_run");
    synth::write(dir, rectangle_run());
    const fs::path f = expect_file("tolerence = 0.001\n");
    const auto r = run_cli("compare " + dir.string() + " --case " + f.parent_path().string());
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(f.string() + ":10:1:") && Catch::Contains("tolerence"));
}

TEST_CASE("post: a requested time must lie within the run's frames", "[post]") {
    // Frames at 0, 0.1 and 0.3 s: the largest interval is 0.2 s, so up to 0.1 s beyond either end.
    const Run r = run_at_times({0, 0.1, 0.3});
    CHECK(nearest_frame(r, 0.04) == 0);
    CHECK(nearest_frame(r, 0.05) == 0); // a tie takes the first
    CHECK(nearest_frame(r, 0.06) == 1);
    CHECK(nearest_frame(r, 0.25) == 2);
    CHECK(nearest_frame(r, -0.1) == 0);
    CHECK(nearest_frame(r, 0.4) == 2);
    for (double t : {-0.1001, 0.4001, 5.0, -1.0}) {
        INFO("t = " << t);
        const std::string msg = post_error([&] { nearest_frame(r, t); });
        CHECK_THAT(msg, Catch::StartsWith("run /runs/example: requested t = " + fmt(t) +
                                          " s is outside the run") &&
                            Catch::Contains("t = 0 to 0.3 s (3 frames)") &&
                            Catch::Contains("at most 0.1 s"));
    }
    for (double t : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
        INFO("t = " << t);
        CHECK_THAT(post_error([&] { nearest_frame(r, t); }),
                   Catch::Contains("/runs/example") && Catch::Contains("is not a finite time") &&
                       Catch::Contains("t = 0 to 0.3 s"));
    }
    // Frames out of order in run.pvd: the range and the intervals are those of the sorted times.
    const Run shuffled = run_at_times({0.3, 0, 0.1});
    CHECK(nearest_frame(shuffled, 0.35) == 0);
    CHECK(nearest_frame(shuffled, -0.05) == 1);
    CHECK(!post_error([&] { nearest_frame(shuffled, 0.41); }).empty());
    // One frame: only its own time (to rounding).
    const Run one = run_at_times({0.5});
    CHECK(nearest_frame(one, 0.5) == 0);
    CHECK(nearest_frame(one, 0.5 + 1e-12) == 0);
    CHECK(!post_error([&] { nearest_frame(one, 0.501); }).empty());
    // select_frames (surface and interface --times) applies the same rule to every time.
    CHECK(select_frames(r, {0.04, 0.3}, nullptr) == std::vector<std::size_t>{0, 2});
    CHECK_THAT(post_error([&] {
                   select_frames(r, {0.04, 7}, nullptr);
               }),
               Catch::Contains("requested t = 7 s"));
}

TEST_CASE("post: time and number options out of range exit with code 2", "[post]") {
    const fs::path dir = scratch("ranges");
    synth::write(dir, rectangle_run()); // frames at 0 and 0.1 s
    const fs::path out = scratch("ranges_out.csv"), vti = scratch("ranges_out.vti");
    fs::remove(out);
    fs::remove(vti);
    const std::string d = dir.string() + " ", o = " -o " + out.string(), v = " -o " + vti.string();
    struct Case {
        std::string args, text;
    };
    const std::vector<Case> cases = {
        {"field " + d + "--time inf --grid 0.01" + v,
         "--time: must be a finite number (got \"inf\")"},
        {"field " + d + "--time 5 --grid 0.01" + v, "requested t = 5 s is outside the run"},
        {"field " + d + "--time -0.06 --grid 0.01" + v, "t = 0 to 0.1 s"},
        {"field " + d + "--time 0.05 --grid 0" + v, "--grid: must be a finite number > 0"},
        {"field " + d + "--time 0.05 --grid 1e-12" + v, "too large"},
        {"field " + d + "--time 0.05 --grid 0.01 --box 0,0,nan,1" + v,
         "--box: \"nan\" is not a finite number"},
        {"surface " + d + "--times nan" + o, "--times: \"nan\" is not a finite number"},
        {"surface " + d + "--times 0.05,5" + o, "run " + dir.string() + ": requested t = 5 s"},
        {"interface " + d + "--between water,water --times 0.2" + o, "requested t = 0.2 s"},
        {"figure snapshot " + d + "--time nan -o " + scratch("x.png").string(),
         "--time: must be a finite number"},
        {"figure snapshot " + d + "--time 1 -o " + scratch("x.png").string(), "requested t = 1 s"},
        {"front " + d + "--nondim martin-moyce --a -1" + o,
         "--a: must be a finite number > 0 (got \"-1\")"},
        {"front " + d + "--nondim martin-moyce --a 0" + o, "--a: must be a finite number > 0"},
        {"front " + d + "--nondim martin-moyce --g -9.81" + o, "--g: must be a finite number > 0"},
        {"front " + d + "--a 0.05" + o, "--a requires --nondim"},
        {"front " + d + "--scale-x 0.1" + o, "--scale-x requires --scale-t"},
        {"front " + d + "--scale-x 0.1 --scale-t -2" + o, "--scale-t: must be a finite number > 0"},
        {"front " + d + "--max-gap -3" + o, "--max-gap: must be a finite number >= 0 (got \"-3\")"},
        {"front " + d + "--bed-y nan" + o, "--bed-y: must be a finite number"},
        {"compare --curve a.csv --reference b.csv --tolerance -1",
         "--tolerance: must be a finite number >= 0"},
        {"probe " + d + "--at 0.1,inf" + o, "--at: \"inf\" is not a finite number"},
        {"probe " + d + "--gauge nan" + o, "--gauge: \"nan\" is not a finite number"},
        {"figure front --curve a.csv --x-max inf" + o, "--x-max: must be a finite number"},
    };
    for (const Case& c : cases) {
        const auto r = run_cli(c.args);
        INFO(c.args << "\n" << r.err);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains(c.text));
    }
    CHECK(!fs::exists(out));
    CHECK(!fs::exists(vti));
    // Inside the range (up to half an interval beyond the ends) the nearest frame is taken.
    CHECK(run_cli("surface " + d + "--times 0.15" + o).code == 0);
    CHECK(read_csv(out).rows[0][0] == Approx(0.1));
    CHECK(run_cli("front " + d + "--max-gap 0 --nondim martin-moyce --a 0.05 --g 9.81" + o).code ==
          0);
    CHECK(read_csv(out).names.back() == "H");
}

namespace {

// The rectangle run with a third frame at 0.2 s holding only the walls and a fourth at 0.3 s
// with no particles at all (all fluid has left the domain, as in tests/scenes/free_fall.toml).
synth::Run emptying_run() {
    synth::Run r = rectangle_run();
    synth::Frame walls;
    walls.time = 0.2;
    walls.particles = synth::tank_walls(dx, L + 0.1, 0.3);
    r.frames.push_back(walls);
    synth::Frame none;
    none.time = 0.3;
    r.frames.push_back(none);
    return r;
}

bool has_text(const std::vector<std::string>& lines, const std::string& text) {
    for (const auto& l : lines)
        if (l.find(text) != std::string::npos)
            return true;
    return false;
}

std::string file_text(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST_CASE("post: frames without fluid give nan rows or no line and a note", "[post]") {
    const fs::path dir = scratch("emptying");
    synth::write(dir, emptying_run());
    const Run run = open_run(dir);
    REQUIRE(run.frames.size() == 4);
    {
        const Frame f = read_frame(run.frames[3].file); // no particles: no locator, all dry
        REQUIRE(f.size() == 0);
        const Sampler s(f);
        const Sample q = s.at(0.1, 0.05);
        CHECK(q.c_fluid == 0.0);
        CHECK(std::isnan(q.p));
        CHECK(std::isnan(gauge_of(s, 0.1)));
    }
    const std::string note = "2 of 4 frames (t = 0.2, 0.3 s) have no fluid particles";

    const Table g = gauge_table(run, {0.1}, false);
    REQUIRE(g.rows.size() == 4);
    CHECK(std::abs(g.rows[0][1] - H) < 0.5 * dx);
    CHECK(std::isnan(g.rows[2][1]));
    CHECK(std::isnan(g.rows[3][1]));
    CHECK(has_text(g.notes, note));
    CHECK(g.warnings.empty());

    const Table p = probe_table(run, {{0.1, 0.05}}, {"pressure"}, false);
    REQUIRE(p.rows.size() == 4);
    CHECK(std::isfinite(p.rows[0][2]));
    CHECK(p.rows[3][1] == 0.0);
    CHECK(std::isnan(p.rows[3][2]));
    CHECK(has_text(p.notes, note));
    CHECK(p.warnings.empty());

    FrontOptions o;
    o.phase = "water";
    const Table fr = front_table(run, o, false);
    CHECK(std::isnan(fr.rows[3][1]));
    CHECK(has_text(fr.notes, "2 of 4 frames (t = 0.2, 0.3 s) have no particles of phase water"));

    // Only empty frames selected: the header only, and a warning (a likely mistake).
    const Table s = surface_table(run, "water", {0.3}, false);
    CHECK(s.rows.empty());
    CHECK(s.notes.empty());
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Catch::Contains("no particles of phase water in the selected frames "
                                              "(t = 0.3 s): the output holds only the header"));
    CHECK(has_text(s.comments, "1 of 1 frame (t = 0.3 s) has no particles of phase water"));
    const Table all = surface_table(run, "water", {}, false);
    CHECK(!all.rows.empty());
    CHECK(all.warnings.empty());
    CHECK(has_text(all.notes, "2 of 4 frames (t = 0.2, 0.3 s) have no particles of phase water"));

    // The command line: exit 0, no VTK error text; with -q the warning only, without it the
    // notes too.
    const fs::path out = scratch("emptying.csv");
    auto r = run_cli("probe " + dir.string() + " --gauge 0.1 -o " + out.string());
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(read_csv(out).rows.size() == 4);
    r = run_cli("probe " + dir.string() + " --at 0.1,0.05 -o " + out.string(), false);
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("sedisph-post: note: probe: run " + dir.string() + ": " +
                                      note + ": their rows are nan"));
    CHECK_THAT(r.err, !Catch::Contains("ERR") && !Catch::Contains("vtk"));
    r = run_cli("surface " + dir.string() + " --times 0.3 -o " + out.string());
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::StartsWith("sedisph-post: warning: surface: run " + dir.string()) &&
                          !Catch::Contains("ERR") && !Catch::Contains("vtk"));
    CHECK_THAT(file_text(out), Catch::EndsWith("time_s,line,x_m,y_m\n"));
    r = run_cli("field " + dir.string() + " --time 0.3 --grid 0.01 -o " +
                scratch("empty.vti").string());
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("particles_000003.vtu: the frame (t = 0.3 s) has no "
                                      "particles, so there is no box to default to; give --box"));
}

TEST_CASE("post: a probe inside a wall is dry and one at a thin edge of fluid is not", "[post]") {
    const fs::path dir = scratch("dry");
    synth::write(dir, rectangle_run());
    const Frame f = read_frame(open_run(dir).frames[0].file);
    const Sampler s(f);
    // Between the second and third wall layers: a few fluid particles at the edge of the
    // support (kernel sum ~0.01), but the wall fills more than 3/4 of it: dry.
    const Sample wall = s.at(-0.02, 0.05);
    CHECK(wall.c_fluid > 0);
    CHECK(wall.c_fluid < 0.05);
    CHECK(wall.inside_wall());
    CHECK(std::isnan(wall.p));
    CHECK(std::isnan(wall.u));
    CHECK(std::isnan(wall.rho));
    // On the bed and in the corner (wall pressure sensors): kernel sums of only ~0.5 and ~0.25,
    // but not inside the wall: wet, with about the pressure there.
    for (const std::array<double, 2>& at :
         {std::array<double, 2>{0.1, 0.0}, std::array<double, 2>{0.002, 0.002}}) {
        const Sample q = s.at(at[0], at[1]);
        INFO("at " << at[0] << ", " << at[1] << ": c_fluid " << q.c_fluid << ", c_wall "
                   << q.c_wall);
        CHECK(q.c_fluid < 0.6);
        CHECK(!q.inside_wall());
        CHECK(q.p == Approx(1000 * 9.81 * H).epsilon(0.15));
    }
    // One and a half spacings above the free surface, where only the top row reaches: a small
    // kernel sum (judge the value by it), but no threshold on it, so that a thin layer reaching
    // a wall sensor is seen (docs/postprocess.md): the pressure of that row, about 0.
    const Sample air = s.at(0.1, H + 1.5 * dx);
    CHECK(air.c_fluid > 0);
    CHECK(air.c_fluid < 0.1);
    CHECK(air.p == Approx(1000 * 9.81 * 0.5 * dx).margin(0.5 * 1000 * 9.81 * dx));
    // The same through probe_table: kernel_sum is reported, the values are nan in the wall.
    const Table t = probe_table(open_run(dir), {{-0.02, 0.05}, {0.1, 0.0}}, {"pressure"}, false);
    CHECK(t.rows[0][t.column("p0_kernel_sum")] == Approx(wall.c_fluid));
    CHECK(std::isnan(t.rows[0][t.column("p0_pressure")]));
    CHECK(std::isfinite(t.rows[0][t.column("p1_pressure")]));
    CHECK(t.warnings.empty()); // both are inside the run's particles
    // And field: nan inside the wall, values on the bed.
    FieldOptions o;
    o.time = 0;
    o.spacing = 0.01;
    o.box = std::array<double, 4>{-0.02, 0.0, 0.1, 0.05};
    const fs::path vti = scratch("dry.vti"), csv = scratch("dry.csv");
    CHECK(write_field(open_run(dir), o, vti).empty());
    const Table ft = read_csv(csv);
    const auto pc = static_cast<std::size_t>(ft.column("pressure_Pa"));
    for (const auto& row : ft.rows) {
        INFO("x = " << row[0] << ", y = " << row[1]);
        if (row[0] < -0.015)
            CHECK(std::isnan(row[pc]));
        else if (row[0] > -1e-9)
            CHECK(std::isfinite(row[pc]));
    }
}

TEST_CASE("post: probes gauges and field boxes outside the particles are warned about", "[post]") {
    const fs::path dir = scratch("outside");
    synth::write(dir, rectangle_run());
    const Run run = open_run(dir);
    const Table t = probe_table(run, {{5, 5}, {0.1, 0.05}}, {"pressure"}, false);
    REQUIRE(t.warnings.size() == 1);
    CHECK_THAT(t.warnings[0],
               Catch::StartsWith("probe: run " + dir.string() +
                                 ": probe 0 at x = 5 m, y = 5 m lies outside the run's particles "
                                 "(x = -0.025 to ") &&
                   Catch::Contains("over all frames, plus 2h = 0.026 m): its values are nan"));
    CHECK(std::isnan(t.rows[0][2]));
    const Table g = gauge_table(run, {-1, 0.1}, false);
    REQUIRE(g.warnings.size() == 1);
    CHECK_THAT(g.warnings[0], Catch::Contains("gauge 0 at x = -1 m lies outside the run's "
                                              "particles (x = -0.025 to "));
    FieldOptions o;
    o.time = 0;
    o.spacing = 0.1;
    o.box = std::array<double, 4>{10, 10, 11, 11};
    const auto w = write_field(run, o, scratch("outside.vti"));
    REQUIRE(w.size() == 1);
    CHECK_THAT(w[0], Catch::Contains("frame particles_000000.vtu: --box 10,10,11,11 lies outside "
                                     "the particles (x = -0.025 to "));
    o.box = std::array<double, 4>{0.05, 0.05, 0.15, 0.5}; // overlaps: no warning
    CHECK(write_field(run, o, scratch("outside.vti")).empty());
    // Also with -q (a likely mistake), exit 0.
    const auto r = run_cli("probe " + dir.string() + " --at 5,5 -o " + scratch("o.csv").string());
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::StartsWith("sedisph-post: warning: probe: run ") &&
                          Catch::Contains("probe 0 at x = 5 m, y = 5 m lies outside"));
}

TEST_CASE("post: probe fields must be named once each", "[post]") {
    const fs::path dir = scratch("fields");
    synth::write(dir, rectangle_run());
    const Run run = open_run(dir);
    CHECK_THAT(post_error([&] {
                   probe_table(run, {{0.1, 0.05}}, {}, false);
               }),
               Catch::Contains("probe --fields: no field given (known: pressure, velocity, "
                               "density)"));
    CHECK_THAT(post_error([&] {
                   probe_table(run, {{0.1, 0.05}}, {"pressure", "velocity", "pressure"}, false);
               }),
               Catch::Contains("probe --fields: \"pressure\" is given twice"));
    const fs::path out = scratch("fields.csv");
    fs::remove(out);
    const std::string a = "probe " + dir.string() + " --at 0.1,0.05 -o " + out.string();
    struct Case {
        std::string fields, text;
    };
    for (const Case& c : std::vector<Case>{
             {"pressure,pressure", "\"pressure\" is given twice"},
             {"\"\"", "no field given"},
             {"pressure,,velocity", "--fields: an empty name in \"pressure,,velocity\""},
             {"pressure,", "--fields: an empty name"}}) {
        const auto r = run_cli(a + " --fields " + c.fields);
        INFO(c.fields << "\n" << r.err);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains(c.text));
    }
    CHECK(!fs::exists(out));
    CHECK(run_cli(a + " --fields density,pressure").code == 0);
    CHECK(read_csv(out).names ==
          std::vector<std::string>{"time_s", "p0_kernel_sum", "p0_density", "p0_pressure"});
}

TEST_CASE("post: field needs a .vti name and writes both files or neither", "[post]") {
    const fs::path dir = scratch("field_pair");
    synth::write(dir, rectangle_run());
    const Run run = open_run(dir);
    FieldOptions o;
    o.time = 0;
    o.spacing = 0.02;
    for (const char* name : {"fb6", "f.csv", "f.VTI", ".vti"}) {
        const fs::path out = scratch(name);
        CHECK_THAT(post_error([&] { write_field(run, o, out); }),
                   Catch::Contains(out.string() + ": the field output must end in .vti"));
        CHECK(!fs::exists(out));
    }
    // f.csv is a folder: nothing new is left, an earlier f.vti is untouched.
    const fs::path vti = scratch("pair.vti"), csv = scratch("pair.csv");
    fs::remove_all(csv);
    fs::create_directories(csv);
    fs::remove(vti);
    CHECK_THAT(post_error([&] { write_field(run, o, vti); }),
               Catch::Contains(csv.string() + ": cannot write, it exists and is not a file"));
    CHECK(!fs::exists(vti));
    std::ofstream(vti) << "old vti\n";
    CHECK(!post_error([&] { write_field(run, o, vti); }).empty());
    CHECK(file_text(vti) == "old vti\n");
    fs::remove_all(csv);
    // Both written.
    REQUIRE(post_error([&] { write_field(run, o, vti); }).empty());
    CHECK_THAT(file_text(vti), Catch::Contains("ImageData"));
    CHECK(read_csv(csv).names[0] == "x_m");
    for (const auto& e : fs::directory_iterator(vti.parent_path()))
        CHECK_THAT(e.path().string(), !Catch::Contains(".tmp"));
    // The CLI refuses a name without .vti with exit code 2 and writes nothing.
    const auto r =
        run_cli("field " + dir.string() + " --time 0 --grid 0.02 -o " + scratch("fb6").string());
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("fb6: the field output must end in .vti"));
    CHECK(!fs::exists(scratch("fb6")));
    CHECK(!fs::exists(scratch("fb6.csv")));
}

TEST_CASE("post: a failed rename puts back the files already renamed", "[post]") {
    const fs::path a = scratch("both_a.txt"), b = scratch("both_b.txt");
    fs::remove_all(b);
    std::ofstream(a) << "old a\n";
    const auto text = [](const std::string& t) {
        return [t](const fs::path& tmp) { std::ofstream(tmp) << t; };
    };
    // b turns into a folder after the checks (while its temporary is written), so it fails
    // after a has been renamed: a must get its old contents back.
    const std::string msg = post_error([&] {
        write_all_atomically({{a, text("new a\n")}, {b, [&](const fs::path& tmp) {
                                                         fs::create_directories(b);
                                                         std::ofstream(tmp) << "new b\n";
                                                     }}});
    });
    CHECK(msg == "cannot write: " + b.string() + " exists and is not a file (a folder?)");
    CHECK(file_text(a) == "old a\n");
    CHECK(fs::is_directory(b));
    fs::remove_all(b);
    // A failing writer: neither file is changed or created, no temporary is left.
    CHECK(post_error([&] {
              write_all_atomically(
                  {{a, text("new a\n")}, {b, [](const fs::path&) { throw PostError("b: no"); }}});
          }) == "b: no");
    CHECK(file_text(a) == "old a\n");
    CHECK(!fs::exists(b));
    for (const auto& e : fs::directory_iterator(a.parent_path()))
        CHECK_THAT(e.path().string(), !Catch::Contains(".tmp"));
    // Success: both replaced.
    write_all_atomically({{a, text("new a\n")}, {b, text("new b\n")}});
    CHECK(file_text(a) == "new a\n");
    CHECK(file_text(b) == "new b\n");
}

TEST_CASE("post: figure front refuses an all-nan curve and an x-max below the data", "[post]") {
    const fs::path curve = scratch("fig_curve.csv"), dry = scratch("fig_nan.csv"),
                   ref = scratch("fig_ref.csv"), late = scratch("fig_late.csv"),
                   png = scratch("fig.png");
    std::ofstream(curve) << "# a front\ntime_s,x_front_m\n0,0.1\n0.1,0.2\n0.2,nan\n";
    std::ofstream(late) << "time_s,T,Z\n0,1,1.5\n1,2,2.5\n";
    std::ofstream(dry) << "# gone\ntime_s,x_front_m\n0,nan\n0.1,nan\n";
    std::ofstream(ref) << "T,Z\n0.5,1\n1,2\n";
    fs::remove(png);
    struct Case {
        std::string args, text;
    };
    for (const Case& c : std::vector<Case>{
             {"--curve " + dry.string(),
              dry.string() + ": no point with finite time_s and x_front_m"},
             {"--curve " + curve.string() + " --curve " + dry.string(), dry.string()},
             {"--curve " + curve.string() + " --x-max -1",
              "--x-max -1: must be above the smallest x of the data, 0 (in " + curve.string()},
             {"--curve " + curve.string() + " --x-max 0", "--x-max 0: must be above"},
             {"--curve " + late.string() + " --reference " + ref.string() + " --x-max 0.4",
              "--x-max 0.4: must be above the smallest x of the data, 0.5 (in " + ref.string()},
             {"--curve " + curve.string() + " --y-column Z",
              curve.string() + ": no column \"Z\""}}) {
        const auto r = run_cli("figure front " + c.args + " -o " + png.string());
        INFO(c.args << "\n" << r.err);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains(c.text));
    }
    CHECK(!fs::exists(png));
}

TEST_CASE("post: compare --quantity takes the options of front", "[post]") {
    const fs::path dir = scratch("compare_front");
    synth::write(dir, rectangle_run());
    const fs::path ref = scratch("compare_front_ref.csv"), json = scratch("compare_front.json");
    std::ofstream(ref) << "t,x\n0,0.2\n0.1,0.2\n";
    auto r = run_cli("compare " + dir.string() +
                     " --quantity front --max-gap 3 --bed-y 0 "
                     "--back-x 0 --reference " +
                     ref.string() + " --json " + json.string() + " --tolerance 0.005");
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK_THAT(file_text(json), Catch::Contains("\"n\": 2"));
    // The same options as front: the same curve.
    FrontOptions o;
    o.phase = "water";
    o.max_gap_dx = 3;
    o.bed_y = 0.0;
    o.back_x = 0.0;
    const Table t = front_table(open_run(dir), o, false);
    CHECK(std::abs(t.rows[0][1] - L) < 0.5 * dx);
    r = run_cli("compare --curve " + ref.string() + " --max-gap 3 --reference " + ref.string());
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--max-gap requires --quantity"));
    CHECK(run_cli("compare " + dir.string() + " --quantity height --bed-y nan --reference " +
                  ref.string())
              .code == 2);
}
