// Steady body-force-driven channel flow between plates at y = 0 and y = H: the exact
// profiles the Poiseuille cases are checked against.
//   Newtonian:  u(y) = F / (2 nu) y (H - y)
//   Any generalised-Newtonian law with shear stress tau(gd) increasing in gd: the
//   momentum balance gives tau = G s exactly (G = rho F, s = |y - H/2|), so
//   gd(s) = tau^-1(G s) and u(s) = integral_s^b gd ds' (b = H/2, no slip at the walls).
//   For HBP, tau(gd) = min(eta(gd), eta_max) gd with the solver's own eta(): the exact
//   solution of the regularised law the solver integrates, which isolates the SPH error.
#pragma once

#include "solver/models/rheology.hpp"

#include <cmath>

namespace sedisph::test {

inline real newtonian_poiseuille(real y, real H, real F, real nu) {
    return F / (2 * nu) * y * (H - y);
}

/// Ideal Bingham plug flow: plastic viscosity mu, yield stress tau_y, G = rho F.
inline real bingham_poiseuille(real y, real H, real G, real mu, real tau_y) {
    const real b = 0.5 * H, s = std::abs(y - b), yp = std::min(tau_y / G, b);
    const real ss = std::max(s, yp);
    return G / (2 * mu) * (b * b - ss * ss) - tau_y / mu * (b - ss);
}

/// The exact profile of the regularised HBP law (by bisection and the trapezoid rule).
inline real hbp_poiseuille(real y, real H, real G, const HerschelBulkleyPapanastasiou& law,
                           real tau_y) {
    const real b = 0.5 * H, s0 = std::abs(y - b);
    auto gd_of = [&](real tau) {
        real lo = 0, hi = 1;
        while (law.eta(hi, tau_y) * hi < tau)
            hi *= 2;
        for (int it = 0; it < 200; ++it) {
            const real mid = 0.5 * (lo + hi);
            (law.eta(mid, tau_y) * mid < tau ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const int n = 2000;
    real u = 0, prev = gd_of(G * b);
    for (int k = 1; k <= n; ++k) {
        const real s = b - (b - s0) * k / n;
        const real g = gd_of(G * s);
        u += 0.5 * (prev + g) * (b - s0) / n;
        prev = g;
    }
    return u;
}

} // namespace sedisph::test
