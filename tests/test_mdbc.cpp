// mDBC wall density (boundary.wall_density = "extrapolated", solver/simulation.cpp
// mdbc_walls): the first-order corrected interpolation at each wall particle's ghost node,
// extrapolated along its gradient, reproduces a linear pressure field exactly, which a
// plain kernel average (Shepard) does not; a fluid in tension leaves the walls at rho0.
#include "io/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace sedisph;
namespace fs = std::filesystem;

namespace {
io::LoadedScene tank() {
    io::LoadedScene s = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "cases" / "hydrostatic" / "scene.toml").string());
    s.spec.wall_density = WallDensity::extrapolated;
    return s;
}
} // namespace

TEST_CASE("mDBC walls take a linear pressure field exactly", "[mdbc]") {
    const io::LoadedScene scene = tank();
    Simulation sim(scene.spec);
    // The slow, obvious answer: the field itself, at the wall particle.
    auto field = [](real x, real y) { return 2000 + 300 * x + 9810 * (0.5 - y); };
    Particles& S = sim.state();
    for (std::size_t i = 0; i < S.size(); ++i)
        if (S.kind[i] == Kind::fluid)
            S.p[i] = field(S.x[i], S.y[i]);
    sim.compute_rates();
    const Particles& P = sim.particles();
    const real h = scene.spec.h();
    std::size_t checked = 0;
    for (std::size_t b = 0; b < P.size(); ++b) {
        if (P.kind[b] != Kind::wall)
            continue;
        // Away from the corners and the free surface, where the ghost's support is whole
        // along the wall (it is cut by the wall itself, which the correction handles).
        const bool bed = P.y[b] < 0 && P.x[b] > 3 * h && P.x[b] < 1 - 3 * h;
        const bool side = (P.x[b] < 0 || P.x[b] > 1) && P.y[b] > 3 * h && P.y[b] < 0.5 - 3 * h;
        if (!bed && !side)
            continue;
        INFO("wall particle at (" << P.x[b] << ", " << P.y[b] << ")");
        CHECK(P.p[b] == Approx(field(P.x[b], P.y[b])).epsilon(1e-9));
        // And its density is that pressure's, from the phase's EOS.
        const real B = 1000 * 22.0 * 22.0 / 7;
        CHECK(P.rho[b] == Approx(1000 * std::pow(1 + P.p[b] / B, 1.0 / 7)).epsilon(1e-12));
        ++checked;
    }
    CHECK(checked > 100);
}

TEST_CASE("mDBC walls never pull: a fluid in tension leaves them at rho0", "[mdbc]") {
    const io::LoadedScene scene = tank();
    Simulation sim(scene.spec);
    Particles& S = sim.state();
    for (std::size_t i = 0; i < S.size(); ++i)
        if (S.kind[i] == Kind::fluid)
            S.p[i] = -500;
    sim.compute_rates();
    const Particles& P = sim.particles();
    for (std::size_t b = 0; b < P.size(); ++b)
        if (P.kind[b] == Kind::wall) {
            CHECK(P.p[b] == 0);
            CHECK(P.rho[b] == 1000);
        }
}
