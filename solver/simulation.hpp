// The time loop of the weakly-compressible SPH solver: symplectic integration with a
// variable step (method.md §7), over one particle set and one cell grid.
//
// The physics of a step is one compiled "rates" function, chosen once per run by
// make_rates_function() in registry.cpp from the scene's kernel, viscosity, density
// diffusion, boundary and continuity choices; nothing the scene does not declare is in it.
#pragma once

#include "builder.hpp"
#include "cell_grid.hpp"
#include "models/density_diffusion.hpp"
#include "particles.hpp"
#include "scene.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sedisph {

/// Which limit set the last time step (method.md §7).
enum class DtLimit { force, acoustic, viscous, output, fluidity };
const char* to_string(DtLimit l);

/// A fault that ends a run: what, where, which particle.
struct SimulationFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A view of one state (level n or n+1/2) for the rates function.
struct StateView {
    const real *x, *y, *vx, *vy, *rho, *p;
    const real* g = nullptr; // fluidity (nonlocal scenes only)
};

/// Everything the rates function reads besides the state.
struct RateContext {
    const Particles* P = nullptr; // mass, kind, phase, wall normals
    const CellGrid* grid = nullptr;
    const SceneSpec* scene = nullptr;
    std::vector<PhaseConstants> phases;
    std::vector<PhaseRheology> rheology;
    real h = 0, eta2 = 0, support = 0;
    real wall_spacing = 0;
    real inv_2g_hswl = 0;
    // Two-phase constants (multiphase scenes only), per ordered phase pair a * nph + b:
    // the Grenier coefficient K (rho0_d - rho0_l) / (rho0_d + rho0_l) of eq. 8, and the
    // density ratio rho_s / rho_f of the Owen mixture viscosity (eq. 17).
    std::size_t nph = 1;
    std::vector<real> interface_coef, owen_ratio;
    std::vector<std::uint8_t> solid; // per phase: 1 = counts as solid in C (eq. 18)
    real nu_carrier = 0;             // kinematic viscosity of the carrier fluid [m^2/s]
};

/// Outputs of one evaluation: accelerations, density rates, and per-particle terms of
/// the time-step limits.
struct Rates {
    std::vector<real> ax, ay, drho;
    std::vector<real> max_mu; // max_j |h v_ij.r_ij / (r^2 + eta^2)|
    std::vector<std::uint16_t> neighbours;
    // SPS scratch (tau / rho^2 per particle), only sized when SPS is on.
    std::vector<real> txx, txy, tyy;
    // Rheology (only sized when a phase is non-Newtonian): effective dynamic viscosity
    // [Pa s], |strain rate| [1/s] and yield stress [Pa] of each particle.
    std::vector<real> eta, strain_rate, yield_stress;
    // Nonlocal fluidity (only sized in a scene with a "nonlocal" phase): dg/dt [1/s^2] and
    // the rate k [1/s] of its explicit stability bound dt k < 1 (models/rheology.hpp).
    std::vector<real> dg, dg_stiffness;
    // The viscosity a wall pair uses [Pa s]: the particle's law at the wall line, i.e. with
    // the yield pressure plus the weight of the particle's own lower half (PhaseRheology::
    // half_cell_weight), so that a particle row next to a wall carries the yield stress of
    // the wall's overburden, not of its own centre (models/rheology.hpp).
    std::vector<real> eta_wall;
    // Coulomb wall friction (dynamic walls, rheology scenes; solver/rates.hpp
    // cap_wall_friction): the friction coefficient of the wall law, the friction share of
    // eta_wall, and the wall pairs' pressure and viscous accelerations of the evaluation.
    std::vector<real> wall_mu, wall_share, wall_px, wall_py, wall_vx, wall_vy;
    // rheology_form = "stress": each non-Newtonian particle's deviatoric stress / rho^2.
    std::vector<real> rxx, rxy, ryy;
    // Overburden pressure rho0 |g| (surface - y) [Pa], for yield_pressure = "overburden"
    // (two phases: the effective stress, buoyant under water; compute_overburden), and in
    // two-phase scenes the same at the particle's wall line, dx/2 below it.
    std::vector<real> overburden, overburden_wall;
    // Two-phase: the local solid concentration C (eq. 18) of each particle, and the
    // pore-water pressure rho_f |g| (surface - y) [Pa] for yield_pressure = "effective".
    std::vector<real> concentration, pore_pressure;
    // Pair-once velocity-gradient pass (SPS and rheology scenes): the per-particle sums,
    // 4 per particle (8 with two phases), interleaved.
    std::vector<real> gradient_sums;
    void resize(std::size_t n);
};

