// Fourtakas et al. (2019) density diffusion (solver/models/density_diffusion.hpp): its
// hydrostatic part against the exact Tait hydrostatic profile (the slow, obvious answer,
// with pow()), and the term's conservation: it only moves density between particles, so
// a still tank cannot gain density from it.
#include "solver/models/density_diffusion.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace sedisph;

namespace {
constexpr real g = 9.81, rho0 = 1000, gamma_t = 7;

PhaseConstants phase(real c0) {
    const real B = c0 * c0 * rho0 / gamma_t;
    PhaseConstants ph{rho0, c0, 1 / B, 1 / gamma_t, 1e-6, {}};
    set_hydro_series(ph, gamma_t);
    return ph;
}

/// Exact hydrostatic density at depth d below the surface: p = rho g d integrated with
/// the Tait EOS, dp/dd = rho g and p = B ((rho/rho0)^gamma - 1), has the closed form
/// (rho/rho0)^(gamma-1) = 1 + (gamma-1) rho0 g d / (gamma B).
real rho_hydro(real d, const PhaseConstants& ph) {
    const real B = 1 / ph.inv_B;
    return rho0 * std::pow(1 + (gamma_t - 1) * rho0 * g * d / (gamma_t * B), 1 / (gamma_t - 1));
}

/// The pair data a loop would hand the model for i at depth di and j at depth dj
/// (y = -depth), each at density rho.
Pair pair(real di, real dj, real rho_i, real rho_j) {
    Pair q{};
    q.yi = -di;
    q.yj = -dj;
    q.dx = 0;
    q.dy = q.yi - q.yj;
    q.r2 = q.dy * q.dy;
    q.rho_i = rho_i;
    q.rho_j = rho_j;
    q.inv_rho_j = 1 / rho_j;
    q.inv_rho_sum = 1 / (rho_i + rho_j);
    q.inv_r2e = 1 / (q.r2 + 1e-8);
    q.F = -1e4; // any negative kernel factor (grad W points from j to i)
    q.m_j = 0.4;
    return q;
}
} // namespace

TEST_CASE("Fourtakas hydrostatic density difference matches the exact Tait profile",
          "[diffusion]") {
    // c0 = 10 sqrt(g H) for a 0.5 m tank (cases/hydrostatic) and 20 m/s at 1.6 m depth
    // (the Heinrich tank at its water c0 of 40 m/s is milder): depths to 1.6 m, pair
    // separations to the support 2h = 3 dx.
    for (real c0 : {22.0, 40.0}) {
        const PhaseConstants ph = phase(c0);
        const DensityDiffusionFourtakas2019 diff{0.1 * 0.03, g};
        for (real d : {0.0, 0.1, 0.5, 1.0, 1.6}) {
            for (real sep : {0.005, 0.02, 0.06}) {
                CAPTURE(c0, d, sep);
                const real di = d, dj = d + sep; // j below i
                const real exact = rho_hydro(dj, ph) - rho_hydro(di, ph);
                const Pair q = pair(di, dj, rho_hydro(di, ph), rho_hydro(dj, ph));
                const real got = diff.hydrostatic_difference(q, ph);
                // Midpoint rule on a profile whose curvature scale is c0^2/g (>= 49 m):
                // relative error ~ (sep g/c0^2)^2 < 1e-6; the series for the density
                // factor adds < 1e-7 at these depths. 1e-5 relative leaves margin.
                REQUIRE(got == Approx(exact).epsilon(1e-5));
                // So the psi of the exact profile vanishes: no diffusion at rest.
                Acc a;
                diff.apply(q, a, ph);
                const real scale = std::abs(diff.delta_h * ph.c0 * 2 * exact * (-q.F * q.r2) *
                                            q.inv_r2e * q.m_j * q.inv_rho_j);
                REQUIRE(std::abs(a.drho) <= 1e-5 * scale);
            }
        }
    }
}

TEST_CASE("Fourtakas diffusion only moves density between particles", "[diffusion]") {
    // Random pairs (depths, densities, masses): for each, i's term plus j's term
    // (gather: apply from each side; pair-once: apply_both) weighted by the volumes
    // V = m/rho must cancel, sum_i V_i Drho_i/Dt = 0, to round-off.
    const PhaseConstants ph = phase(22.0);
    const DensityDiffusionFourtakas2019 diff{0.1 * 0.03, g};
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<real> depth(0, 0.5), sep(-0.06, 0.06), drho(-15, 15),
        mass(0.3, 0.5);
    for (int k = 0; k < 1000; ++k) {
        const real di = depth(gen), dj = di + sep(gen);
        const real rho_i = rho0 + 5 + drho(gen), rho_j = rho0 + 5 + drho(gen);
        const real m_i = mass(gen), m_j = mass(gen);
        Pair q = pair(di, dj, rho_i, rho_j);
        q.m_j = m_j;
        Pair r = pair(dj, di, rho_j, rho_i); // the same pair seen from j
        r.m_j = m_i;
        Acc ai, aj;
        diff.apply(q, ai, ph);
        diff.apply(r, aj, ph);
        const real scale = std::abs(ai.drho * m_i / rho_i) + 1e-300;
        CAPTURE(k, di, dj, rho_i, rho_j);
        REQUIRE(std::abs(ai.drho * m_i / rho_i + aj.drho * m_j / rho_j) <= 1e-12 * scale);
        // The pair-once form gives each side the same terms.
        real bi = 0, bj = 0;
        diff.apply_both(q, ph, m_i, m_j, 1 / rho_i, bi, bj);
        REQUIRE(bi == Approx(ai.drho).epsilon(1e-12));
        REQUIRE(bj == Approx(aj.drho).epsilon(1e-12));
    }
}
