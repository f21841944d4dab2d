// SPH operators of the solver's rates loop on a lattice, against exact derivatives.
#include "scene_helpers.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

using namespace sedisph;

namespace {
/// Particles at least `margin` from every edge of the box [0, L]^2 have full kernels.
bool interior(real x, real y, real L, real margin) {
    return x > margin && x < L - margin && y > margin && y < L - margin;
}
} // namespace

TEST_CASE("pressure gradient of a linear field", "[operators]") {
    // p = Gx x + Gy y at constant density: Dv/Dt = -grad p / rho exactly in the continuum.
    // The symmetric SPH form reduces on a uniform lattice to (1/rho) sum_j V (p_j - p_i)
    // grad W, whose error is the lattice quadrature error of sum V F r (x) r = -I
    // (measured: ~1e-3 relative at h/dx = 1.3; 1 % is the bound asserted).
    auto kernel = GENERATE(KernelKind::wendland_c2, KernelKind::cubic_spline);
    const real L = 0.2, dx = 0.005;
    Simulation sim(test::box_scene(L, L, dx, kernel));
    Particles& P = sim.state();
    const real Gx = 3000, Gy = -9810, rho0 = 1000;
    for (std::size_t i = 0; i < P.size(); ++i) {
        P.rho[i] = rho0;
        P.p[i] = Gx * P.x[i] + Gy * P.y[i];
        P.m[i] = rho0 * dx * dx;
    }
    const Rates& r = sim.compute_rates();
    std::size_t checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (!interior(P.x[i], P.y[i], L, 3 * dx))
            continue;
        ++checked;
        REQUIRE(r.ax[i] == Approx(-Gx / rho0).epsilon(0.01));
        REQUIRE(r.ay[i] == Approx(-Gy / rho0).epsilon(0.01));
        // Still fluid: no density change.
        REQUIRE(r.drho[i] == Approx(0).margin(1e-9));
    }
    CHECK(checked > 500);
}

TEST_CASE("Morris viscous term: Laplacian of a quadratic velocity field", "[operators]") {
    // v = (y^2, x^2)  =>  nu lap v = (2 nu, 2 nu). Morris' form is a second-order-consistent
    // Laplacian on a uniform lattice; its lattice error at h/dx = 1.3 is a few per cent
    // (5 % asserted), and it converges as h/dx grows (checked at 2.0, 2 %).
    auto kernel = GENERATE(KernelKind::wendland_c2, KernelKind::cubic_spline);
    for (real h_over_dx : {1.3, 2.0}) {
        const real L = 0.2, dx = 0.004, nu = 1e-3, rho0 = 1000;
        SceneSpec s = test::box_scene(L, L, dx, kernel, h_over_dx);
        s.viscosity = ViscosityKind::laminar;
        s.phases[0].nu = nu;
        Simulation sim(s);
        Particles& P = sim.state();
        for (std::size_t i = 0; i < P.size(); ++i) {
            P.rho[i] = rho0;
            P.p[i] = 0;
            P.m[i] = rho0 * dx * dx;
            P.vx[i] = P.y[i] * P.y[i];
            P.vy[i] = P.x[i] * P.x[i];
        }
        const Rates& r = sim.compute_rates();
        const real tol = h_over_dx < 1.5 ? 0.05 : 0.02;
        std::size_t checked = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (!interior(P.x[i], P.y[i], L, 2.2 * h_over_dx * dx))
                continue;
            ++checked;
            REQUIRE(r.ax[i] == Approx(2 * nu).epsilon(tol));
            REQUIRE(r.ay[i] == Approx(2 * nu).epsilon(tol));
        }
        CHECK(checked > 300);
    }
}

TEST_CASE("continuity: a uniform expansion lowers density at rate rho div v", "[operators]") {
    // v = e (x, y): div v = 2e, Drho/Dt = -rho div v = -2 e rho for interior particles.
    const real L = 0.2, dx = 0.005, e = 0.5, rho0 = 1000;
    for (auto form : {ContinuityForm::density, ContinuityForm::volume}) {
        SceneSpec s = test::box_scene(L, L, dx, KernelKind::wendland_c2);
        s.continuity = form;
        Simulation sim(s);
        Particles& P = sim.state();
        for (std::size_t i = 0; i < P.size(); ++i) {
            P.vx[i] = e * P.x[i];
            P.vy[i] = e * P.y[i];
        }
        const Rates& r = sim.compute_rates();
        for (std::size_t i = 0; i < P.size(); ++i)
            if (interior(P.x[i], P.y[i], L, 3 * dx))
                REQUIRE(r.drho[i] == Approx(-2 * e * rho0).epsilon(0.01));
    }
}