using RatesFunction = void (*)(const RateContext&, const StateView&, Rates&);
/// The one compiled combination of models for this scene (registry.cpp).
RatesFunction make_rates_function(const SceneSpec& scene);

struct Diagnostics {
    real kinetic_energy = 0;                           // sum m v^2 / 2 over fluid [J/m]
    real max_speed = 0;                                // fluid [m/s]
    real total_mass = 0;                               // fluid [kg/m]
    real max_density_ratio = 0, min_density_ratio = 0; // rho/rho0 over fluid
};

struct StateFault {
    std::uint32_t id;
    std::string quantity;
    real value;
    Vec2 position;
};

class Simulation {
  public:
    explicit Simulation(SceneSpec scene);

    /// Advance one step, no longer than max_dt (used to land on output times).
    void step(real max_dt);

    real time() const { return t_; }
    long steps() const { return steps_; }
    real last_dt() const { return dt_; }
    DtLimit last_limit() const { return limit_; }
    const Particles& particles() const { return P_; }
    const SceneSpec& scene() const { return scene_; }
    const BuiltScene& built() const { return built_; }
    std::size_t removed() const { return removed_; }
    std::size_t fluid_count() const;
    /// Mean number of neighbours per fluid particle over the last evaluation.
    double mean_neighbours() const { return mean_neighbours_; }
    /// The physics terms active in this run, by name.
    std::vector<std::string> active_terms() const;
    static constexpr int force_evaluations_per_step = 2;

    /// Rates (Dv/Dt, Drho/Dt) of the current state, without advancing or reordering:
    /// for tests of the operators and for diagnostics.
    const Rates& compute_rates();
    /// Frees the half-step state (48 bytes/particle), dead between steps; the next step
    /// allocates it again. The run calls it before writing a frame, the peak of its memory.
    void release_step_scratch();
    /// The rates of the last evaluation (after compute_rates(): of the current state),
    /// with the rheology fields of non-Newtonian scenes.
    const Rates& rates() const { return rates_; }
    /// Direct access to the state, for tests and restarts. Reordering keeps `id`.
    Particles& state() { return P_; }
    /// Restart from a checkpoint: the clock and counters (the particles are restored
    /// through state()). The next step() continues exactly as the stopped run would have.
    void restore_clock(real t, long steps, std::size_t removed, real last_dt, DtLimit limit) {
        t_ = t;
        steps_ = steps;
        removed_ = removed;
        dt_ = last_dt;
        limit_ = limit;
    }

    Diagnostics diagnostics() const;
    /// First non-finite or out-of-range quantity, if any.
    std::optional<StateFault> check_state() const;

  private:
    void prepare_neighbours(const real* x, const real* y, bool reorder);
    void evaluate(const StateView& s);
    void size_scratch();
    void wrap_periodic(real* x) const;
    void compute_overburden(const StateView& s);
    void place_walls(real t, real* x, real* y, real* vx, real* vy) const;
    void update_pressure(const real* rho, real* p) const;
    void extrapolate_wall_density(const real* x, const real* y, real* rho, real* p) const;
    /// evaluate() at a state this Simulation owns, after the mDBC wall densities.
    void evaluate_owned(real* x, real* y, real* vx, real* vy, real* rho, real* p,
                        const real* g = nullptr);
    real stable_dt(DtLimit& limit, std::size_t& neighbour_sum) const;

    SceneSpec scene_;
    BuiltScene built_;
    Particles& P_;
    CellGrid grid_;
    RateContext ctx_;
    Rates rates_;
    RatesFunction rates_fn_;
    // Half-step state.
    std::vector<real> xh_, yh_, vxh_, vyh_, rhoh_, ph_, gh_;
    std::vector<real> eos_B_, eos_rho0_; // per phase
    std::vector<real> column_top_;       // overburden scratch: top of each phase per column
    std::vector<real> buoyant_weight_;   // overburden: rho0 (- rho_carrier if submerged)
    real t_ = 0, dt_ = 0;
    DtLimit limit_ = DtLimit::acoustic;
    long steps_ = 0;
    std::size_t removed_ = 0;
    double mean_neighbours_ = 0;
    real nu_max_ = 0;
    bool mdbc_ = false;       // dynamic walls with wall_density = "extrapolated"
    bool overburden_ = false; // some phase takes its yield pressure from the overburden
    bool pore_ = false;       // some phase takes it from the effective pressure
    bool nonlocal_ = false;   // some phase has the nonlocal fluidity law (P_.fluidity)
};

} // namespace sedisph
