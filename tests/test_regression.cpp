// Shortened real scenes, asserting the physical facts of docs/validation.md.
#include "io/scene_reader.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

using namespace sedisph;
namespace fs = std::filesystem;

namespace {
io::LoadedScene load(const char* name, std::vector<std::string> sets = {}) {
    return io::read_scene((fs::path(SEDISPH_SOURCE_DIR) / "cases" / name / "scene.toml").string(),
                          sets);
}
/// Step the simulation to time t (the last step shortened to land on it).
void advance(Simulation& sim, real t) {
    while (sim.time() < t - 1e-12)
        sim.step(t - sim.time());
}
} // namespace

TEST_CASE("hydrostatic tank stays hydrostatic (dynamic walls)", "[regression][hydrostatic]") {
    // The full case: 1.0 m x 0.5 m of water, dx = 0.02, 2 s.
    const io::LoadedScene scene = load("hydrostatic");
    Simulation sim(scene.spec);
    const real H = 0.5, rho0 = 1000, g = 9.81, dx = scene.spec.dx;
    real ke_max = 0;
    while (sim.time() < 2.0 - 1e-12) {
        sim.step(2.0 - sim.time());
        ke_max = std::max(ke_max, sim.diagnostics().kinetic_energy);
    }
    const Particles& P = sim.particles();
    // Bottom pressure: mean over the lowest fluid row away from the side walls, against
    // rho0 g (H - y) at that row's mean height. 2 %: the SPH lattice error of the
    // pressure gradient at h/dx = 1.5 is 0.3 %, the acoustic oscillation ~1 %.
    real ymin = 1e9;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid)
            ymin = std::min(ymin, P.y[i]);
    real psum = 0, ysum = 0;
    int n = 0;
    bool crossed = false;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid)
            continue;
        if (P.x[i] <= 0 || P.x[i] >= 1.0 || P.y[i] <= 0)
            crossed = true;
        if (P.y[i] < ymin + 0.5 * dx && P.x[i] > 0.1 && P.x[i] < 0.9) {
            psum += P.p[i];
            ysum += P.y[i];
            ++n;
        }
    }
    REQUIRE(n > 30);
    const real p_bottom = psum / n, y_row = ysum / n;
    INFO("bottom row p = " << p_bottom << " Pa at y = " << y_row);
    CHECK(p_bottom == Approx(rho0 * g * (H - y_row)).epsilon(0.02));
    CHECK(!crossed);
    CHECK(sim.removed() == 0);
    // Energy: the start-up transient stays tiny (KE / (M g H) < 1e-5) and has passed
    // its peak; spurious speeds stay below 1 % of c0.
    const Diagnostics d = sim.diagnostics();
    CHECK(d.kinetic_energy / (d.total_mass * g * H) < 1e-5);
    CHECK(d.kinetic_energy < ke_max);
    CHECK(d.max_speed < 0.01 * scene.spec.phases[0].c0);
    // Mass is conserved exactly (particles carry it).
    CHECK(d.total_mass == Approx(rho0 * 1.0 * H).epsilon(0.011));
}

TEST_CASE("hydrostatic tank with repulsive walls and no depth factor: the start-up sloshing "
          "decays",
          "[regression][hydrostatic]") {
    // The paper's repulsive walls (method §5) start the tank with a transient: the fluid
    // starts dx/2 from the wall particles, inside the force's equilibrium distance. With
    // boundary.depth_factor = false (eps(z) = 1) that sloshing decays, as it must in a still
    // tank: KE(4 s) / KE(1 s) measured 0.30 with frames every 0.1 s (docs/repulsive-walls.md)
    // and 0.33 in this test, which steps without them; asserted < 0.5. (With
    // SPHysics' eps(z) the same run's KE grows 6x over 4 s: a circulation along the side
    // walls; not asserted, documented.)
    const io::LoadedScene scene =
        load("hydrostatic",
             {"boundary.type=\"repulsive\"", "boundary.depth_factor=false", "time.end=4.0"});
    Simulation sim(scene.spec);
    real ke_1 = 0;
    bool crossed = false;
    while (sim.time() < 4.0 - 1e-12) {
        sim.step((sim.time() < 1.0 ? 1.0 : 4.0) - sim.time());
        if (std::abs(sim.time() - 1.0) < 1e-9)
            ke_1 = sim.diagnostics().kinetic_energy;
    }
    const Particles& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid && (P.x[i] <= 0 || P.x[i] >= 1.0 || P.y[i] <= 0))
            crossed = true;
    const real ke_4 = sim.diagnostics().kinetic_energy;
    INFO("KE(1 s) = " << ke_1 << " J/m, KE(4 s) = " << ke_4 << " J/m");
    REQUIRE(ke_1 > 0);
    CHECK(ke_4 < 0.5 * ke_1);
    CHECK(!crossed);
}

