// Density diffusion (delta-SPH) terms added to the continuity equation. They remove
// the high-frequency pressure noise of plain weakly-compressible SPH.
//
// Molteni & Colagrossi (2009), Comput. Phys. Commun. 180:861:
//   Drho_i/Dt += delta h c0 sum_j psi_ij (r_ji . grad_i W_ij) / (r_ij^2 + eta^2) m_j / rho_j,
//   psi_ij = 2 (rho_j - rho_i).
// Fourtakas et al. (2019), Comput. Fluids 190:346: the same with the hydrostatic part of
// the density difference removed, so that a still tank is not diffused towards uniform
// density (which would make it sink):
//   psi_ij = 2 [(rho_j - rho_i) - (rho_j^H - rho_i^H)],
//   rho_j^H - rho_i^H = rho0 ((1 + rho0 g (y_i - y_j) / B)^(1/gamma) - 1).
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
};

/// Rheology of one phase, read once per particle in the velocity-gradient pass.
struct PhaseRheology {
    bool non_newtonian = false;
    HerschelBulkleyPapanastasiou hbp{};
    MohrCoulombYield yield{};
    YieldPressure yield_pressure = YieldPressure::total; // which p enters tau_y (eq. 14)
    real half_cell_weight = 0; // rho0 |g| dx/2 [Pa]: yield pressure at a wall line (eta_wall)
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

    SEDISPH_INLINE void apply(const Pair& q, Acc& a, const PhaseConstants& ph) const {
        // (1 + x)^(1/gamma) - 1 with x = rho0 g (y_i - y_j) / B ~ 1e-3: a three-term
        // series is exact to round-off there and avoids a pow() per pair.
        const real x = ph.rho0 * g * (q.yi - q.yj) * ph.inv_B;
        const real k = ph.inv_gamma;
        const real drho_h =
            ph.rho0 * k * x * (1 + 0.5 * (k - 1) * x * (1 + (k - 2) * x * (1.0 / 3)));
        const real psi = 2 * ((q.rho_j - q.rho_i) - drho_h);
        a.drho += delta_h * ph.c0 * psi * (-q.F * q.r2) * q.inv_r2e * q.m_j * q.inv_rho_j;
    }

    /// Both particles' terms of one pair (the pair-once loop). The hydrostatic part is
    /// not odd in x: j's is the same series at -x, from its even and odd parts.
    SEDISPH_INLINE void apply_both(const Pair& q, const PhaseConstants& ph, real m_i, real m_j,
                                   real inv_rho_i, real& drho_i, real& drho_j) const {
        const real x = ph.rho0 * g * (q.yi - q.yj) * ph.inv_B;
        const real k = ph.inv_gamma, x2 = x * x;
        const real even = 0.5 * k * (k - 1) * x2;
        const real odd = k * x * (1 + (k - 1) * (k - 2) * x2 * (1.0 / 6));
        const real c = delta_h * ph.c0 * 2 * (-q.F * q.r2) * q.inv_r2e;
        const real d = q.rho_j - q.rho_i;
        drho_i += c * (d - ph.rho0 * (even + odd)) * m_j * q.inv_rho_j;
        drho_j += c * (-d - ph.rho0 * (even - odd)) * m_i * inv_rho_i;
    }
};

} // namespace sedisph
