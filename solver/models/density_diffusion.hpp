// Density diffusion (delta-SPH) terms added to the continuity equation. They remove
// the high-frequency pressure noise of plain weakly-compressible SPH.
//
// Molteni & Colagrossi (2009), Comput. Phys. Commun. 180:861:
//   Drho_i/Dt += delta h c0 sum_j psi_ij (r_ji . grad_i W_ij) / (r_ij^2 + eta^2) m_j / rho_j,
//   psi_ij = 2 (rho_j - rho_i).
// Fourtakas et al. (2019), Comput. Fluids 190:346: the same with the hydrostatic part of
// the density difference removed, so that a still tank is not diffused towards uniform
// density (which would make it sink):
//   psi_ij = 2 [(rho_j - rho_i) - (rho_j^H - rho_i^H)].
// The hydrostatic difference is taken at the pair's midpoint, from dp/dy = -rho g and the
// Tait EOS (drho/dp = 1/c^2, c^2 = c0^2 (rho/rho0)^(gamma-1)):
//   rho_j^H - rho_i^H = g (y_i - y_j) (rho0/c0^2) (rho0/rho_m)^(gamma-2),
//   rho_m = (rho_i + rho_j)/2,
// exact to O(|y_i - y_j|^3) at any depth and odd in (i, j), so the term only moves density
// between particles (sum_i V_i Drho_i/Dt = 0). The paper's expression,
// rho0 ((1 + rho0 g (y_i - y_j)/B)^(1/gamma) - 1), is the difference below a particle at
// density rho0 (exact at the free surface only), and its even part,
// rho0 (1/gamma)(1/gamma - 1) x^2/2 with x = rho0 g (y_i - y_j)/B, is added by both
// particles of a pair: a net density source that made a still tank's pressure creep up
// linearly in time (+1.7 % in 27 s at c0 = 10 sqrt(g H); docs/stability.md).
// delta [-] = 0.1 (DualSPHysics' default). Applied between fluid particles of the same
// phase only: across walls there is no meaningful density field, and across a phase
// interface it would smear the density jump (DualSPHysics-NNewtonian does the same).
#pragma once

#include "../scene.hpp"
#include "pair.hpp"
#include "rheology.hpp"

namespace sedisph {

/// Constants of one phase that pair models need.
/// Kept small: the pair loop reads it for every neighbour (the rheology parameters,
/// needed once per particle, live apart in PhaseRheology).
struct PhaseConstants {
    real rho0, c0, inv_B, inv_gamma, nu;
    // rho0/c0^2 [kg s^2/m^5] times the Taylor coefficients of (1 + u)^(gamma - 2) about
    // u = 0: the Fourtakas hydrostatic density difference (DensityDiffusionFourtakas2019).
    real hydro[4];
};

/// PhaseConstants::hydro for a phase: rho0/c0^2 {1, a, a (a-1)/2, a (a-1)(a-2)/6}, a = gamma - 2.
inline void set_hydro_series(PhaseConstants& ph, real gamma) {
    const real a = gamma - 2, k = ph.rho0 / (ph.c0 * ph.c0);
    ph.hydro[0] = k;
    ph.hydro[1] = k * a;
    ph.hydro[2] = k * a * (a - 1) / 2;
    ph.hydro[3] = k * a * (a - 1) * (a - 2) / 6;
}

/// Rheology of one phase, read once per particle in the velocity-gradient pass.
struct PhaseRheology {
    bool non_newtonian = false;
    HerschelBulkleyPapanastasiou hbp{};
    MohrCoulombYield yield{};
    MohrCoulombYield yield_wall{}; // at a wall line: phi -> the bed friction angle delta
    YieldPressure yield_pressure = YieldPressure::total; // which p enters tau_y (eq. 14)
    real half_cell_weight = 0; // rho0 |g| dx/2 [Pa]: yield pressure at a wall line (eta_wall)
    bool nonlocal = false;     // friction_law = "nonlocal": eta = p / g (models/rheology.hpp)
    NonlocalFluidity ngf{};
};

struct NoDensityDiffusion {
    static constexpr bool active = false;
    SEDISPH_INLINE void apply(const Pair&, Acc&, const PhaseConstants&) const {}
    SEDISPH_INLINE void apply_both(const Pair&, const PhaseConstants&, real, real, real, real&,
                                   real&) const {}
};

struct DensityDiffusionMolteni2009 {
    static constexpr bool active = true;
    real delta_h; // delta * h [m]

    SEDISPH_INLINE void apply(const Pair& q, Acc& a, const PhaseConstants& ph) const {
        const real psi = 2 * (q.rho_j - q.rho_i);
        // r_ji . grad_i W_ij = -F r^2 (>= 0)
        a.drho += delta_h * ph.c0 * psi * (-q.F * q.r2) * q.inv_r2e * q.m_j * q.inv_rho_j;
    }

    /// Both particles' terms of one pair (the pair-once loop): psi_ji = -psi_ij.
    SEDISPH_INLINE void apply_both(const Pair& q, const PhaseConstants& ph, real m_i, real m_j,
                                   real inv_rho_i, real& drho_i, real& drho_j) const {
        const real c = delta_h * ph.c0 * 2 * (q.rho_j - q.rho_i) * (-q.F * q.r2) * q.inv_r2e;
        drho_i += c * m_j * q.inv_rho_j;
        drho_j -= c * m_i * inv_rho_i;
    }
};

struct DensityDiffusionFourtakas2019 {
    static constexpr bool active = true;
    real delta_h;
    real g; // |gravity| [m/s^2], acting along -y

    /// rho_j^H - rho_i^H at the pair's midpoint (header). (rho0/rho_m)^(gamma-2) is its
    /// Taylor series to u^3 in u = rho0/rho_m - 1 (|u| < 0.05 in weakly compressible flow:
    /// error below 4e-5 relative), from the pair's 1/(rho_i + rho_j): no pow(), no division.
    SEDISPH_INLINE real hydrostatic_difference(const Pair& q, const PhaseConstants& ph) const {
        const real u = 2 * ph.rho0 * q.inv_rho_sum - 1;
        const real* c = ph.hydro;
        return g * (q.yi - q.yj) * (c[0] + u * (c[1] + u * (c[2] + u * c[3])));
    }

    SEDISPH_INLINE void apply(const Pair& q, Acc& a, const PhaseConstants& ph) const {
        const real psi = 2 * ((q.rho_j - q.rho_i) - hydrostatic_difference(q, ph));
        a.drho += delta_h * ph.c0 * psi * (-q.F * q.r2) * q.inv_r2e * q.m_j * q.inv_rho_j;
    }

    /// Both particles' terms of one pair (the pair-once loop): psi_ji = -psi_ij.
    SEDISPH_INLINE void apply_both(const Pair& q, const PhaseConstants& ph, real m_i, real m_j,
                                   real inv_rho_i, real& drho_i, real& drho_j) const {
        const real c = delta_h * ph.c0 * 2 * ((q.rho_j - q.rho_i) - hydrostatic_difference(q, ph)) *
                       (-q.F * q.r2) * q.inv_r2e;
        drho_i += c * m_j * q.inv_rho_j;
        drho_j -= c * m_i * inv_rho_i;
    }
};

} // namespace sedisph
