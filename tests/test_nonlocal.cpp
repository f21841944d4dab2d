// The nonlocal fluidity law (solver/models/rheology.hpp NonlocalFluidity): its local limit,
// and the SPH Laplacian of the fluidity in the velocity-gradient pass against the exact
// Laplacian on a lattice and against an O(N^2) sum over every pair on a real, moving state.
#include "io/scene_reader.hpp"
#include "scene_helpers.hpp"
#include "solver/kernels.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

using namespace sedisph;
namespace fs = std::filesystem;

TEST_CASE("nonlocal fluidity: the local limit is mu(I) and the cap holds at g = 0",
          "[rheology][nonlocal]") {
    const MuIFriction mi{real(0.404), real(0.664), real(0.279), real(1.15e-3), 2500};
    const real A = real(0.48), d = mi.d;
    const NonlocalFluidity ngf{A * A * d * d, 1 / d, 1 / mi.rho_s};
    const real eta_max = 1000;
    for (real p : {real(10), real(300), real(800)})
        for (real gd : {real(0.5), real(5), real(50)}) {
            CAPTURE(p, gd);
            const real mu = mi.mu(mi.inertial_number(gd, p));
            const real g_loc = gd / mu; // the steady homogeneous fluidity
            const real it0 = ngf.inv_t0(p);
            REQUIRE(it0 == Approx(std::sqrt(p / 2500) / d));
            // At g_loc with no Laplacian the rate vanishes; above it g decays, below it grows.
            REQUIRE(ngf.rate(g_loc, 0, gd, mu, it0) == Approx(0).margin(1e-9 * gd * it0));
            REQUIRE(ngf.rate(2 * g_loc, 0, gd, mu, it0) < 0);
            REQUIRE(ngf.rate(g_loc / 2, 0, gd, mu, it0) > 0);
            // eta = p / g_loc is the local mu(I) law's tau / |gd| (where below the cap).
            const real eta = NonlocalFluidity::eta_yield(p, g_loc, eta_max);
            if (mu * p / gd < eta_max)
                REQUIRE(eta == Approx(mu * p / gd).epsilon(1e-12));
            else
                REQUIRE(eta == eta_max);
        }
    REQUIRE(NonlocalFluidity::eta_yield(500, 0, eta_max) == eta_max); // at rest: the cap
    REQUIRE(NonlocalFluidity::eta_yield(0, 0, eta_max) == eta_max);
    REQUIRE(NonlocalFluidity::eta_yield(0, 3, eta_max) == 0); // free surface: no stress
    REQUIRE(NonlocalFluidity::eta_yield(-5, 3, eta_max) == 0);
    REQUIRE(ngf.inv_t0(0) == 0); // g frozen where there is no pressure
}

namespace {
SceneSpec nonlocal_box(real L, real dx, KernelKind kernel) {
    SceneSpec s = test::box_scene(L, L, dx, kernel);
    PhaseSpec& ph = s.phases[0];
    ph.name = "beads";
    ph.rho0 = 2500;
    ph.c0 = 8;
    ph.rheology = RheologyKind::hbp;
    ph.mu0 = real(0.15);
    ph.n = real(0.25);
    ph.m = 50;
    ph.friction_law = FrictionLaw::nonlocal;
    ph.mu_s = real(0.404);
    ph.mu_2 = real(0.664);
    ph.grain_diameter = real(1.15e-3);
    ph.grain_density = 2500;
    s.fluids[0].phase = "beads";
    s.viscosity = ViscosityKind::laminar;
    return s;
}
} // namespace

