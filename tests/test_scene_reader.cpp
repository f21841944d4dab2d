// The scene reader: every file in tests/bad_scenes/ must be rejected with the key and
// message its header names, at the line marked "# <-- error" (when marked); good scenes
// round-trip through the resolved TOML.
#include "io/scene_reader.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

using namespace sedisph;
namespace fs = std::filesystem;

#ifndef SEDISPH_SOURCE_DIR
#error "SEDISPH_SOURCE_DIR must be defined"
#endif

namespace {
std::string header_value(const std::string& text, const std::string& tag) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("# " + tag + ": ", 0) == 0)
            return line.substr(tag.size() + 4);
    return "";
}
int marked_line(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find("# <-- error") != std::string::npos)
            return n;
    return 0;
}
} // namespace

TEST_CASE("every bad scene fails with its named key, message and line", "[scene]") {
    const fs::path dir = fs::path(SEDISPH_SOURCE_DIR) / "tests" / "bad_scenes";
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".toml")
            continue;
        ++count;
        std::ifstream f(entry.path());
        const std::string text((std::istreambuf_iterator<char>(f)), {});
        const std::string key = header_value(text, "expect-key");
        const std::string msg = header_value(text, "expect-message");
        const int line = marked_line(text);
        INFO(entry.path().filename().string());
        bool threw = false;
        try {
            const io::LoadedScene s = io::read_scene(entry.path().string());
            io::build_checked(s);
        } catch (const io::SceneError& e) {
            threw = true;
            INFO(e.what());
            CHECK(e.key == key);
            CHECK(e.message.find(msg) != std::string::npos);
            CHECK(e.where.file == entry.path().string());
            if (line)
                CHECK(e.where.line == line);
            CHECK(e.where.column >= 1);
        }
        CHECK(threw);
    }
    CHECK(count >= 30);
}

TEST_CASE("command-line overrides (set key=value) apply, and their errors name the argument",
          "[scene]") {
    const std::string good =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases" / "hydrostatic" / "scene.toml").string();
    const io::LoadedScene s = io::read_scene(
        good, {"time.end=0.3", "discretisation.kernel=cubic_spline", "phase[0].max_speed=4.2"});
    CHECK(s.spec.end_time == 0.3);
    CHECK(s.spec.kernel == KernelKind::cubic_spline);
    CHECK(s.spec.phases[0].c0 == Approx(42));
    try {
        io::read_scene(good, {"time.cfl=7"});
        FAIL("no error");
    } catch (const io::SceneError& e) {
        CHECK(e.key == "time.cfl");
        CHECK(e.where.file == "--set time.cfl=7");
    }
    // An unknown key, a table that --set created, a malformed pair and a box corner set
    // on the command line: each error names the --set argument, not the file.
    const std::pair<std::string, std::string> sets[] = {
        {"time.ennd=1", "time.ennd"},
        {"foo.bar=1", "foo"},
        {"physics.gravity=[0]", "physics.gravity"},
        {"fluid[0].box_max=[1.0, 1.5]", "fluid[0].box_min/box_max"},
        {"output.fields=[\"velocity\", \"bogus\"]", "output.fields"},
        {"output.fields=[1]", "output.fields"},
        {"phase=[1]", "phase[0]"}};
    for (const auto& [set, key] : sets) {
        INFO(set);
        try {
            io::build_checked(io::read_scene(good, {set}));
            FAIL("no error");
        } catch (const io::SceneError& e) {
            INFO(e.what());
            CHECK(e.where.file == "--set " + set);
            CHECK(e.key == key);
        }
    }
    // A folder given as the scene is a located error, not a crash.
    try {
        io::read_scene(SEDISPH_SOURCE_DIR);
        FAIL("no error");
    } catch (const io::SceneError& e) {
        CHECK(e.where.file == SEDISPH_SOURCE_DIR);
        CHECK(e.message.find("is a directory") != std::string::npos);
    }
    CHECK_THROWS_AS(io::read_scene(good, {"nonsense"}), io::SceneError);
    CHECK_THROWS_AS(io::read_scene(good, {"phase[5].c0=1"}), io::SceneError);
    CHECK_THROWS_AS(io::read_scene(good, {"time.nonsense=1"}), io::SceneError);
}

