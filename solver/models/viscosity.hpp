// Viscous terms of the momentum equation (method.md §2, eq. 4).
//
// ViscosityMorris1997 is the documented prototype of a pair model: copy it for a new one.
#pragma once

#include "pair.hpp"

namespace sedisph {

/// Inviscid: the empty stand-in.
struct NoViscosity {
    static constexpr const char* name = "none";
    SEDISPH_INLINE void apply(const Pair&, Acc&) const {}
};

/// Monaghan (1992) artificial viscosity:
///   Dv_i/Dt += - sum_j m_j Pi_ij grad_i W_ij,
///   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij   if v_ij . r_ij < 0, else 0,
///   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2.
/// alpha [-] typically 0.01-0.1 (DualSPHysics dam breaks use 0.01-0.02). No units
/// beyond those of the velocity; a numerical, not a physical, viscosity: its effective
/// kinematic viscosity is about alpha h c0 / 8 in 2D.
/// Reference: Monaghan, Annu. Rev. Astron. Astrophys. 30 (1992) 543.
struct ArtificialViscosityMonaghan1992 {
    static constexpr const char* name = "artificial";
    real alpha, h;

    SEDISPH_INLINE void apply(const Pair& q, Acc& a) const {
        const real vr = q.dvx * q.dx + q.dvy * q.dy;
        if (vr >= 0)
            return;
        const real mu = h * vr * q.inv_r2e;
        // -alpha cbar mu / rhobar with cbar, rhobar the pair means
        const real pi_ij = -alpha * (q.c_i + q.c_j) * mu * q.inv_rho_sum;
        const real s = -q.m_j * pi_ij * q.F;
        a.ax += s * q.dx;
        a.ay += s * q.dy;
    }
};

/// Morris, Fox & Zhu (1997) laminar viscosity, method.md eq. 4 term 3:
///   Dv_i/Dt += sum_j m_j 4 nu_ij (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r_ij^2 + eta^2)) v_ij
/// with nu_ij the pair kinematic viscosity [m^2/s]: the arithmetic mean of the two
/// phases' nu for Newtonian phases (one value within a phase), or eta_ij / rhobar_ij
/// from the effective viscosities of models/rheology.hpp (harmonic or arithmetic mean).
/// Valid for any nu; the viscous time-step limit dt_nu = 0.125 h^2 / nu_max applies.
/// Reference: Morris, Fox & Zhu, J. Comput. Phys. 136 (1997) 214.
struct ViscosityMorris1997 {
    static constexpr const char* name = "laminar";

    SEDISPH_INLINE void apply(const Pair& q, Acc& a) const {
        // r_ij . grad_i W_ij = F r^2
        const real s = q.m_j * 4 * q.nu_ij * q.F * q.r2 * q.inv_rho_sum * q.inv_r2e;
        a.ax += s * q.dvx;
        a.ay += s * q.dvy;
    }
};

} // namespace sedisph
