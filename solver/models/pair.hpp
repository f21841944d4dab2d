// What a pair model sees of one interacting pair (i, j): the data the generic
// neighbour loop has already loaded or computed. Every pair model (viscosity, density
// diffusion, boundary force) is a small struct with an `apply(const Pair&, Acc&)`
// member; models a scene does not declare are empty stand-ins whose apply() is empty,
// so the compiled loop contains no trace of them.
#pragma once

#include "../types.hpp"

namespace sedisph {

struct Pair {
    real dx, dy;       // r_ij = r_i - r_j [m]
    real r2;           // |r_ij|^2 [m^2]
    real F;            // grad_i W_ij = F r_ij  [1/m^4]
    real dvx, dvy;     // v_ij = v_i - v_j [m/s]
    real m_j;          // [kg]
    real rho_i, rho_j; // [kg/m^3]
    real c_i, c_j;     // reference sound speeds of the two phases [m/s]
    real nu_ij;        // pair kinematic viscosity [m^2/s] (laminar term)
    real yi, yj;       // heights (for hydrostatic corrections) [m]
    // Reciprocals shared by the models: a division costs ~5x a multiplication and the
    // pair loop is bound by them (docs/performance.md), so each pair divides once.
    real inv_r2e;     // 1 / (r2 + eta2) [1/m^2]
    real inv_rho_j;   // 1 / rho_j [m^3/kg]
    real inv_rho_sum; // 1 / (rho_i + rho_j) [m^3/kg]
};

/// Per-particle sums the pair models add to.
struct Acc {
    real ax = 0, ay = 0; // Dv_i/Dt [m/s^2]
    real drho = 0;       // Drho_i/Dt [kg/m^3/s]
};

} // namespace sedisph