TEST_CASE("resolved scenes read back to the same scene", "[scene]") {
    for (const char* name :
         {"hydrostatic/scene.toml", "dambreak_martin_moyce/scene.toml",
          "dambreak_lobovsky/scene.toml", "granular_collapse_lajeunesse/scene_mu_i.toml",
          "granular_collapse_lajeunesse/scene_nonlocal.toml"}) {
        INFO(name);
        const fs::path p = fs::path(SEDISPH_SOURCE_DIR) / "cases" / name;
        const io::LoadedScene a = io::read_scene(p.string());
        const std::string text = io::resolved_toml(a.spec, "test");
        const fs::path tmp = fs::temp_directory_path() /
                             ("resolved_" + fs::path(name).parent_path().string() + ".toml");
        std::ofstream(tmp) << text;
        const io::LoadedScene b = io::read_scene(tmp.string());
        CHECK(io::resolved_toml(b.spec, "test") == text);
        const BuiltScene pa = io::build_checked(a), pb = io::build_checked(b);
        CHECK(pa.particles.x == pb.particles.x);
        CHECK(pa.particles.rho == pb.particles.rho);
        fs::remove(tmp);
    }
}

TEST_CASE("unit slips are warned about: g/cm^3, radians, gravity up", "[scene]") {
    // The granular collapse (its beads a hbp phase, phi = 22 deg): each slip gives one
    // warning naming the --set argument and the key; the scene still reads.
    const std::string path =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/granular_collapse_lajeunesse/scene.toml").string();
    REQUIRE(io::read_scene(path).warnings.empty());
    const auto one = [&](const std::string& set, const std::string& expect) {
        const auto w = io::read_scene(path, {set}).warnings;
        REQUIRE(w.size() == 1);
        INFO(w[0]);
        CHECK(w[0].rfind("--set " + set + ":1:1: ", 0) == 0);
        CHECK(w[0].find(expect) != std::string::npos);
    };
    one("phase[0].rho0=2.5", "phase[0].rho0: is 2.5 kg/m^3");
    one("phase[0].friction_angle=0.384", "in radians it would be 22 degrees");
    one("physics.gravity=[0.0, 9.81]", "physics.gravity: points up");
    CHECK(io::read_scene(path, {"phase[0].friction_angle=1.6"}).warnings.empty());
}

TEST_CASE("a wall sliding along itself on continuity walls is warned about, not refused",
          "[scene]") {
    // The granular collapse's gate (wall[1], lifted along itself) on mDBC walls, as the case
    // has it: no warning. The same on continuity (DBC) walls: one warning, naming the file,
    // the line of the gate's points and the key; the scene still reads.
    const std::string path =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/granular_collapse_lajeunesse/scene.toml").string();
    CHECK(io::read_scene(path).warnings.empty());
    const io::LoadedScene dbc = io::read_scene(path, {"boundary.wall_density=continuity"});
    REQUIRE(dbc.warnings.size() == 1);
    const std::string& w = dbc.warnings[0];
    INFO(w);
    std::ifstream in(path);
    std::string line;
    int gate_line = 0, wall_count = 0;
    for (int n = 1; std::getline(in, line) && gate_line == 0; ++n) {
        wall_count += line.rfind("[[wall]]", 0) == 0;
        if (wall_count == 2 && line.rfind("points", 0) == 0)
            gate_line = n;
    }
    CHECK(w.rfind(path + ":" + std::to_string(gate_line) + ":", 0) == 0);
    CHECK(w.find("wall[1].motion: ") != std::string::npos);
    CHECK(w.find("\"extrapolated\"") != std::string::npos);
    // A wall moved normal to itself (a piston) is not sliding: no warning.
    CHECK(
        io::read_scene(path, {"boundary.wall_density=continuity", "motion[0].velocity=[1.0, 0.0]"})
            .warnings.empty());
}