TEST_CASE("two fluid layers at rest stay hydrostatic, flat and unmixed",
          "[regression][two_phase]") {
    // The full case: 0.3 m of rho = 1950 fluid under 0.3 m of water, dx = 0.02, 2 s.
    const io::LoadedScene scene = load("two_layer_hydrostatic");
    REQUIRE(scene.spec.multiphase());
    REQUIRE(scene.spec.pressure_gradient == PressureGradient::volume);
    Simulation sim(scene.spec);
    const real g = 9.81, dx = scene.spec.dx, rho_w = 1000, rho_s = 1950;
    const real y_i = 0.3, y_top = 0.6;
    auto p_exact = [&](real y) {
        return y > y_i ? rho_w * g * (y_top - y)
                       : rho_w * g * (y_top - y_i) + rho_s * g * (y_i - y);
    };
    real v_max = 0;
    while (sim.time() < 2.0 - 1e-12) {
        sim.step(2.0 - sim.time());
        v_max = std::max(v_max, sim.diagnostics().max_speed);
    }
    const Particles& P = sim.particles();
    // Pressure profile: the mean of each lattice row away from the side walls against
    // the two-layer law at the row's mean height. 2 % (the bound): the lattice
    // error of the pressure gradient is 0.3 % and the acoustic oscillation ~1 % (the
    // single-phase tank gives +1.3 %). Rows within 3 dx of the free surface are left out:
    // there the kernel is truncated and p -> 0, so a relative error means nothing.
    std::map<long, std::pair<real, real>> rows; // row -> (sum p, sum y)
    std::map<long, int> count;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid && P.x[i] > 0.1 && P.x[i] < 0.9) {
            const long r = std::lround(P.y[i] / dx - 0.5);
            rows[r].first += P.p[i];
            rows[r].second += P.y[i];
            ++count[r];
        }
    int checked = 0;
    for (auto& [r, sum] : rows) {
        const real y = sum.second / count[r], p = sum.first / count[r];
        if (y > y_top - 3 * dx || count[r] < 20)
            continue;
        INFO("row at y = " << y << ": p = " << p << " Pa, two-layer law " << p_exact(y));
        CHECK(p == Approx(p_exact(y)).epsilon(0.02));
        ++checked;
    }
    CHECK(checked >= 25);
    // The interface: per lattice column, the top of the heavy fluid and the bottom of the
    // water against their starting rows (y_i -/+ dx/2); rms < 0.5 dx. A particle of one
    // phase more than 1.5 dx inside the other's side is "in its bulk": none may be.
    real sum2 = 0;
    int ncol = 0, intruders = 0;
    for (long c = 0; c < 50; ++c) {
        real top_s = -1e9, bot_w = 1e9;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.kind[i] != Kind::fluid || std::floor(P.x[i] / dx) != c)
                continue;
            if (P.phase[i] == 1)
                top_s = std::max(top_s, P.y[i]);
            else
                bot_w = std::min(bot_w, P.y[i]);
        }
        if (top_s < -1e8 || bot_w > 1e8)
            continue;
        sum2 += std::pow(top_s - (y_i - 0.5 * dx), 2) + std::pow(bot_w - (y_i + 0.5 * dx), 2);
        ncol += 2;
    }
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid &&
            (P.phase[i] == 1 ? P.y[i] > y_i + 1.5 * dx : P.y[i] < y_i - 1.5 * dx))
            ++intruders;
    REQUIRE(ncol >= 96);
    const real rms = std::sqrt(sum2 / ncol);
    INFO("interface rms displacement " << rms / dx << " dx, max speed " << v_max << " m/s");
    CHECK(rms < 0.5 * dx);
    CHECK(intruders == 0);
    CHECK(sim.removed() == 0);
    // Spurious speeds stay below 1 % of c0 = 24 m/s over the whole run.
    CHECK(v_max < 0.01 * 24);
}

TEST_CASE("hydrostatic tank with Monaghan-Kos repulsive walls stays bounded",
          "[regression][hydrostatic]") {
    // The paper's wall model: no particle through a wall, no NaN, energy bounded. Its
    // spurious velocities are far larger than with dynamic walls (docs/validation.md).
    const io::LoadedScene scene = load("hydrostatic", {"boundary.type=repulsive", "time.end=1.0"});
    Simulation sim(scene.spec);
    advance(sim, 1.0);
    CHECK(!sim.check_state());
    const Particles& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid) {
            REQUIRE(P.x[i] > 0);
            REQUIRE(P.x[i] < 1.0);
            REQUIRE(P.y[i] > 0);
        }
    const Diagnostics d = sim.diagnostics();
    // Bounded: KE below 1 % of the potential energy M g H / 2.
    CHECK(d.kinetic_energy < 0.01 * 0.5 * d.total_mass * 9.81 * 0.5);
}

TEST_CASE("dam break front runs ahead like Martin & Moyce (coarse)", "[regression][dambreak]") {
    // a/20 spacing, to T = 2.5. The front (largest x of fluid on the bed) must stay
    // within 20 % of Martin & Moyce's Table 2 at this coarse spacing, be monotone, and
    // stay behind the shallow-water (Ritter) bound Z = 1 + 2T.
    const real a = 0.05715, g = 9.81;
    const io::LoadedScene scene =
        load("dambreak_martin_moyce", {"discretisation.dx=0.0028575", "time.end=0.14"});
    Simulation sim(scene.spec);
    const std::vector<std::pair<real, real>> ref{
        {0.84, 1.22}, {1.19, 1.44}, {1.63, 1.89}, {1.98, 2.33}, {2.51, 3.0}};
    real last_front = 0;
    for (auto [T, Z] : ref) {
        const real t = T / std::sqrt(2 * g / a);
        advance(sim, t);
        const Particles& P = sim.particles();
        real front = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == Kind::fluid && P.y[i] < 3 * scene.spec.dx)
                front = std::max(front, P.x[i] + 0.5 * scene.spec.dx);
        const real Zs = front / a;
        INFO("T = " << T << ": Z = " << Zs << ", Martin & Moyce " << Z);
        CHECK(Zs == Approx(Z).epsilon(0.20));
        CHECK(Zs < 1 + 2 * T);
        CHECK(front >= last_front);
        last_front = front;
    }
}

