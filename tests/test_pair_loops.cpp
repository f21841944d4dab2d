// The pair-once loop (each pair evaluated once, j given its share) against the gather
// loop (each particle sums all its neighbours): the same sums regrouped, so they must
// agree to round-off on a real, moving state, for every Newtonian model combination.
#include "io/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

using namespace sedisph;
namespace fs = std::filesystem;

namespace {
/// Runs `scene` to t_end with the pair-once loop, stirs the fluid (random velocities of
/// up to +-u/2 and densities and pressures of +-0.05 %, fixed seed, so that every pair
/// term is far from zero without a long and, under the sanitizer, slow run), then
/// evaluates the rates of that state with both loops and requires them to agree.
/// Returns the number of fluid particles.
std::size_t compare_loops(const io::LoadedScene& scene, real t_end, real u) {
    REQUIRE(scene.spec.pair_once);
    Simulation once(scene.spec);
    while (once.time() < t_end - 1e-12)
        once.step(t_end - once.time());
    {
        Particles& S = once.state();
        std::mt19937_64 gen(12345);
        std::uniform_real_distribution<real> r(-0.5, 0.5);
        for (std::size_t i = 0; i < S.size(); ++i) {
            if (S.kind[i] != Kind::fluid)
                continue;
            S.vx[i] += u * r(gen);
            S.vy[i] += u * r(gen);
            S.rho[i] *= 1 + 1e-3 * r(gen);
            S.p[i] += 1e-3 * r(gen) * std::abs(S.p[i]);
        }
        if (!S.fluidity.empty()) // a nonlocal phase: its fluidity too (drawn after the rest)
            for (std::size_t i = 0; i < S.size(); ++i)
                if (S.kind[i] == Kind::fluid)
                    S.fluidity[i] = 20 * (r(gen) + real(0.5));
    }
    SceneSpec gather_spec = scene.spec;
    gather_spec.pair_once = false;
    Simulation gather(gather_spec);
    gather.state() = once.particles();

    const Rates a = once.compute_rates();
    const Rates& b = gather.compute_rates();
    const Particles& P = once.particles();
    const std::size_t n = P.size();
    REQUIRE(a.ax.size() == n);
    // Scales: the largest magnitude of each rate over the set.
    real amax = 0, dmax = 0, mmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
        amax = std::max({amax, std::abs(b.ax[i]), std::abs(b.ay[i])});
        dmax = std::max(dmax, std::abs(b.drho[i]));
        mmax = std::max(mmax, b.max_mu[i]);
    }
    REQUIRE(amax > 1);
    REQUIRE(dmax > 0);
    REQUIRE(mmax > 0);
    // 1e-10 of the largest value: each rate is a sum of ~30 terms, regrouped and rounded
    // differently (~1e-15 relative each); a missing or doubled pair term would be a
    // ~1/30 error, 1e8 times larger.
    // The velocity-gradient pass's own outputs (SPS stresses, strain rate, viscosity,
    // yield stress, concentration), where the scene has them: the same bound.
    auto same_field = [&](const std::vector<real>& fa, const std::vector<real>& fb,
                          const char* name) {
        CAPTURE(name);
        REQUIRE(fa.size() == fb.size());
        real scale = 0;
        for (real v : fb)
            scale = std::max(scale, std::abs(v));
        for (std::size_t i = 0; i < fa.size(); ++i) {
            CAPTURE(i);
            REQUIRE(fa[i] == Approx(fb[i]).margin(1e-10 * scale));
        }
    };
    same_field(a.txx, b.txx, "txx");
    same_field(a.txy, b.txy, "txy");
    same_field(a.tyy, b.tyy, "tyy");
    same_field(a.strain_rate, b.strain_rate, "strain_rate");
    same_field(a.eta, b.eta, "eta");
    same_field(a.yield_stress, b.yield_stress, "yield_stress");
    same_field(a.concentration, b.concentration, "concentration");
    same_field(a.dg, b.dg, "dg");
    same_field(a.dg_stiffness, b.dg_stiffness, "dg_stiffness");
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < n; ++i) {
        CAPTURE(i, P.x[i], P.y[i], static_cast<int>(P.kind[i]), static_cast<int>(P.phase[i]));
        REQUIRE(a.ax[i] == Approx(b.ax[i]).margin(1e-10 * amax));
        REQUIRE(a.ay[i] == Approx(b.ay[i]).margin(1e-10 * amax));
        REQUIRE(a.drho[i] == Approx(b.drho[i]).margin(1e-10 * dmax));
        REQUIRE(a.max_mu[i] == Approx(b.max_mu[i]).margin(1e-12 * mmax));
        REQUIRE(a.neighbours[i] == b.neighbours[i]);
        fluid += P.kind[i] == Kind::fluid;
    }
    return fluid;
}