TEST_CASE("a phase that fills no fluid region is warned about at its table", "[scene]") {
    // The dam break with a second phase listed before the water and used by no region:
    // one warning, at the line of that [[phase]] table, naming the phase; the scene reads
    // (and runs as without it: regression "a phase the scene declares and does not use
    // changes nothing").
    const std::string src =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/dambreak_martin_moyce/scene.toml").string();
    REQUIRE(io::read_scene(src).warnings.empty());
    std::ifstream in(src);
    std::ostringstream text;
    std::string line;
    int phase_line = 0;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.rfind("[[phase]]", 0) == 0 && phase_line == 0) {
            phase_line = n;
            text << "[[phase]]\nname = \"mud\"\nrho0 = 2000.0\nmax_speed = 2.5\n\n";
        }
        text << line << "\n";
    }
    REQUIRE(phase_line > 0);
    const fs::path path = fs::temp_directory_path() / "sedisph_unused_phase.toml";
    std::ofstream(path) << text.str();
    const io::LoadedScene scene = io::read_scene(path.string());
    fs::remove(path);
    REQUIRE(scene.warnings.size() == 1);
    const std::string& w = scene.warnings[0];
    INFO(w);
    CHECK(w.rfind(path.string() + ":" + std::to_string(phase_line) + ":", 0) == 0);
    CHECK(w.find("phase[0].name: ") != std::string::npos);
    CHECK(w.find("\"mud\" fills no [[fluid]] region") != std::string::npos);
    CHECK(scene.spec.fluids[0].phase_index == 1);
}

TEST_CASE("a dynamic wall particle carries the mass of the area it stands for", "[scene]") {
    // Rows dx apart across the wall, `boundary.spacing` apart along it: m = rho s dx. With
    // s = dx/2 and m = rho dx^2 (as before) every wall term through the mass was twice as
    // strong.
    const std::string tank =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases" / "hydrostatic" / "scene.toml").string();
    for (const double s : {0.0, 0.01}) {
        std::vector<std::string> sets;
        if (s > 0)
            sets.push_back("boundary.spacing=" + std::to_string(s));
        const io::LoadedScene scene = io::read_scene(tank, sets);
        const BuiltScene b = io::build_checked(scene);
        const double dx = scene.spec.dx, spacing = s > 0 ? s : dx;
        INFO("spacing " << spacing);
        REQUIRE(b.wall_count > 0);
        for (std::size_t i = 0; i < b.particles.size(); ++i)
            if (b.particles.kind[i] == Kind::wall)
                REQUIRE(double(b.particles.m[i]) ==
                        Approx(double(b.particles.rho[i]) * spacing * dx).epsilon(1e-12));
    }
}

TEST_CASE("solids: no fluid inside an obstacle and no two particles closer than dx/2", "[scene]") {
    // The slow, obvious check of the builder's clipping: every pair of particles, brute
    // force. An obstacle thinner than its two faces' wall layers (0.05 m against 2 x 3
    // layers of dx = 0.01 m, and 2 x 3 layers of 0.02 m), and a water box drawn across it.
    const std::string path = (fs::path(SEDISPH_SOURCE_DIR) / "tests/scenes/obstacle.toml").string();
    for (const std::vector<std::string>& sets : {std::vector<std::string>{},
                                                 {"discretisation.dx=0.02"},
                                                 {"fluid[0].box_max=[0.72, 0.4]"}}) {
        INFO((sets.empty() ? std::string("as written") : sets[0]));
        const io::LoadedScene scene = io::read_scene(path, sets);
        const BuiltScene b = io::build_checked(scene);
        const Particles& P = b.particles;
        const double dx = scene.spec.dx;
        double closest = 1e9;
        for (std::size_t i = 0; i < P.size(); ++i)
            for (std::size_t j = i + 1; j < P.size(); ++j)
                closest =
                    std::min(closest, double(norm(Vec2{P.x[i], P.y[i]} - Vec2{P.x[j], P.y[j]})));
        CHECK(closest >= 0.5 * dx * (1 - 1e-6));
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.kind[i] == Kind::fluid)
                REQUIRE_FALSE((P.x[i] > 0.7 && P.x[i] < 0.75 && P.y[i] < 0.1));
            // No wall particle on a face of the obstacle (its mirror point, for the mDBC
            // wall pressure, would be on the dry side), except the feet on the bed.
            else if (P.y[i] > 0.25 * dx && P.y[i] < 0.1)
                REQUIRE((std::abs(P.x[i] - 0.7) >= 0.5 * dx * (1 - 1e-6) &&
                         std::abs(P.x[i] - 0.75) >= 0.5 * dx * (1 - 1e-6)));
        }
        // The thin solid is reported; so is the water drawn across it.
        const auto warnings = io::geometry_warnings(scene, b);
        CHECK(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("wall[1].points: ") != std::string::npos;
        }));
        CHECK(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
                  return w.find("lie behind wall[1]") != std::string::npos;
              }) == (sets.size() == 1 && sets[0].rfind("fluid", 0) == 0));
    }
    // A tank traced the wrong way round leaves every node of the water behind it: refused.
    try {
        io::build_checked(io::read_scene(path, {"wall[0].flip_normal=true"}));
        FAIL("no error");
    } catch (const io::SceneError& e) {
        CHECK(e.key == "fluid[0].box_min/box_max");
        CHECK(e.message.find("lie behind a wall") != std::string::npos);
    }
}