TEST_CASE("dam break is Froude-invariant: a half-size column gives the same Z(T)",
          "[regression][dambreak]") {
    // The scene and its copy with lengths x 1/2 and times and speeds x sqrt(1/2) (so c0, the
    // artificial viscosity alpha h c0 and the diffusion delta h c0 scale too): a solver with
    // no length or time scale of its own gives the same front Z = x/a at the same
    // T = t sqrt(2g/a). Measured here (a/20, three times): the same Z to the 10 digits
    // Catch prints; at a/40 to T = 3.7 the same front.csv (docs/validation.md). The
    // tolerance 1e-6 in Z leaves room for round-off (the scaled numbers are not exact in
    // binary) and catches a constant with a unit hidden in the solver: a 1 % error in the
    // half-size column's c0 alone moves Z by 2e-4 to 9e-4.
    const real a = 0.05715, g = 9.81;
    const double r = std::sqrt(0.5);
    auto run_to = [&](const std::vector<std::string>& sets, real aa) {
        const io::LoadedScene scene = load("dambreak_martin_moyce", sets);
        Simulation sim(scene.spec);
        std::vector<real> Z;
        for (real T : {real(0.8), real(1.6), real(2.4)}) {
            const real t = T / std::sqrt(2 * g / aa);
            while (sim.time() < t - 1e-12 * t)
                sim.step(t - sim.time());
            const Particles& P = sim.particles();
            real front = 0;
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == Kind::fluid && P.y[i] < 3 * scene.spec.dx)
                    front = std::max(front, P.x[i]);
            Z.push_back(front / aa);
        }
        return Z;
    };
    const std::vector<real> full = run_to({"discretisation.dx=0.0028575"}, a);
    auto num = [](double v) {
        std::ostringstream o;
        o << std::setprecision(17) << v;
        return o.str();
    };
    const double s = 0.5;
    const std::vector<real> half =
        run_to({"discretisation.dx=" + num(0.0028575 * s), "domain.min=[-0.01, -0.01]",
                "domain.max=[0.24, 0.1]", "time.output_interval=" + num(0.005 * r),
                "phase[0].max_speed=" + num(2.5 * r), "fluid[0].box_max=[0.028575, 0.05715]",
                "wall[0].points=[[0.0, 0.09], [0.0, 0.0], [0.23, 0.0], [0.23, 0.09]]"},
               static_cast<real>(a * s));
    for (std::size_t k = 0; k < full.size(); ++k) {
        INFO("point " << k << ": Z full " << full[k] << ", half " << half[k]);
        CHECK(half[k] == Approx(full[k]).margin(1e-6));
    }
}

TEST_CASE("a phase the scene declares and does not use changes nothing", "[regression][walls]") {
    // The coarse dam break, and the same scene with a heavier phase listed before the
    // water and not used. A wall particle with no fluid column in reach (the bed beyond the
    // column, the tank's far wall) takes the carrier phase, here the water; it once took
    // phase 0, whatever that was: 606 of the 879 wall particles of this scene got the
    // unused phase's rho0 = 2000 as their density and its EOS, and in the mu(I) collapse
    // an unused water phase moved the front by 0.8 dx at 0.2 s. With the phase lists
    // holding the same constants under other indices, every particle must end where it
    // ends without the extra phase, bit for bit (the loops read a phase's constants, never
    // its index as a number).
    const io::LoadedScene scene = load("dambreak_martin_moyce", {"discretisation.dx=0.0028575"});
    SceneSpec extra = scene.spec;
    PhaseSpec mud = extra.phases[0];
    mud.name = "mud";
    mud.rho0 = 2000;
    extra.phases.insert(extra.phases.begin(), mud);
    for (FluidRegion& f : extra.fluids)
        ++f.phase_index;
    Simulation a(scene.spec), b(extra);
    const Particles &Pa = a.particles(), &Pb = b.particles();
    REQUIRE(Pa.size() == Pb.size());
    std::size_t walls = 0;
    for (std::size_t i = 0; i < Pb.size(); ++i)
        if (Pb.kind[i] == Kind::wall) {
            ++walls;
            REQUIRE(int(Pb.phase[i]) == 1);
            REQUIRE(Pb.rho[i] == Pa.rho[i]);
            REQUIRE(Pb.m[i] == Pa.m[i]);
        }
    REQUIRE(walls > 800);
    const real t = 0.02; // T = 0.37, 500 steps or so: the column has begun to collapse
    advance(a, t);
    advance(b, t);
    REQUIRE(a.time() == b.time());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < Pa.size(); ++i)
        differ += Pa.x[i] != Pb.x[i] || Pa.y[i] != Pb.y[i] || Pa.vx[i] != Pb.vx[i] ||
                  Pa.rho[i] != Pb.rho[i];
    CHECK(differ == 0);
}

