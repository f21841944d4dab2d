// yield_pressure = "overburden" in two-phase scenes: the grains' effective stress, buoyant
// where the water stands over them and dry where it does not (solver/simulation.cpp
// compute_overburden), against a slow, obvious evaluation of the same columns.
#include "io/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

using namespace sedisph;
namespace fs = std::filesystem;

namespace {
io::LoadedScene load(const std::string& relative, const std::vector<std::string>& sets) {
    return io::read_scene((fs::path(SEDISPH_SOURCE_DIR) / relative).string(), sets);
}

/// Largest relative difference, over the sediment particles, between the yield stress the
/// solver gives at t = 0 and sin(phi) times the effective stress of the particle's column
/// computed here particle by particle: T, S the tops of the sediment and of the water in
/// the dx-wide column plus dx/2, sigma' = g [rho_s (T - y) + rho_w max(0, S - T) -
/// rho_w max(0, S - y)]. `dry` counts the particles with no water over their column.
real worst_error(const io::LoadedScene& scene, int soil, real phi_deg, int& dry, int& n) {
    Simulation sim(scene.spec);
    const Rates& r = sim.compute_rates();
    const Particles& P = sim.particles();
    const real dx = scene.spec.dx, x0 = scene.spec.domain_min.x, g = 9.81;
    const real rho_s = scene.spec.phases[static_cast<std::size_t>(soil)].rho0;
    const real rho_w = scene.spec.phases[0].rho0;
    const real inf = std::numeric_limits<real>::infinity();
    std::map<long, real> top_s, top_w;
    auto col = [&](std::size_t i) { return static_cast<long>(std::floor((P.x[i] - x0) / dx)); };
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid) {
            auto& m = P.phase[i] == soil ? top_s : top_w;
            const auto it = m.find(col(i));
            m[col(i)] = it == m.end() ? P.y[i] : std::max(it->second, P.y[i]);
        }
    real worst = 0;
    dry = n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid || P.phase[i] != soil)
            continue;
        const real T = top_s[col(i)] + dx / 2;
        const real S = top_w.count(col(i)) ? top_w[col(i)] + dx / 2 : -inf;
        const real sigma = g * (rho_s * (T - P.y[i]) + rho_w * std::max<real>(0, S - T) -
                                rho_w * std::max<real>(0, S - P.y[i]));
        const real want = sigma * std::sin(phi_deg * M_PI / 180);
        if (T - P.y[i] < dx) // the top row: a small number, checked through the others
            continue;
        worst = std::max(worst, std::abs(r.yield_stress[i] - want) / want);
        ++n;
        dry += S == -inf;
    }
    return worst;
}
} // namespace

TEST_CASE("two-phase overburden: dry above the water, buoyant below it", "[rheology]") {
    int dry = 0, n = 0;
    SECTION("a slide above the reservoir (tests/scenes/subaerial_slide.toml): dry") {
        const auto scene =
            load("tests/scenes/subaerial_slide.toml", {"phase[1].yield_pressure=\"overburden\""});
        // Before: rho_s - rho_w for every grain, 0.487 of the dry weight above the water.
        CHECK(worst_error(scene, 1, 30.0, dry, n) < 1e-9);
        CHECK(n > 50);
        CHECK(dry == n);
        // And the obvious figure: the wedge's flat top at y = 1.5 m, sigma' = rho_s g depth.
        Simulation sim(scene.spec);
        const Rates& r = sim.compute_rates();
        const Particles& P = sim.particles();
        int checked = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == Kind::fluid && P.phase[i] == 1 && P.x[i] > 0.15 && P.x[i] < 0.45 &&
                P.y[i] < 1.5 - 0.03) {
                CHECK(r.yield_stress[i] == Approx(1950 * 9.81 * (1.5 - P.y[i]) * 0.5));
                ++checked;
            }
        CHECK(checked > 20);
    }
    SECTION("Heinrich's gravel under 0.1 m of water and more: buoyant") {
        const auto scene =
            load("cases/submerged_landslide_heinrich/scene.toml",
                 {"phase[1].yield_pressure=\"overburden\"", "discretisation.dx=0.04"});
        CHECK(worst_error(scene, 1, 22.0, dry, n) < 1e-9);
        CHECK(n > 50);
        CHECK(dry == 0);
    }
}
