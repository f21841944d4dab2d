// Coulomb wall friction (solver/rates.hpp cap_wall_friction): the friction part of a fluid
// particle's wall viscous force is at most tau_f / p_wall (sin(delta)) times the wall's
// pressure force on it. The slow, obvious check is Coulomb's law on the totals of a plug
// that slides on a flat bed: with every particle at the same velocity, the fluid's internal
// forces cancel pair by pair, so the sum of m_i a_i along the bed is the wall's traction,
// and the wall's normal force is the sum of the wall pairs' pressure forces.
#include "io/scene_reader.hpp"
#include "solver/eos.hpp"
#include "solver/models/rheology.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace sedisph;
namespace fs = std::filesystem;

TEST_CASE("HBP terms are the yield and consistency terms whose capped sum is eta", "[rheology]") {
    // The bound's friction share (solver/rates.hpp) is terms().yield over their sum.
    HerschelBulkleyPapanastasiou law{0.15, 0.25, 50.0, 1e30};
    const real tau = 120;
    for (real gd : {1e-12, 1e-9, 1.9e-8, 2.1e-8, 1e-6, 1e-3, 0.1, 1.0, 10.0, 300.0}) {
        INFO("gd = " << gd);
        // Slow: both terms from their definitions in long double.
        const long double g = gd;
        const long double ey = tau * (1 - std::exp(-50.0L * g)) / g;
        const long double ev = 0.15L * std::pow(g, -0.75L);
        const auto t = law.terms(gd, tau);
        CHECK(t.yield == Approx(double(ey)).epsilon(1e-9));
        CHECK(t.consistency == Approx(double(ev)).epsilon(1e-12));
        CHECK(law.eta(gd, tau) == t.yield + t.consistency);
    }
    // Bingham (n = 1) at rest: eta -> tau m + mu0.
    HerschelBulkleyPapanastasiou bingham{10.0, 1.0, 100.0, 1e30};
    CHECK(bingham.terms(0, 300).yield == Approx(300.0 * 100));
    CHECK(bingham.terms(0, 300).consistency == 10);
}

TEST_CASE("a plug sliding on the bed is held by sin(delta) times the wall's normal force",
          "[wall_friction]") {
    // cases/static_slope_hbp as a level, purely frictional layer (phi = 40 deg inside, the
    // bed's delta below), H = 0.16 m, dx = 0.02 m, periodic in x, at rest in y
    // (hydrostatic start) and sliding at U along the bed. mu0 = 1e-3 Pa s leaves only
    // friction: mu0 U / dx = 5e-3 Pa against the bed's ~600 Pa of friction.
    // At the hydrostatic start both wall densities give the same, linear, wall pressure;
    // with the fluid's pressure raised by a uniform p_extra they part: an extrapolated
    // (mDBC) wall takes the fluid's pressure, a continuity wall keeps its own density, so
    // the two walls press on the plug differently and the bound must follow each.
    const std::string wall_density = GENERATE(as<std::string>{}, "continuity", "extrapolated");
    const real delta = GENERATE(15.0, 30.0);
    const real p_extra = GENERATE(0.0, 300.0);
    const real U = 0.1;
    const io::LoadedScene scene = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "cases" / "static_slope_hbp" / "scene.toml").string(),
        {"physics.gravity=[0.0,-9.81]", "phase[0].cohesion=0.0", "phase[0].friction_angle=40.0",
         "phase[0].bed_friction_angle=" + std::to_string(delta), "phase[0].mu0=0.001",
         "phase[0].m=1000.0", "phase[0].eta_max=20000.0", "phase[0].max_speed=2.0",
         "discretisation.dx=0.02", "domain.min=[0.0,-0.1]", "domain.max=[0.24,0.4]",
         "fluid[0].box_max=[0.24,0.16]", "wall[0].points=[[0.0,0.0],[0.24,0.0]]",
         "boundary.wall_density=\"" + wall_density + "\""});
    Simulation sim(scene.spec);
    Particles& S = sim.state();
    const PhaseSpec& ph = scene.spec.phases[0];
    const TaitEos eos{ph.rho0, ph.c0, ph.gamma};
    for (std::size_t i = 0; i < S.size(); ++i)
        if (S.kind[i] == Kind::fluid) {
            S.vx[i] = U;
            S.p[i] += p_extra;
            S.rho[i] = eos.density(S.p[i]);
        }
    const Rates& r = sim.compute_rates();
    const Particles& P = sim.particles();
    real Fx = 0, Fy_internal_and_wall = 0, N = 0, W = 0, uncapped = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid) {
            Fx += P.m[i] * r.ax[i];
            Fy_internal_and_wall += P.m[i] * (r.ay[i] + 9.81);
            N += P.m[i] * r.wall_py[i];
            W += P.m[i] * 9.81;
            uncapped += P.m[i] * r.wall_share[i] * r.wall_vx[i];
        }
    INFO("wall density " << wall_density << ", delta = " << delta << ", p_extra = " << p_extra
                         << " Pa: traction " << Fx << " N/m, normal force " << N << " N/m, weight "
                         << W << " N/m, the friction part before the bound " << uncapped << " N/m");
    // The wall carries the plug's weight, and the raised pressure over the bed's length
    // L = 0.24 m: all of it for an mDBC wall, whose pressure rises with the fluid's; half of
    // it for a continuity wall, where only the fluid particle's p_i / rho_i^2 of the pair's
    // p_i / rho_i^2 + p_b / rho_b^2 rises. Within 2 % (measured: 0.6-0.7 % below, the
    // kernel sums' truncation at the free surface and the wall's last row).
    const real L = 0.24;
    const real share = wall_density == "extrapolated" ? 1.0 : 0.5;
    CHECK(N == Approx(W + share * p_extra * L).epsilon(0.02));
    CHECK(Fy_internal_and_wall == Approx(N).epsilon(0.01));
    // The Morris wall term alone asks for far more than Coulomb allows (the reason for the
    // bound, docs/stability.md "Wall friction"), so the bound is what acts ...
    const real mu = std::sin(delta * M_PI / 180);
    CHECK(-uncapped > 1.3 * mu * N);
    // ... and the traction opposes the slip with Coulomb's mu N, to 1 % (the consistency
    // term mu0 is 1e-5 of it; the rest is the bound's sum over particles of mu |wp_i|
    // against mu |sum wp_i|, equal on a flat bed).
    CHECK(Fx < 0);
    CHECK(-Fx == Approx(mu * N).epsilon(0.01));
}