TEST_CASE("a two-phase scene's result does not depend on the order of its phases",
          "[regression][landslide]") {
    // The submerged landslide (dx = 0.04 m) and the same scene with its [[phase]] tables
    // swapped (gravel first): the same particles, bit for bit, after 0.2 s of sliding, with
    // every phase index exchanged. The two-phase terms (interface term, Owen viscosity,
    // concentration, effective pressure, overburden, the walls' phases) must go by what
    // each phase is, not by where it is listed.
    const io::LoadedScene scene =
        load("submerged_landslide_heinrich", {"discretisation.dx=0.04", "time.end=0.2"});
    REQUIRE(scene.spec.phases.size() == 2);
    SceneSpec swapped = scene.spec;
    std::swap(swapped.phases[0], swapped.phases[1]);
    for (FluidRegion& f : swapped.fluids)
        f.phase_index = 1 - f.phase_index;
    Simulation a(scene.spec), b(swapped);
    const Particles &Pa = a.particles(), &Pb = b.particles();
    REQUIRE(Pa.size() == Pb.size());
    const real t = 0.2;
    advance(a, t);
    advance(b, t);
    REQUIRE(a.time() == b.time());
    std::size_t differ = 0, moved = 0;
    for (std::size_t i = 0; i < Pa.size(); ++i) {
        differ += Pa.id[i] != Pb.id[i] || Pa.phase[i] != 1 - Pb.phase[i] || Pa.x[i] != Pb.x[i] ||
                  Pa.y[i] != Pb.y[i] || Pa.vx[i] != Pb.vx[i] || Pa.p[i] != Pb.p[i];
        moved += Pa.kind[i] == Kind::fluid && std::hypot(Pa.vx[i], Pa.vy[i]) > 0.1;
    }
    CHECK(differ == 0);
    // The slide is under way (283 particles faster than 0.1 m/s): a flow is compared, not rest.
    CHECK(moved > 50);
}

TEST_CASE("a free-slip wall sliding past still fluid drags none of it along",
          "[regression][walls]") {
    // tests/scenes/sliding_wall.toml: no gravity, a square of water at p = 0 beside an mDBC
    // wall moving up at 1 m/s for 0.1 s, artificial viscosity alpha = 0.1. A no-slip wall
    // drags the fluid next to it up; a free-slip wall (a smooth gate) must not. Measured:
    // free slip keeps 1.6e-4 of the no-slip drag (3.2e-5 against 0.204 kg m/s per m), the
    // residue of the wall lattice sliding past the first rows. The bound 1 % fails if any
    // viscous term acts at the wall: before the artificial viscosity honoured free_slip,
    // the two runs were the same.
    auto momentum_y = [](bool free_slip) {
        const io::LoadedScene scene = io::read_scene(
            (fs::path(SEDISPH_SOURCE_DIR) / "tests/scenes/sliding_wall.toml").string(),
            {std::string("wall[0].free_slip=") + (free_slip ? "true" : "false")});
        Simulation sim(scene.spec);
        advance(sim, real(0.1));
        const Particles& P = sim.particles();
        double py = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == Kind::fluid)
                py += double(P.m[i]) * double(P.vy[i]);
        return py;
    };
    const double no_slip = momentum_y(false), free_slip = momentum_y(true);
    INFO("fluid momentum along the wall [kg m/s per m]: no-slip " << no_slip << ", free-slip "
                                                                  << free_slip);
    CHECK(no_slip > 0.01);
    CHECK(std::abs(free_slip) < 0.01 * no_slip);
}

#include "poiseuille_exact.hpp"

namespace {
/// L2 error of the x velocity of the fluid, relative to the largest exact velocity.
template <class Exact> real profile_error(const Simulation& sim, Exact&& exact) {
    const Particles& P = sim.particles();
    real e2 = 0, umax = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid) {
            const real ue = exact(P.y[i]);
            e2 += (P.vx[i] - ue) * (P.vx[i] - ue);
            umax = std::max(umax, std::abs(ue));
            ++n;
        }
    return std::sqrt(e2 / n) / umax;
}
} // namespace

TEST_CASE("Newtonian Poiseuille flow matches the parabola", "[regression][poiseuille]") {
    // H/20, steady after 15 spin-up times. Measured L2 error 2.0 % (the Morris operator
    // under-estimates the Laplacian by ~1.5 % at h = 1.5 dx, docs/validation.md); 3 %
    // asserted.
    const io::LoadedScene scene = load("poiseuille_newtonian");
    Simulation sim(scene.spec);
    advance(sim, 1.5);
    const real err =
        profile_error(sim, [](real y) { return test::newtonian_poiseuille(y, 0.1, 0.08, 0.01); });
    INFO("L2 error " << err);
    CHECK(err < 0.03);
    CHECK(sim.removed() == 0);
    // Periodic: every particle still inside the period, none lost.
    CHECK(sim.fluid_count() == 240);
}

TEST_CASE("Bingham Poiseuille flow: plug and sheared layers", "[regression][poiseuille]") {
    // Coarse version of cases/poiseuille_bingham: a softer regularisation (m = 100 s,
    // eta_max = 100 Pa s) so the viscous step is 10x larger. Checked against the exact
    // profile of that regularised law (the SPH error: 3 % asserted) and against ideal
    // Bingham (the regularisation error included: 10 % asserted). Both rheology forms:
    // in this simple shear the Morris term and the stress divergence are the same
    // continuum operator, so both must meet the same bounds.
    const std::string form = GENERATE(as<std::string>{}, "morris", "stress");
    INFO("physics.rheology_form = " << form);
    const io::LoadedScene scene =
        load("poiseuille_bingham",
             {"phase[0].m=100.0", "phase[0].eta_max=100.0", "physics.rheology_form=" + form});
    Simulation sim(scene.spec);
    advance(sim, 1.5);
    const HerschelBulkleyPapanastasiou law{10.0, 1.0, 100.0, 100.0};
    const real err_law =
        profile_error(sim, [&](real y) { return test::hbp_poiseuille(y, 0.1, 80.0, law, 1.0); });
    const real err_bingham = profile_error(
        sim, [](real y) { return test::bingham_poiseuille(y, 0.1, 80.0, 10.0, 1.0); });
    INFO("L2 error against the regularised law " << err_law << ", against Bingham " << err_bingham);
    CHECK(err_law < 0.03);
    CHECK(err_bingham < 0.10);
    // The plug moves as a block: across |y - H/2| < 0.8 y_p the velocity varies by less
    // than 1 % of the centre speed.
    const Particles& P = sim.particles();
    real lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid && std::abs(P.y[i] - 0.05) < 0.01) {
            lo = std::min(lo, P.vx[i]);
            hi = std::max(hi, P.vx[i]);
        }
    CHECK(hi - lo < 0.01 * hi);
}

