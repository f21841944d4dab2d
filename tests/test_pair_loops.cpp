// The pair-once loop (each pair evaluated once, j given its share) against the gather
// loop (each particle sums all its neighbours): the same sums regrouped, so they must
// agree to round-off on a real, moving state, for every Newtonian model combination.
#include "io/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace sedisph;
namespace fs = std::filesystem;

TEST_CASE("pair-once and gather loops give the same rates", "[operators][pair_once]") {
    // Martin & Moyce's column at a/20 (800 fluid + 879 wall particles,
    // tests/scenes/pair_loops_dambreak.toml) 0.06 s after release: the front is running
    // along the floor, so velocities, pressures, wall contacts and the free surface all
    // enter the sums.
    const std::vector<std::string> variant = GENERATE(
        std::vector<std::string>{},
        std::vector<std::string>{"physics.viscosity=\"laminar_sps\"",
                                 "physics.density_diffusion=\"molteni_colagrossi2009\"",
                                 "physics.continuity=\"volume\"",
                                 "discretisation.kernel=\"cubic_spline\""},
        std::vector<std::string>{"boundary.type=\"repulsive\"", "physics.viscosity=\"laminar\"",
                                 "physics.density_diffusion=\"none\""},
        std::vector<std::string>{"boundary.type=\"repulsive\""},
        std::vector<std::string>{"physics.viscosity=\"laminar\"", "wall[0].free_slip=true"});
    CAPTURE(variant);
    const io::LoadedScene scene = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "tests/scenes/pair_loops_dambreak.toml").string(), variant);
    REQUIRE(scene.spec.pair_once);
    Simulation once(scene.spec);
    while (once.time() < 0.06 - 1e-12)
        once.step(0.06 - once.time());
    SceneSpec gather_spec = scene.spec;
    gather_spec.pair_once = false;
    Simulation gather(gather_spec);
    gather.state() = once.particles();

    const Rates a = once.compute_rates();
    const Rates& b = gather.compute_rates();
    const Particles& P = once.particles();
    const std::size_t n = P.size();
    REQUIRE(a.ax.size() == n);
    // Scales: the largest magnitude of each rate over the set (accelerations include g).
    real amax = 0, dmax = 0, mmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
        amax = std::max({amax, std::abs(b.ax[i]), std::abs(b.ay[i])});
        dmax = std::max(dmax, std::abs(b.drho[i]));
        mmax = std::max(mmax, b.max_mu[i]);
    }
    REQUIRE(amax > 9.81);
    REQUIRE(dmax > 0);
    REQUIRE(mmax > 0);
    // 1e-10 of the largest value: each rate is a sum of ~30 terms, regrouped and rounded
    // differently (~1e-15 relative each); a missing or doubled pair term would be a
    // ~1/30 error, 1e8 times larger.
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < n; ++i) {
        CAPTURE(i, P.x[i], P.y[i], static_cast<int>(P.kind[i]));
        REQUIRE(a.ax[i] == Approx(b.ax[i]).margin(1e-10 * amax));
        REQUIRE(a.ay[i] == Approx(b.ay[i]).margin(1e-10 * amax));
        REQUIRE(a.drho[i] == Approx(b.drho[i]).margin(1e-10 * dmax));
        REQUIRE(a.max_mu[i] == Approx(b.max_mu[i]).margin(1e-12 * mmax));
        REQUIRE(a.neighbours[i] == b.neighbours[i]);
        fluid += P.kind[i] == Kind::fluid;
    }
    CHECK(fluid == 800);
}