io::LoadedScene load(const std::string& relative, const std::vector<std::string>& sets) {
    return io::read_scene((fs::path(SEDISPH_SOURCE_DIR) / relative).string(), sets);
}
} // namespace

TEST_CASE("pair-once and gather loops give the same rates", "[operators][pair_once]") {
    // Martin & Moyce's column at a/20 (800 fluid + 879 wall particles,
    // tests/scenes/pair_loops_dambreak.toml) 0.01 s after release, stirred: velocities,
    // pressures, wall contacts and the free surface all enter the sums.
    const std::vector<std::string> variant = GENERATE(
        std::vector<std::string>{},
        std::vector<std::string>{"physics.viscosity=\"laminar_sps\"",
                                 "physics.density_diffusion=\"molteni_colagrossi2009\"",
                                 "physics.continuity=\"volume\"",
                                 "discretisation.kernel=\"cubic_spline\""},
        std::vector<std::string>{"boundary.type=\"repulsive\"", "physics.viscosity=\"laminar\"",
                                 "physics.density_diffusion=\"none\""},
        std::vector<std::string>{"boundary.type=\"repulsive\""},
        std::vector<std::string>{"physics.viscosity=\"laminar\"", "wall[0].free_slip=true"},
        std::vector<std::string>{"wall[0].free_slip=true"});
    CAPTURE(variant);
    const io::LoadedScene scene = load("tests/scenes/pair_loops_dambreak.toml", variant);
    CHECK(compare_loops(scene, 0.01, 0.5) == 800);
}

TEST_CASE("pair-once and gather loops agree for rheology and two phases",
          "[operators][pair_once]") {
    SECTION("granular collapse, l0/20, 0.01 s: HBP with Mohr-Coulomb, the gate lifting") {
        const std::vector<std::string> variant =
            GENERATE(std::vector<std::string>{},
                     std::vector<std::string>{"physics.rheology_form=\"stress\"",
                                              "physics.viscosity_average=\"arithmetic\""},
                     std::vector<std::string>{"boundary.wall_continuity=\"particle\""});
        CAPTURE(variant);
        std::vector<std::string> sets = {"discretisation.dx=0.00265", "time.end=0.01",
                                         "time.output_interval=0.01"};
        sets.insert(sets.end(), variant.begin(), variant.end());
        CHECK(compare_loops(load("cases/granular_collapse_lajeunesse/scene.toml", sets), 0.01,
                            0.05) > 200);
    }
    SECTION("granular collapse, l0/20, 0.01 s: the nonlocal fluidity law") {
        CHECK(compare_loops(
                  load("cases/granular_collapse_lajeunesse/scene_nonlocal.toml",
                       {"discretisation.dx=0.00265", "time.end=0.01", "time.output_interval=0.01"}),
                  0.01, 0.05) > 200);
    }
    SECTION("submerged landslide, dx = 0.04 m, 0.01 s: water and HBP sediment") {
        const std::vector<std::string> variant =
            GENERATE(std::vector<std::string>{},
                     std::vector<std::string>{"physics.pressure_gradient=\"symmetric\""});
        CAPTURE(variant);
        std::vector<std::string> sets = {"discretisation.dx=0.04", "time.end=0.01",
                                         "time.output_interval=0.01"};
        sets.insert(sets.end(), variant.begin(), variant.end());
        CHECK(compare_loops(load("cases/submerged_landslide_heinrich/scene.toml", sets), 0.01,
                            0.2) > 2000);
    }
}