TEST_CASE("granular collapse: the paper's qualitative findings (coarse)",
          "[regression][granular]") {
    // cases/granular_collapse_lajeunesse at l0/20 (240 bead particles), 0.55 s. The facts
    // of method.md §8: motion starts at the gate side, a core in the corner of back wall
    // and bed never moves, surface particles are the fastest, and the deposit stops.
    const real l0 = 0.053, h0 = 0.0318;
    const io::LoadedScene scene =
        load("granular_collapse_lajeunesse", {"discretisation.dx=0.00265", "time.end=0.55"});
    Simulation sim(scene.spec);
    const std::size_t n0 = sim.particles().size();
    std::vector<Vec2> start(n0);
    std::vector<real> vmax(n0, 0);
    const Particles& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
        start[P.id[i]] = {P.x[i], P.y[i]};
    bool first_motion_seen = false;
    real ke_max = 0, front_at_050 = 0;
    for (int frame = 1; frame <= 55; ++frame) {
        const real t = 0.01 * frame;
        advance(sim, t);
        REQUIRE(!sim.check_state());
        real sum_x0 = 0, sum_y0 = 0;
        int moving = 0, fluid = 0;
        std::size_t fastest = 0;
        real vfast = -1, front = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.kind[i] != Kind::fluid)
                continue;
            ++fluid;
            const real v = std::hypot(P.vx[i], P.vy[i]);
            vmax[P.id[i]] = std::max(vmax[P.id[i]], v);
            front = std::max(front, P.x[i]);
            if (v > vfast) {
                vfast = v;
                fastest = i;
            }
            if (v > 0.02) {
                ++moving;
                sum_x0 += start[P.id[i]].x;
                sum_y0 += start[P.id[i]].y;
            }
        }
        ke_max = std::max(ke_max, sim.diagnostics().kinetic_energy);
        if (!first_motion_seen && moving >= fluid / 20) {
            first_motion_seen = true;
            INFO("first motion at t = " << t << ": mean start " << sum_x0 / moving << ", "
                                        << sum_y0 / moving);
            CHECK(sum_x0 / moving > 0.6 * l0); // next to the gate, not the back wall
        }
        if (frame == 20) {
            // Surface particles move fastest: the fastest is at the top of its column.
            real top = -1;
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == Kind::fluid && std::abs(P.x[i] - P.x[fastest]) < scene.spec.dx)
                    top = std::max(top, P.y[i]);
            CHECK(P.y[fastest] > top - 2 * scene.spec.dx);
        }
        // The front stops near 0.33 s at this resolution with mDBC walls (0.48 s before;
        // cases/.../results.md).
        if (frame == 50)
            front_at_050 = front;
        if (frame == 55) {
            // At rest: kinetic energy down to 1 % of its peak, front no longer advancing.
            CHECK(sim.diagnostics().kinetic_energy < 0.01 * ke_max);
            CHECK(front - front_at_050 < 0.5 * scene.spec.dx);
        }
    }
    CHECK(first_motion_seen);
    // The static core: every particle that started in the corner triangle
    // x0/l0 + y0/h0 < 0.5 never exceeded 1 cm/s (the surface reached ~0.5 m/s).
    int corner = 0, static_count = 0;
    for (std::size_t id = 0; id < n0; ++id) {
        if (start[id].x < 0 || start[id].x > l0 || start[id].y < 0 || start[id].y > h0)
            continue; // a wall particle
        if (vmax[id] < 0.01)
            ++static_count;
        if (start[id].x / l0 + start[id].y / h0 < 0.5) {
            ++corner;
            INFO("corner particle at " << start[id].x << ", " << start[id].y);
            CHECK(vmax[id] < 0.01);
        }
    }
    CHECK(corner > 10);
    CHECK(static_count > corner);
}