TEST_CASE("nonlocal fluidity: SPH Laplacian of a quadratic field on a lattice",
          "[operators][nonlocal]") {
    // g = G (x^2 + 2 y^2): lap g = 6 G. At rest (|gd| = 0, mu_loc = mu_s) and uniform
    // pressure p0, dg/dt = (1/t0) (A^2 d^2 lap g - mu_s g), so the Laplacian the pass used is
    // (dg/dt t0 + mu_s g) / (A d)^2. Morris's form on a uniform lattice: the error is the
    // lattice quadrature error of sum V F r_a r_b = -delta_ab (the pressure-gradient test's,
    // ~1e-3); 1 % is the bound asserted.
    auto kernel = GENERATE(KernelKind::wendland_c2, KernelKind::cubic_spline);
    const real L = real(0.04), dx = real(5e-4), G = 1e5, p0 = 400;
    Simulation sim(nonlocal_box(L, dx, kernel));
    Particles& P = sim.state();
    REQUIRE(P.fluidity.size() == P.size());
    const PhaseSpec& ph = sim.scene().phases[0];
    const real rho = ph.rho0 * std::pow(1 + p0 / (ph.rho0 * ph.c0 * ph.c0 / 7), 1 / real(7));
    for (std::size_t i = 0; i < P.size(); ++i) {
        P.rho[i] = rho;
        P.p[i] = p0; // the EOS's of rho (yield_pressure = "total": the pass reads p)
        P.m[i] = rho * dx * dx;
        P.fluidity[i] = G * (P.x[i] * P.x[i] + 2 * P.y[i] * P.y[i]);
    }
    const Rates& r = sim.compute_rates();
    const real a2d2 = std::pow(real(0.48) * ph.grain_diameter, 2);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        const real m = 3 * dx;
        if (!(P.x[i] > m && P.x[i] < L - m && P.y[i] > m && P.y[i] < L - m))
            continue;
        ++checked;
        const real it0 = std::sqrt(P.p[i] / ph.grain_density) / ph.grain_diameter;
        REQUIRE(r.strain_rate[i] == 0);
        const real lap = (r.dg[i] / it0 + ph.mu_s * P.fluidity[i]) / a2d2;
        REQUIRE(lap == Approx(6 * G).epsilon(0.01));
    }
    REQUIRE(checked > 1000);
}

TEST_CASE("nonlocal fluidity: the pass against a sum over every pair, walls and gate included",
          "[operators][nonlocal]") {
    // The l0/20 collapse with the nonlocal law, 0.02 s after the gate starts to lift, its
    // fluidity stirred. For each bead particle, the rate and stability rate of the pass
    // against the model's formulas with the Laplacian summed over all N particles: beads,
    // no-slip walls with g = 0, and no term from the free-slip gate.
    const io::LoadedScene scene = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "cases/granular_collapse_lajeunesse/scene_nonlocal.toml")
            .string(),
        {"discretisation.dx=0.00265", "time.end=0.02", "time.output_interval=0.02"});
    Simulation sim(scene.spec);
    while (sim.time() < real(0.02) - 1e-12)
        sim.step(real(0.02) - sim.time());
    Particles& P = sim.state();
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<real> u(0, 20);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid)
            P.fluidity[i] = u(gen);
    const Rates& r = sim.compute_rates();
    const PhaseSpec& ph = sim.scene().phases[0];
    const MuIFriction mi{ph.mu_s, ph.mu_2, ph.i0, ph.grain_diameter, ph.grain_density};
    const real a2d2 = std::pow(ph.nonlocal_amplitude * ph.grain_diameter, 2);
    const WendlandC2 kernel(sim.scene().h());
    const real support = 2 * sim.scene().h();
    std::size_t checked = 0, with_wall = 0, with_gate = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid)
            continue;
        real lap = 0, stiff = 0;
        bool wall = false, gate = false;
        for (std::size_t j = 0; j < P.size(); ++j) {
            const real rx = P.x[i] - P.x[j], ry = P.y[i] - P.y[j];
            const real rr = std::hypot(rx, ry);
            if (j == i || rr >= support)
                continue;
            real gj = 0;
            if (P.kind[j] == Kind::wall) {
                if (P.walls.free_slip[P.wall_index(j)]) {
                    gate = true;
                    continue;
                }
                wall = true;
            } else {
                gj = P.fluidity[j];
            }
            const real V = P.m[j] / P.rho[j], F = kernel.grad_factor(rr);
            lap += 2 * V * (P.fluidity[i] - gj) * F;
            stiff += 2 * V * std::abs(F);
        }
        const real p = std::max<real>(r.overburden[i], 0);
        const real gd = r.strain_rate[i];
        const real it0 = std::sqrt(p / ph.grain_density) / ph.grain_diameter;
        const real mu = p > 0 ? mi.mu(mi.inertial_number(gd, p)) : mi.mu_2;
        const real expect = it0 * (a2d2 * lap + gd - mu * P.fluidity[i]);
        CAPTURE(i, P.x[i], P.y[i], lap, gd, p);
        const real scale = it0 * (a2d2 * stiff * 20 + gd + mu * 20);
        REQUIRE(r.dg[i] == Approx(expect).margin(1e-10 * scale));
        REQUIRE(r.dg_stiffness[i] == Approx(it0 * (ph.mu_2 + a2d2 * stiff)).epsilon(1e-10));
        ++checked;
        with_wall += wall;
        with_gate += gate;
    }
    CHECK(checked == 240);
    CHECK(with_wall > 20); // the bed and back-wall rows
    CHECK(with_gate > 5);  // the column next to the gate
}
