// The scene as the solver sees it: plain C++ values in SI units, every default already
// filled in and every contradiction already rejected by the reader (io/scene_reader).
// No file format appears here; io/ turns TOML into this and back.
#pragma once

#include "types.hpp"

#include <limits>
#include <string>
#include <vector>

namespace sedisph {

enum class KernelKind { cubic_spline, wendland_c2 };
enum class ContinuityForm { density, volume };
enum class DensityDiffusionKind { none, molteni_colagrossi2009, fourtakas2019 };
enum class ViscosityKind { none, artificial, laminar, laminar_sps };
enum class BoundaryKind { repulsive, dynamic };
/// Density of dynamic wall particles: integrated by the continuity equation (DBC), or
/// extrapolated from the fluid at a ghost node each evaluation (mDBC, English et al. 2022).
enum class WallDensity { continuity, extrapolated };
enum class WallContinuity { particle, wall_line };
enum class MotionKind { linear, sinusoidal };
enum class RheologyKind { newtonian, hbp };
enum class YieldPressure { total, overburden, effective };
enum class FrictionLaw { mohr_coulomb, mu_i, nonlocal };
enum class ViscosityAverage { harmonic, arithmetic };
/// How a non-Newtonian phase's stress enters the momentum equation: `morris`, the
/// method's laminar term with the pair viscosity (method.md §2 eq. 4 term 3, §4 eq. 16),
/// or `stress`, the SPH divergence of each particle's own deviatoric stress
/// tau = eta (gammadot - (div u) I) (the form of eq. 4's term 4; DualSPHysics' non-Newtonian
/// "tensor" formulation).
enum class RheologyForm { morris, stress };
/// Pressure term of the momentum equation. symmetric: -sum m_j (P_i/rho_i^2 + P_j/rho_j^2)
/// grad W (method eq. 4, 7); volume: -(1/rho_i) sum (m_j/rho_j) (P_i + P_j) grad W
/// (Colagrossi & Landrini 2003), consistent across a density jump.
enum class PressureGradient { symmetric, volume };

struct PhaseSpec {
    std::string name;
    real rho0 = 1000;       // reference density [kg/m^3]
    real c0 = 0;            // speed of sound [m/s]
    real nu = real(1.0e-6); // kinematic viscosity of the laminar term [m^2/s]
    real gamma = 7;         // Tait exponent

    // Rheology (solver/models/rheology.hpp). Newtonian phases use nu only.
    RheologyKind rheology = RheologyKind::newtonian;
    real mu0 = 0;            // HBP consistency [Pa s^n]
    real n = 1;              // HBP flow index [-]
    real m = 100;            // HBP regularisation [s]
    real friction_angle = 0; // Mohr-Coulomb friction angle phi [degrees]
    // Bed friction angle delta [degrees]: the phi of the wall pairs (a grain layer on a
    // smooth plate slips at delta < phi); < 0: friction_angle.
    real bed_friction_angle = -1;
    real cohesion = 0;  // Mohr-Coulomb cohesion [Pa]
    real eta_max = 1e3; // viscosity cap [Pa s]
    YieldPressure yield_pressure = YieldPressure::total;
    // friction_law = "mu_i" (models/rheology.hpp MuIFriction): mu(I) in place of sin(phi)
    FrictionLaw friction_law = FrictionLaw::mohr_coulomb;
    real mu_s = real(0.38), mu_2 = real(0.64), i0 = real(0.279); // [-]
    real grain_diameter = 0;                                     // d [m]
    real grain_density = 0;                                      // rho_s [kg/m^3]; 0: rho0
    // friction_law = "nonlocal" (models/rheology.hpp NonlocalFluidity): the mu(I) keys above
    // are its local law, and A its nonlocal amplitude [-].
    real nonlocal_amplitude = real(0.48);

    bool rate_dependent() const {
        return friction_law == FrictionLaw::mu_i || friction_law == FrictionLaw::nonlocal;
    }

    bool non_newtonian() const { return rheology != RheologyKind::newtonian; }
};

/// A region filled with particles of one phase on a square lattice of spacing dx.
struct FluidRegion {
    std::vector<Vec2> polygon; // closed, anticlockwise or clockwise; a box is 4 corners
    std::string phase;
    int phase_index = 0;
    std::string label; // where it came from, for messages ("fluid[0]")
};

/// A wall: a polyline of boundary particles. The fluid side is on the left of the
/// direction of travel (anticlockwise around a tank), unless flip_normal.
struct WallSpec {
    std::vector<Vec2> points;
    bool flip_normal = false;
    bool free_slip = false; // no viscous stress from this wall (e.g. a smooth lifted gate)
    std::string motion;     // empty: fixed
    int motion_index = -1;
    std::string label;
};

/// Prescribed motion of a wall. linear: velocity v between start and end, at rest
/// otherwise. sinusoidal: displacement amplitude * sin(2 pi (t - start) / period)
/// between start and end.
struct MotionSpec {
    std::string name;
    MotionKind kind = MotionKind::linear;
    Vec2 velocity{};  // linear [m/s]
    Vec2 amplitude{}; // sinusoidal [m]
    real period = 1;  // sinusoidal [s]
    real start = 0;
    real end = std::numeric_limits<real>::infinity();
};

struct SceneSpec {
    std::string name = "scene";
    std::string description;