TEST_CASE("submerged landslide: the paper's findings (coarse)", "[regression][landslide]") {
    // cases/submerged_landslide_heinrich at dx = 0.04 m (3,746 particles), 4 s. Of the
    // facts of method.md §8 this asserts those the coarse run reproduces
    // (cases/submerged_landslide_heinrich/README.md lists all, at both resolutions): the
    // downslope part of the wedge moves first; a trough forms above the slide and a
    // crest ahead of it; the slide accelerates, then decelerates and comes to rest at the
    // foot of the slope (its deposit's centre of mass near the least-run-out heap's).
    const io::LoadedScene scene = load("submerged_landslide_heinrich", {"discretisation.dx=0.04"});
    Simulation sim(scene.spec);
    const real dx = scene.spec.dx, still = 1.6;
    auto bed = [](real x) { return std::max<real>(1.6 - x, 0); };
    // Along-slope coordinate from the wedge's top corner (0.1, 1.5), downslope positive.
    auto along = [](real x, real y) { return ((x - 0.1) - (y - 1.5)) / std::sqrt(2.0); };
    const Particles& P = sim.particles();
    REQUIRE(scene.spec.phases[1].name == "gravel");
    std::map<std::uint32_t, real> s0;
    real s_mean = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::fluid && P.phase[i] == 1) {
            s0[P.id[i]] = along(P.x[i], P.y[i]);
            s_mean += s0[P.id[i]];
        }
    s_mean /= static_cast<real>(s0.size());
    real peak_speed = 0, peak_t = 0, speed = 0, front = 0, com_x = 0, area = 0;
    for (int frame = 1; frame <= 40; ++frame) {
        const real t = 0.1 * frame;
        advance(sim, t);
        REQUIRE(!sim.check_state());
        // Gravel: centre-of-mass speed, the toe's position (the furthest grain within
        // 2.7 dx of the slope or bed: grains thrown up into the water do not count).
        real m = 0, px = 0, py = 0, mx = 0;
        std::vector<std::pair<real, real>> by_speed; // (speed, starting s)
        front = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.kind[i] != Kind::fluid || P.phase[i] != 1)
                continue;
            m += P.m[i];
            mx += P.m[i] * P.x[i];
            px += P.m[i] * P.vx[i];
            py += P.m[i] * P.vy[i];
            if (P.y[i] - bed(P.x[i]) < 2.7 * dx)
                front = std::max(front, P.x[i]);
            by_speed.emplace_back(std::hypot(P.vx[i], P.vy[i]), s0[P.id[i]]);
        }
        speed = std::hypot(px, py) / m;
        com_x = mx / m;
        area = m / scene.spec.phases[1].rho0;
        if (speed > peak_speed) {
            peak_speed = speed;
            peak_t = t;
        }
        if (frame == 2 || frame == 4) {
            // The fastest fifth started downslope of the wedge's centre (the front moves
            // first, the thin upper tail last); measured 0.57 / 0.53 m against 0.48 m.
            std::sort(by_speed.rbegin(), by_speed.rend());
            real s_fast = 0;
            const std::size_t n5 = by_speed.size() / 5;
            for (std::size_t k = 0; k < n5; ++k)
                s_fast += by_speed[k].second;
            s_fast /= static_cast<real>(n5);
            INFO("t = " << t << ": fastest fifth started " << s_fast << " m down the slope, mean "
                        << s_mean);
            CHECK(s_fast > s_mean + 0.03);
        }
        if (frame == 4 || frame == 8) {
            // Water surface per column of width dx: the highest water particle + dx/2.
            std::map<long, real> top;
            for (std::size_t i = 0; i < P.size(); ++i)
                if (P.kind[i] == Kind::fluid && P.phase[i] == 0) {
                    const long c = std::lround(std::floor(P.x[i] / dx));
                    auto [it, fresh] = top.try_emplace(c, P.y[i]);
                    if (!fresh)
                        it->second = std::max(it->second, P.y[i]);
                }
            real trough = 1e9, x_trough = 0;
            for (auto [c, y] : top)
                if (y + 0.5 * dx - still < trough) {
                    trough = y + 0.5 * dx - still;
                    x_trough = (static_cast<real>(c) + 0.5) * dx;
                }
            real crest = -1e9, x_crest = 0;
            for (auto [c, y] : top)
                if ((static_cast<real>(c) + 0.5) * dx > x_trough && y + 0.5 * dx - still > crest) {
                    crest = y + 0.5 * dx - still;
                    x_crest = (static_cast<real>(c) + 0.5) * dx;
                }
            INFO("t = " << t << ": trough " << trough << " m at x = " << x_trough << ", crest "
                        << crest << " m at x = " << x_crest << ", slide front at x = " << front);
            // A trough deeper than a spacing over the slide (behind its front, or ahead by
            // less than half the wedge's width, 0.3 m: measured x = 0.50 m with the front
            // at 0.80 m, and 1.10 m with the front at 0.97 m), and a crest above the still
            // level ahead of the trough (measured: +2.0 / +2.8 cm; the particle surface
            // resolves +-dx/2).
            CHECK(trough < -dx);
            CHECK(x_trough < front + 0.3);
            CHECK(crest > 0.25 * dx);
            CHECK(x_crest > x_trough);
        }
    }
    // The repose heap (README, scripts/heinrich_results.py): the least run-out the gravel's
    // area can have at its friction angle, a triangle on the 45-degree slope with its
    // surface at phi; its centre of mass lies H (cot phi - 2)/3 beyond the foot.
    const real cot_phi = 1 / std::tan(scene.spec.phases[1].friction_angle * pi / 180);
    const real h_heap = std::sqrt(2 * area / (cot_phi - 1));
    const real heap_com = 1.6 + h_heap * (cot_phi - 2) / 3;
    INFO("peak centre-of-mass speed " << peak_speed << " m/s at t = " << peak_t << " s; at 4 s "
                                      << speed << " m/s, front at x = " << front
                                      << ", centre of mass at x = " << com_x << " (repose heap "
                                      << heap_com << ")");
    // It accelerates down the slope for more than a second (measured peak 0.76 m/s at
    // 1.5 s), then decelerates on the bed and comes to rest: below 10 % of the peak at
    // 4 s (measured 2 %).
    CHECK(peak_t > 1.0);
    CHECK(peak_t < 3.0);
    CHECK(speed < 0.1 * peak_speed);
    // It leaves the slope and rests on the bed, before the far wall (measured x = 2.99 m).
    CHECK(front > 1.6);
    CHECK(front < 3.8);
    // Its mass stops at the foot: the deposit's centre of mass within half the wedge's
    // width (0.325 m) of the repose heap's (measured 1.74 m against 1.68 m; with the
    // continuity walls of before mDBC, 2.06 m, which fails).
    CHECK(com_x - heap_com < 0.325);
}