TEST_CASE("a region the lattice covers by less than 90 % is reported", "[scene]") {
    // The Heinrich wedge (0.21125 m^2, 0.65 m legs): at dx = 0.06 m its 45 particles cover
    // 0.162 m^2, 23 % less; at dx = 0.05 m 0.195 m^2 (8 % less, no warning; the case's own
    // dx = 0.02 m is 6 % less, in its README).
    const std::string path =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/submerged_landslide_heinrich/scene.toml").string();
    const auto warnings = [&](const std::string& dx) {
        const io::LoadedScene scene = io::read_scene(path, {"discretisation.dx=" + dx});
        std::vector<std::string> out;
        for (const std::string& m : io::geometry_warnings(scene, io::build_checked(scene)))
            if (m.find("particles cover") != std::string::npos)
                out.push_back(m);
        return out;
    };
    const auto coarse = warnings("0.06");
    REQUIRE(coarse.size() == 1);
    CHECK(coarse[0].find("fluid[0].polygon: its 45 particles cover 0.162 m^2 of the region's "
                         "0.21125 m^2 (23 % less") != std::string::npos);
    CHECK(warnings("0.05").empty());
}

TEST_CASE("a region edge off the lattice is reported with the gap its particles leave", "[scene]") {
    // The granular column (l0 = 0.053 m, h0 = 0.0318 m) against its gate at x = 0.053 m. At
    // l0/20 both edges are whole; at dx = 2 mm the column is 26.5 spacings wide and its
    // particles' cells end 1 mm short of the gate (15.9 rows: they end 0.2 mm past the top,
    // under the quarter-spacing threshold). The gap is checked against the particles built.
    const std::string path =
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/granular_collapse_lajeunesse/scene.toml").string();
    double x_start = 0, x_end = 0, y_end = 0; // the built particles' cells
    const auto lattice_warnings = [&](const std::vector<std::string>& sets) {
        const io::LoadedScene scene = io::read_scene(path, sets);
        const BuiltScene b = io::build_checked(scene);
        x_start = 1, x_end = y_end = -1;
        for (std::size_t i = 0; i < b.particles.size(); ++i)
            if (b.particles.kind[i] == Kind::fluid) {
                x_start = std::min(x_start, double(b.particles.x[i]) - 0.5 * scene.spec.dx);
                x_end = std::max(x_end, double(b.particles.x[i]) + 0.5 * scene.spec.dx);
                y_end = std::max(y_end, double(b.particles.y[i]) + 0.5 * scene.spec.dx);
            }
        std::vector<std::string> out;
        for (const std::string& m : io::geometry_warnings(scene, b))
            if (m.find("spacings from the origin") != std::string::npos)
                out.push_back(m);
        return out;
    };
    CHECK(lattice_warnings({"discretisation.dx=0.00265"}).empty());
    CHECK(x_end == Approx(0.053).epsilon(1e-9));
    const auto w = lattice_warnings({"discretisation.dx=0.002"});
    REQUIRE(w.size() == 1);
    CHECK(w[0].find("fluid[0].box_min/box_max: its edge x = 0.053 m is 26.5 spacings from the "
                    "origin: the lattice (nodes at (i + 1/2) dx) ends 0.001 m (0.5 dx) short of "
                    "it, so a wall or gate along that edge starts 1 dx from the fluid") !=
          std::string::npos);
    CHECK(x_end == Approx(0.052).epsilon(1e-9)); // 0.001 m short, as reported
    CHECK(y_end == Approx(0.032).epsilon(1e-9)); // 0.2 mm past h0: not reported
    // A left edge on a node (0.5 spacings): the node is the region's, the cells reach past.
    const auto left = lattice_warnings({"discretisation.dx=0.002", "fluid[0].box_min=[0.001,0.0]"});
    REQUIRE(left.size() == 2);
    CHECK(std::any_of(left.begin(), left.end(), [](const std::string& m) {
        return m.find("its edge x = 0.001 m is 0.5 spacings from the origin: the lattice (nodes "
                      "at (i + 1/2) dx) ends 0.001 m (0.5 dx) past it") != std::string::npos;
    }));
    CHECK(x_start == Approx(0.0).margin(1e-12)); // cells from 0, 0.001 m past the edge
    // Edges shared by two regions interlock on the common lattice: not reported (the
    // Heinrich wedge's vertical face, x = 0.75 m, is 37.5 spacings at dx = 0.02 m).
    const io::LoadedScene heinrich = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/submerged_landslide_heinrich/scene.toml").string());
    CHECK(io::geometry_warnings(heinrich, io::build_checked(heinrich)).empty());
}