    // [domain]: particles leaving this box are removed (and counted); with periodic_x the
    // x extent is the period and particles leaving one side enter the other.
    Vec2 domain_min{}, domain_max{};
    bool periodic_x = false;

    // [discretisation]
    real dx = 0;
    real h_over_dx = 1.5;
    KernelKind kernel = KernelKind::wendland_c2;

    // [time]
    real end_time = 0;
    real output_interval = 0;
    real cfl = real(0.2);
    real dt_min = real(1e-9); // a step below this is a fault
    real log_interval = 0;    // 0: log every output interval

    // [limits]: a fluid particle with rho/rho0 outside [min, max] at a check is a fault.
    real min_density_ratio = 0.5, max_density_ratio = 1.5;

    // [physics]
    Vec2 gravity{0, -real(9.81)};
    ContinuityForm continuity = ContinuityForm::density;
    DensityDiffusionKind density_diffusion = DensityDiffusionKind::fourtakas2019;
    real delta = real(0.1); // density diffusion coefficient
    ViscosityKind viscosity = ViscosityKind::artificial;
    real alpha = real(0.01); // artificial viscosity
    ViscosityAverage viscosity_average = ViscosityAverage::harmonic;
    RheologyForm rheology_form = RheologyForm::morris;
    real sps_cs = real(0.12);
    real sps_ci = real(0.0066);
    // Two-phase terms (method.md §3-4), used only when the fluid regions hold two or more
    // phases (multiphase()).
    PressureGradient pressure_gradient = PressureGradient::symmetric; // reader: volume if 2 phases
    real interface_k = real(0.05); // Grenier et al. (2009) K of R_ij (eq. 8) [-]
    // Each pair evaluated once, j given its share (solver/rates.hpp; not across a
    // periodic boundary); false: the gather loop, each pair twice. Not a scene key: the
    // two agree to round-off, and the gather stays for the tests and benchmarks that
    // compare them.
    bool pair_once = true;

    // [boundary]
    BoundaryKind boundary = BoundaryKind::dynamic;
    real wall_spacing = 0; // spacing of wall particles along a wall; 0: default for the type
    int wall_layers = 0;   // dynamic walls: layers of particles; 0: enough to cover 2h
    WallDensity wall_density = WallDensity::continuity; // dynamic walls only
    // mDBC walls: the fluid's continuity term with a wall particle takes the normal relative
    // velocity as vanishing at the wall line (wall_line, no penetration) or at the wall
    // particle (particle, the earlier formulation: docs/stability.md).
    WallContinuity wall_continuity = WallContinuity::wall_line;
    real still_water_level = std::numeric_limits<real>::quiet_NaN(); // repulsive: auto if NaN
    real repulsive_k = 20; // velocity factor of eps(u_perp), SPHysics guide value
    // Repulsive walls: scale the force with the wall particle's depth, eps(z) (SPHysics,
    // method §5), or not (eps(z) = 1: a force field without curl along a straight wall).
    bool repulsive_depth_factor = true;

    std::vector<PhaseSpec> phases;
    std::vector<FluidRegion> fluids;
    std::vector<WallSpec> walls;
    std::vector<MotionSpec> motions;

    // [output]
    std::vector<std::string> fields; // names of the point arrays written in each frame
    bool compress = true;

    real h() const { return h_over_dx * dx; }
    /// mDBC walls: dynamic wall particles whose density and pressure are extrapolated from
    /// the fluid (English et al. 2022), not integrated by their own continuity equation.
    bool mdbc() const {
        return boundary == BoundaryKind::dynamic && wall_density == WallDensity::extrapolated;
    }
    /// mDBC walls whose continuity term with the fluid puts the zero normal velocity at the
    /// wall line (solver/rates.hpp, `wall_normal_continuity`).
    bool wall_line_continuity() const {
        return mdbc() && wall_continuity == WallContinuity::wall_line;
    }
    /// Two or more phases fill the fluid regions: the two-phase loop (interface term,
    /// mixture viscosity, concentration) runs. A single-phase scene never pays for it.
    bool multiphase() const {
        for (const FluidRegion& f : fluids)
            if (f.phase_index != fluids.front().phase_index)
                return true;
        return false;
    }
    /// The carrier fluid of a two-phase scene: the lightest phase in a fluid region
    /// (ties: the first). Every other phase counts as solid in the concentration C
    /// (method eq. 18) and as sediment in the mixture viscosity (eq. 17).
    int carrier_phase() const {
        int c = fluids.empty() ? 0 : fluids.front().phase_index;
        for (const FluidRegion& f : fluids)
            if (phases[static_cast<std::size_t>(f.phase_index)].rho0 <
                phases[static_cast<std::size_t>(c)].rho0)
                c = f.phase_index;
        return c;
    }
    bool non_newtonian() const {
        for (const PhaseSpec& p : phases)
            if (p.non_newtonian())
                return true;
        return false;
    }
    /// A phase with the nonlocal fluidity law: the particles carry a fluidity g.
    bool nonlocal() const {
        for (const PhaseSpec& p : phases)
            if (p.non_newtonian() && p.friction_law == FrictionLaw::nonlocal)
                return true;
        return false;
    }
};

} // namespace sedisph