TEST_CASE("frictional slope: a layer holds when sin(phi) > tan(slope) and slides otherwise",
          "[regression][slope]") {
    // cases/static_slope_hbp turned into a purely frictional layer (issue: a sediment
    // block on a slope stays put when phi exceeds the slope angle and slides when it is
    // smaller): cohesion 0, tau_y = p sin(phi) with p the particle's pressure (eq. 14,
    // yield_pressure = "total"), an infinite 30-degree slope in its own frame
    // (g = 9.81 (sin 30, -cos 30), periodic in x), H = 0.16 m, dx = H/8.
    // In such a layer the shear stress and the pressure p = rho g cos(theta) z both grow
    // with the depth z, so tau_y / tau = sin(phi) / tan(theta) at every depth: the whole
    // layer holds when sin(phi) > tan(theta) and slides otherwise. With p the mean
    // (isotropic) pressure, eq. 14 holds a slope up to arctan(sin phi), not up to phi
    // (20.6 deg for the beads' 22 deg): phi = 32 deg slides on 30 degrees.
    const real theta = 30.0 * M_PI / 180.0, dx = 0.02;
    real shear = 0, bottom_row = 0; // of the last run [dx]: top-row minus bottom-row mean
                                    // displacement, and the bottom row's mean displacement
    auto run = [&](real phi_deg, std::vector<std::string> extra = {}) {
        std::vector<std::string> sets{
            "physics.gravity=[" + std::to_string(9.81 * std::sin(theta)) + "," +
                std::to_string(-9.81 * std::cos(theta)) + "]",
            "phase[0].cohesion=0.0", "phase[0].friction_angle=" + std::to_string(phi_deg),
            // m = 1000 s: tau_y m > eta_max below the top 4 mm, so the held layer sits
            // on the cap; eta_max = 2e4 Pa s: its creep, rho g sin H^2 / (2 eta_max),
            // moves the top row 3.1 mm (0.16 dx) in 1 s.
            "phase[0].m=1000.0", "phase[0].eta_max=20000.0", "phase[0].max_speed=2.0",
            "discretisation.dx=" + std::to_string(dx), "domain.min=[0.0,-0.1]",
            "domain.max=[0.24,0.4]", "fluid[0].box_max=[0.24,0.16]",
            "wall[0].points=[[0.0,0.0],[0.24,0.0]]", "time.end=1.0"};
        sets.insert(sets.end(), extra.begin(), extra.end());
        const io::LoadedScene scene = load("static_slope_hbp", sets);
        Simulation sim(scene.spec);
        const Particles& P = sim.particles();
        // Unwrapped x displacement: integrate vx (periodic x wraps positions).
        std::vector<real> disp(P.size(), 0);
        while (sim.time() < 1.0 - 1e-12) {
            sim.step(1.0 - sim.time());
            for (std::size_t i = 0; i < P.size(); ++i)
                disp[P.id[i]] += P.vx[i] * sim.last_dt();
        }
        REQUIRE(!sim.check_state());
        real dmax = 0, ymax = 0, top = 0, bottom = 0;
        int n_top = 0, n_bottom = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.kind[i] == Kind::fluid) {
                dmax = std::max(dmax, std::abs(disp[P.id[i]]));
                ymax = std::max(ymax, P.y[i]);
                if (P.y[i] > 0.16 - 1.5 * dx) {
                    top += disp[P.id[i]];
                    ++n_top;
                } else if (P.y[i] < 1.5 * dx) {
                    bottom += disp[P.id[i]];
                    ++n_bottom;
                }
            }
        shear = (n_top && n_bottom ? top / n_top - bottom / n_bottom : 0) / dx;
        bottom_row = (n_bottom ? bottom / n_bottom : 0) / dx;
        INFO("phi = " << phi_deg << " deg: largest displacement after 1 s " << dmax / dx
                      << " dx, top minus bottom row " << shear
                      << " dx, top particle at y = " << ymax);
        CHECK(ymax < 0.16); // nothing thrown up: the top row starts at H - dx/2 = 0.15
        return dmax / dx;
    };
    SECTION("phi = 40 deg (sin phi = 0.64 > tan 30 = 0.58): held") {
        // Measured 0.22 dx with m = 100 s; the eta_max creep bound is 0.16 dx.
        CHECK(run(40.0) < 0.25);
    }
    SECTION("phi = 25 deg < 30: slides") {
        CHECK(run(25.0) > 5.0);
    }
    SECTION("phi = 32 deg > 30 but sin phi = 0.53 < tan 30: slides") {
        CHECK(run(32.0) > 5.0);
    }
    SECTION("phi = 40 deg held inside, bed friction 15 deg (sin 0.26 < tan 30): slips on the "
            "bed") {
        // Strong enough not to shear (the phi = 40 deg section: every row within 0.25 dx),
        // but its friction on the bed is not: the bottom row itself slides. Measured: the
        // bottom row 21.7 dx, the top 32.7 dx (the wall pairs' no-slip extrapolation spreads
        // the slip over the first rows, within the kernel's reach of the wall).
        const real d = run(40.0, {"phase[0].bed_friction_angle=15.0"});
        CHECK(d > 5.0);
        CHECK(bottom_row > 5.0);
    }
    SECTION("phi = 40 deg held inside, bed friction 30 deg (sin 0.5 < tan 30): slips on the "
            "bed") {
        // Coulomb wall friction (solver/rates.hpp cap_wall_friction): the bed's traction is
        // at most sin(30) times the wall's normal force, below the layer's weight along the
        // slope. Without that bound the Morris wall term held it (0.04 dx: it acted as a
        // bed about 1.5 times stronger). Free slip would accelerate it by g cos 30 (tan 30 -
        // sin 30) = 0.65 m/s^2, 16 dx in 1 s, but the case's Bingham mu0 = 10 Pa s drags
        // too; measured: the bottom row 5.3 dx, the top 9.8 dx (2 dx: 8 times the held
        // bound below).
        run(40.0, {"phase[0].bed_friction_angle=30.0"});
        CHECK(bottom_row > 2.0);
    }
    SECTION("phi = 40 deg inside, bed friction 38 deg (sin 0.62 > tan 30): held") {
        // Measured: 0.16 dx, the creep of the phi = 40 deg section (same bound).
        CHECK(run(40.0, {"phase[0].bed_friction_angle=38.0"}) < 0.25);
    }
}