TEST_CASE("the case scenes build without geometry warnings", "[scene]") {
    for (const auto& entry : fs::directory_iterator(fs::path(SEDISPH_SOURCE_DIR) / "cases")) {
        for (const auto& f : fs::directory_iterator(entry.path())) {
            if (f.path().extension() != ".toml" || f.path().filename() == "expect.toml")
                continue;
            INFO(f.path().string());
            const io::LoadedScene scene = io::read_scene(f.path().string());
            CHECK(io::geometry_warnings(scene, io::build_checked(scene)).empty());
        }
    }
}

TEST_CASE("the nonlocal law's keys: where they apply, and the fluidity it adds", "[scene]") {
    const fs::path dir = fs::path(SEDISPH_SOURCE_DIR) / "cases/granular_collapse_lajeunesse";
    const io::LoadedScene nl = io::read_scene((dir / "scene_nonlocal.toml").string());
    REQUIRE(nl.spec.phases[0].friction_law == FrictionLaw::nonlocal);
    CHECK(nl.spec.phases[0].nonlocal_amplitude == Approx(0.48));
    CHECK(nl.spec.nonlocal());
    CHECK(std::find(nl.spec.fields.begin(), nl.spec.fields.end(), "fluidity") !=
          nl.spec.fields.end());
    const io::LoadedScene mu_i = io::read_scene((dir / "scene_mu_i.toml").string());
    CHECK_FALSE(mu_i.spec.nonlocal());
    CHECK(std::find(mu_i.spec.fields.begin(), mu_i.spec.fields.end(), "fluidity") ==
          mu_i.spec.fields.end());
    const auto error_of = [](const fs::path& p, std::vector<std::string> sets) {
        try {
            io::read_scene(p.string(), sets);
        } catch (const io::SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(error_of(dir / "scene_mu_i.toml", {"phase[0].nonlocal_amplitude=0.5"}),
               Catch::Contains("phase[0].nonlocal_amplitude") &&
                   Catch::Contains("applies to friction_law = \"nonlocal\" only"));
    CHECK_THAT(error_of(dir / "scene.toml", {"phase[0].grain_diameter=0.001"}),
               Catch::Contains("applies to friction_law = \"mu_i\" or \"nonlocal\" only"));
    CHECK_THAT(error_of(dir / "scene_nonlocal.toml", {"phase[0].nonlocal_amplitude=-1"}),
               Catch::Contains("phase[0].nonlocal_amplitude"));
    CHECK_THAT(
        error_of(dir / "scene_nonlocal.toml", {"output.fields=[\"fluidity\", \"velocity\"]"}),
        Catch::Equals("no error"));
    CHECK_THAT(error_of(dir / "scene_mu_i.toml", {"output.fields=[\"fluidity\"]"}),
               Catch::Contains("unknown field \"fluidity\""));
}