TEST_CASE("nonlocal fluidity: a layer thinner than h_stop stops where the local law lets it flow",
          "[regression][nonlocal]") {
    // tests/scenes/nonlocal_incline.toml: a 3 mm (4-row) layer of the Lajeunesse beads on a
    // rough bed under gravity tilted to tan(theta) = mu_s + 0.02. Kamrin & Henann's (2015)
    // stopping height is pi A d / (2 sqrt(tan theta - mu_s)) = 6.1 mm: the layer is half of
    // it. With A = 0 (the local mu(I) law) nothing holds it: it accelerates (measured: max
    // speed 1.12 mm/s at 0.5 s, 2.37 at 1.0 s). With A = 0.48 it creeps at the viscosity
    // cap's steady rate (0.61 mm/s at 0.5 and 1.0 s; rho g sin(theta) H^2 / (2 eta_max) =
    // 0.43 mm/s at the surface of a layer stuck to its bed). Asserted: the nonlocal layer's
    // speed changes by less than 5 % from 0.5 to 1.0 s and stays below twice the cap's creep;
    // the local one's grows by more than half.
    auto speeds = [](real amplitude) {
        const io::LoadedScene scene = io::read_scene(
            (fs::path(SEDISPH_SOURCE_DIR) / "tests/scenes/nonlocal_incline.toml").string(),
            {"fluid[0].box_max=[0.0075, 0.003]",
             "phase[0].nonlocal_amplitude=" + std::to_string(amplitude)});
        Simulation sim(scene.spec);
        std::pair<real, real> v{};
        advance(sim, real(0.5));
        v.first = sim.diagnostics().max_speed;
        advance(sim, real(1.0));
        v.second = sim.diagnostics().max_speed;
        return v;
    };
    const auto [nl_05, nl_10] = speeds(real(0.48));
    const auto [loc_05, loc_10] = speeds(real(0));
    CAPTURE(nl_05, nl_10, loc_05, loc_10);
    const real creep = 2500 * real(3.8294) * real(0.003) * real(0.003) / (2 * 100);
    CHECK(std::abs(nl_10 / nl_05 - 1) < real(0.05));
    CHECK(nl_10 < 2 * creep);
    CHECK(loc_10 > real(1.5) * loc_05);
    CHECK(loc_10 > 3 * creep);
}

TEST_CASE("nonlocal fluidity: its explicit step limit binds when A d is large, and holds",
          "[regression][nonlocal]") {
    // The 12 mm incline layer with A = 10 (A d = 11.5 mm, ten times the spacing) and
    // eta_max = 10 Pa s: the fluidity's stability rate k = (mu_2 + A^2 d^2 sum 2 V |F|) / t0
    // (~2e5 1/s at the bed) sets dt = 1/k ~ 5e-6 s, below the viscous (4e-5 s) and acoustic
    // limits. Over 0.05 s it must set most steps, and the fluidity stays finite and >= 0.
    const io::LoadedScene scene = io::read_scene(
        (fs::path(SEDISPH_SOURCE_DIR) / "tests/scenes/nonlocal_incline.toml").string(),
        {"phase[0].nonlocal_amplitude=10", "phase[0].eta_max=10"});
    Simulation sim(scene.spec);
    long fluidity_steps = 0, steps = 0;
    while (sim.time() < real(0.05) - 1e-12) {
        sim.step(real(0.05) - sim.time());
        ++steps;
        fluidity_steps += sim.last_limit() == DtLimit::fluidity;
    }
    CAPTURE(steps, fluidity_steps);
    CHECK(fluidity_steps > steps / 2);
    CHECK_FALSE(sim.check_state());
    const Particles& P = sim.particles();
    real gmax = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        REQUIRE(std::isfinite(P.fluidity[i]));
        REQUIRE(P.fluidity[i] >= 0);
        gmax = std::max(gmax, P.fluidity[i]);
    }
    CHECK(gmax > 0); // the layer moved
}
