#include "simulation.hpp"

#include "eos.hpp"
#include "kernels.hpp"
#include "parallel.hpp"
#include "registry.hpp"
#include "symplectic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace sedisph {

const char* to_string(DtLimit l) {
    switch (l) {
    case DtLimit::force:
        return "force";
    case DtLimit::acoustic:
        return "acoustic";
    case DtLimit::viscous:
        return "viscous";
    case DtLimit::output:
        return "output";
    case DtLimit::fluidity:
        return "fluidity";
    }
    return "?";
}

void Rates::resize(std::size_t n) {
    ax.resize(n);
    ay.resize(n);
    drho.resize(n);
    max_mu.resize(n);
    neighbours.resize(n);
}

Simulation::Simulation(SceneSpec scene)
    : scene_(std::move(scene)), built_(build_particles(scene_)), P_(built_.particles) {
    ctx_.P = &P_;
    ctx_.grid = &grid_;
    ctx_.scene = &scene_;
    ctx_.h = scene_.h();
    mdbc_ = scene_.mdbc();
    ctx_.eta2 = real(0.01) * ctx_.h * ctx_.h;
    ctx_.support = 2 * ctx_.h;
    ctx_.wall_spacing = built_.wall_spacing;
    const real g = std::abs(scene_.gravity.y);
    ctx_.inv_2g_hswl = g > 0 ? 1 / (2 * g * built_.still_water_level) : 0;
    for (const PhaseSpec& ph : scene_.phases) {
        const TaitEos eos{ph.rho0, ph.c0, ph.gamma};
        PhaseConstants& pc = ctx_.phases.emplace_back(
            PhaseConstants{ph.rho0, ph.c0, 1 / eos.B(), 1 / ph.gamma, ph.nu, {}});
        set_hydro_series(pc, ph.gamma);
        PhaseRheology rh;
        rh.non_newtonian = ph.non_newtonian();
        rh.hbp = {ph.mu0, ph.n, ph.m, ph.eta_max};
        const real phi = ph.friction_angle * pi / 180;
        rh.yield.sin_phi = std::sin(phi);
        rh.yield.c_cos_phi = ph.cohesion * std::cos(phi);
        if (ph.rate_dependent()) {
            rh.yield.rate_dependent = true;
            rh.yield.mu_i = {ph.mu_s, ph.mu_2, ph.i0, ph.grain_diameter,
                             ph.grain_density > 0 ? ph.grain_density : ph.rho0};
        }
        if (rh.non_newtonian && ph.friction_law == FrictionLaw::nonlocal) {
            rh.nonlocal = true;
            const real ad = ph.nonlocal_amplitude * ph.grain_diameter;
            rh.ngf = {ad * ad, 1 / ph.grain_diameter, 1 / rh.yield.mu_i.rho_s};
        }
        rh.yield_wall = rh.yield;
        if (ph.bed_friction_angle >= 0) { // Mohr-Coulomb only (scene reader)
            const real delta = ph.bed_friction_angle * pi / 180;
            rh.yield_wall.sin_phi = std::sin(delta);
            rh.yield_wall.c_cos_phi = ph.cohesion * std::cos(delta);
        }
        rh.yield_pressure = ph.yield_pressure;
        // The overburden's weight per unit volume: rho0, less the carrier fluid's density for
        // a submerged phase of a two-phase scene (buoyancy: the grains' effective stress at
        // rest, Terzaghi). Used by a single-phase overburden and, for half a particle, at a
        // wall line (two-phase overburden: compute_overburden, wet or dry per column).
        const bool submerged =
            scene_.multiphase() &&
            buoyant_weight_.size() != static_cast<std::size_t>(scene_.carrier_phase());
        buoyant_weight_.push_back(
            ph.rho0 -
            (submerged ? scene_.phases[static_cast<std::size_t>(scene_.carrier_phase())].rho0 : 0));
        // The yield pressure at a wall line, dx/2 below a first row: plus the weight of half
        // a particle (buoyant when the yield pressure is the grains' overburden or effective
        // stress).
        rh.half_cell_weight =
            (ph.yield_pressure == YieldPressure::total ? ph.rho0 : buoyant_weight_.back()) * g *
            real(0.5) * scene_.dx;
        overburden_ =
            overburden_ || (rh.non_newtonian && ph.yield_pressure == YieldPressure::overburden);
        pore_ = pore_ || (rh.non_newtonian && ph.yield_pressure == YieldPressure::effective);
        ctx_.rheology.push_back(rh);
        eos_B_.push_back(eos.B());
        eos_rho0_.push_back(ph.rho0);
        nu_max_ = std::max(nu_max_, ph.nu);
    }
    if (scene_.multiphase()) {
        // Per phase pair: Grenier's K (rho_d - rho_l)/(rho_d + rho_l), and the Owen ratio
        // rho_s/rho_f with the carrier as the fluid (between two non-carrier phases: the
        // denser over the lighter).
        const std::size_t nph = scene_.phases.size();
        const auto carrier = static_cast<std::size_t>(scene_.carrier_phase());
        ctx_.nph = nph;
        ctx_.interface_coef.assign(nph * nph, 0);
        ctx_.owen_ratio.assign(nph * nph, 0);
        ctx_.solid.assign(nph, 1);
        ctx_.solid[carrier] = 0;
        ctx_.nu_carrier = scene_.phases[carrier].nu;
        for (std::size_t a = 0; a < nph; ++a)
            for (std::size_t b = 0; b < nph; ++b) {
                const real ra = scene_.phases[a].rho0, rb = scene_.phases[b].rho0;
                const real hi = std::max(ra, rb), lo = std::min(ra, rb);
                ctx_.interface_coef[a * nph + b] = scene_.interface_k * (hi - lo) / (hi + lo);
                ctx_.owen_ratio[a * nph + b] = a == carrier   ? rb / ra
                                               : b == carrier ? ra / rb
                                                              : hi / lo;
            }
    }
    nonlocal_ = scene_.nonlocal();
    if (nonlocal_) // at rest: g = 0, eta at its cap (models/rheology.hpp NonlocalFluidity)
        P_.fluidity.assign(P_.size(), 0);
    grid_.reset(scene_.domain_min, scene_.domain_max, ctx_.support, scene_.periodic_x);
    rates_fn_ = make_rates_function(scene_);
    update_pressure(P_.rho.data(), P_.p.data());
    place_walls(0, P_.x.data(), P_.y.data(), P_.vx.data(), P_.vy.data());
}

std::size_t Simulation::fluid_count() const {
    return parallel_reduce_det(
        P_.size(), std::size_t{0},
        [&](std::size_t i) -> std::size_t { return P_.kind[i] == Kind::fluid ? 1 : 0; },
        std::plus<>{});
}

std::vector<std::string> Simulation::active_terms() const {
    std::vector<std::string> t{
        "pressure_gradient",
        std::string("continuity_") + std::string(name_of(continuity_names, scene_.continuity)),
        std::string("kernel_") + std::string(name_of(kernel_names, scene_.kernel)),
        std::string("boundary_") + std::string(name_of(boundary_names, scene_.boundary))};
    if (scene_.gravity.x != 0 || scene_.gravity.y != 0)
        t.emplace_back("gravity");
    if (scene_.viscosity == ViscosityKind::artificial)
        t.emplace_back("artificial_viscosity");
    if (scene_.viscosity == ViscosityKind::laminar ||
        scene_.viscosity == ViscosityKind::laminar_sps)
        t.emplace_back("laminar_viscosity");
    if (scene_.viscosity == ViscosityKind::laminar_sps)
        t.emplace_back("sps_turbulence");
    for (const PhaseSpec& ph : scene_.phases)
        if (ph.non_newtonian())
            t.emplace_back("rheology_hbp_" + ph.name +
                           (ph.friction_law == FrictionLaw::nonlocal ? "_nonlocal_fluidity" : ""));
    if (scene_.multiphase()) {
        t.emplace_back("two_phase_interface_grenier2009");
        t.emplace_back("mixture_viscosity_owen");
        if (scene_.pressure_gradient == PressureGradient::volume)
            t.emplace_back("pressure_gradient_volume");
    }
    if (scene_.periodic_x)
        t.emplace_back("periodic_x");
    if (scene_.density_diffusion != DensityDiffusionKind::none)
        t.emplace_back("density_diffusion_" +
                       std::string(name_of(density_diffusion_names, scene_.density_diffusion)));
    if (!scene_.motions.empty())
        t.emplace_back("moving_walls");
    if (mdbc_)
        t.emplace_back(scene_.wall_line_continuity()
                           ? "wall_density_extrapolated_wall_line_continuity"
                           : "wall_density_extrapolated");
    return t;
}

void Simulation::update_pressure(const real* rho, real* p) const {
    parallel_for_each(P_.size(), [&](std::size_t i) {
        const std::uint8_t ph = P_.phase[i];
        if (P_.kind[i] == Kind::wall && scene_.boundary == BoundaryKind::repulsive) {
            p[i] = 0;
            return;
        }
        const real r = rho[i] / eos_rho0_[ph];
        const real r2 = r * r, r3 = r2 * r;
        p[i] = scene_.phases[ph].gamma == 7
                   ? eos_B_[ph] * (r3 * r3 * r - 1)
                   : eos_B_[ph] * (std::pow(r, scene_.phases[ph].gamma) - 1);
    });
}

namespace {

/// mDBC (English et al. 2022, Comp. Part. Mech. 9:1): the pressure of the fluid at the ghost
/// node g of wall particle b, mirrored across the wall line (g = x_b + 2 d_b n), by the
/// first-order corrected kernel interpolation
///   [ sum V W        sum V W (x_j - g)^T      ] [ p_g      ]   [ sum V p W      ]
///   [ sum V grad W   sum V grad W (x_j - g)^T ] [ grad p_g ] = [ sum V p grad W ]
/// (V = m_j/rho_j, fluid j within 2h of g), then p_b = p_g + (x_b - g) . grad p_g, floored
/// at 0 (walls never pull fluid in, as with continuity walls), and rho_b from b's phase EOS.
/// A nearly singular matrix (|det| < 1e-3: a ghost with few fluid neighbours, at a free
/// surface or a corner) falls back to the Shepard mean; no fluid near g leaves p_b = 0.
/// Pressure, not density, is extrapolated: it is continuous across a two-phase interface.
template <class K>
void mdbc_walls(const Particles& P, const CellGrid& grid, real h, const real* x, const real* y,
                real* rho, real* p, const std::vector<PhaseConstants>& phases) {
    const K kernel(h);
    const std::size_t n = P.size();
    const std::span<const real> xs(x, n), ys(y, n);
    const real support = 2 * h;
    parallel_for_each(n, [&](std::size_t b) {
        if (P.kind[b] != Kind::wall)
            return;
        const std::size_t wb = P.wall_index(b);
        const real d = P.walls.wall_dist[wb];
        const real gx = x[b] + 2 * d * P.walls.nx[wb], gy = y[b] + 2 * d * P.walls.ny[wb];
        // a[r][c]: rows (W, dW/dx, dW/dy), columns (1, x_j - gx, y_j - gy); rhs per row.
        real a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, f[3] = {0, 0, 0};
        grid.for_each_near(gx, gy, xs, ys, support, [&](std::size_t j, real dx, real dy, real r2) {
            if (P.kind[j] != Kind::fluid)
                return;
            const real r = std::sqrt(r2);
            const real V = P.m[j] / rho[j];
            const real w = V * kernel.value(r), F = V * kernel.grad_factor(r);
            const real row[3] = {w, F * dx, F * dy}; // grad_g W = F (g - x_j)
            for (int k = 0; k < 3; ++k) {
                a[k][0] += row[k];
                a[k][1] -= row[k] * dx; // x_j - gx = -dx
                a[k][2] -= row[k] * dy;
                f[k] += row[k] * p[j];
            }
        });
        real pb = 0;
        auto det3 = [](const real(&m)[3][3]) {
            return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                   m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                   m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        };
        const real det = det3(a);
        if (std::abs(det) >= 1e-3) {
            // Cramer's rule for (p_g, dp/dx, dp/dy): column c of a replaced by f.
            auto col = [&](int c) {
                real m[3][3];
                for (int r = 0; r < 3; ++r)
                    for (int k = 0; k < 3; ++k)
                        m[r][k] = k == c ? f[r] : a[r][k];
                return det3(m);
            };
            const real pg = col(0) / det, dpdx = col(1) / det, dpdy = col(2) / det;
            pb = pg + (x[b] - gx) * dpdx + (y[b] - gy) * dpdy;
        } else if (a[0][0] > 0) {
            pb = f[0] / a[0][0];
        }
        pb = std::max<real>(pb, 0);
        const PhaseConstants& ph = phases[P.phase[b]];
        p[b] = pb;
        rho[b] = ph.rho0 * std::pow(1 + pb * ph.inv_B, ph.inv_gamma);
    });
}

} // namespace

void Simulation::extrapolate_wall_density(const real* x, const real* y, real* rho, real* p) const {
    if (scene_.kernel == KernelKind::cubic_spline)
        mdbc_walls<CubicSpline>(P_, grid_, ctx_.h, x, y, rho, p, ctx_.phases);
    else
        mdbc_walls<WendlandC2>(P_, grid_, ctx_.h, x, y, rho, p, ctx_.phases);
}

void Simulation::evaluate_owned(real* x, real* y, real* vx, real* vy, real* rho, real* p,
                                const real* g) {
    if (mdbc_)
        extrapolate_wall_density(x, y, rho, p);
    evaluate({x, y, vx, vy, rho, p, g});
}

void Simulation::place_walls(real t, real* x, real* y, real* vx, real* vy) const {
    if (scene_.motions.empty())
        return;
    // Offset and velocity of each motion at time t.
    std::vector<Vec2> off(scene_.motions.size()), vel(scene_.motions.size());
    for (std::size_t k = 0; k < scene_.motions.size(); ++k) {
        const MotionSpec& mo = scene_.motions[k];
        const real te = std::clamp(t, mo.start, mo.end);
        const bool moving = t > mo.start && t < mo.end;
        if (mo.kind == MotionKind::linear) {
            off[k] = (te - mo.start) * mo.velocity;
            vel[k] = moving ? mo.velocity : Vec2{};
        } else {
            const real w = 2 * pi / mo.period;
            off[k] = std::sin(w * (te - mo.start)) * mo.amplitude;
            vel[k] = moving ? (w * std::cos(w * (te - mo.start))) * mo.amplitude : Vec2{};
        }
    }
    parallel_for_each(P_.size(), [&](std::size_t i) {
        if (P_.kind[i] != Kind::wall)
            return;
        const std::size_t w = P_.wall_index(i);
        const int k = P_.walls.motion[w];
        if (k < 0)
            return;
        x[i] = P_.walls.x_ref[w] + off[static_cast<std::size_t>(k)].x;
        y[i] = P_.walls.y_ref[w] + off[static_cast<std::size_t>(k)].y;
        vx[i] = vel[static_cast<std::size_t>(k)].x;
        vy[i] = vel[static_cast<std::size_t>(k)].y;
    });
}

void Simulation::wrap_periodic(real* x) const {
    if (!scene_.periodic_x)
        return;
    const real lo = scene_.domain_min.x, hi = scene_.domain_max.x, period = hi - lo;
    parallel_for_each(P_.size(), [&](std::size_t i) {
        if (x[i] < lo)
            x[i] += period;
        else if (x[i] >= hi)
            x[i] -= period;
    });
}

void Simulation::prepare_neighbours(const real* x, const real* y, bool reorder) {
    const std::size_t n = P_.size();
    grid_.build(std::span<const real>(x, n), std::span<const real>(y, n));
    if (!reorder)
        return;
    // Physically sort the particle arrays by cell (locality for the neighbour loop) and
    // drop the particles that left the domain.
    const std::size_t keep = grid_.inside();
    removed_ += n - keep;
    const auto order = grid_.sorted().subspan(0, keep);
    if (keep == n && grid_.identity())
        return;
    std::vector<std::uint32_t> ord(order.begin(), order.end());
    P_.permute(ord);
    grid_.build(P_.x, P_.y);
}

void Simulation::evaluate(const StateView& s) {
    if (overburden_ || pore_)
        compute_overburden(s);
    rates_fn_(ctx_, s, rates_);
}

void Simulation::compute_overburden(const StateView& s) {
    // The method's "pressure from the overburden above the particle" (method.md §4):
    // p = rho0 |g| (y_top - y), with y_top the top of the particle's phase in its
    // column of width dx (plus dx/2). Robust where the SPH pressure is not: thin,
    // fast layers at a free surface have EOS pressures near zero or negative, which
    // would leave them with no yield strength at all.
    const std::size_t n = P_.size();
    const real dx = scene_.dx, x0 = scene_.domain_min.x, g = std::abs(scene_.gravity.y);
    const auto ncol = static_cast<std::size_t>((scene_.domain_max.x - x0) / dx) + 1;
    const std::size_t nph = scene_.phases.size();
    // Row nph holds the top of all fluid, whatever its phase: the free surface above a
    // submerged particle, for the pore-water pressure.
    column_top_.assign(ncol * (nph + 1), -std::numeric_limits<real>::infinity());
    auto column = [&](std::size_t i) {
        const real c = std::floor((s.x[i] - x0) / dx);
        return std::min<std::size_t>(c > 0 ? static_cast<std::size_t>(c) : 0, ncol - 1);
    };
    for (std::size_t i = 0; i < n; ++i) // a max: the same in any order
        if (P_.kind[i] == Kind::fluid && std::isfinite(s.y[i])) {
            real& top = column_top_[P_.phase[i] * ncol + column(i)];
            top = std::max(top, s.y[i]);
            real& any = column_top_[nph * ncol + column(i)];
            any = std::max(any, s.y[i]);
        }
    if (pore_) {
        // Effective pressure (Terzaghi): total SPH pressure minus the pore pressure of
        // the carrier fluid standing in the particle's column up to the free surface,
        // rho_f |g| (y_surface + dx/2 - y). At rest it leaves the buoyant overburden
        // (rho_s - rho_f) |g| (depth below the sediment surface).
        const real rho_f = scene_.phases[static_cast<std::size_t>(scene_.carrier_phase())].rho0;
        rates_.pore_pressure.resize(n);
        parallel_for_each(n, [&](std::size_t i) {
            rates_.pore_pressure[i] =
                P_.kind[i] == Kind::fluid
                    ? rho_f * g *
                          std::max<real>(0, column_top_[nph * ncol + column(i)] + real(0.5) * dx -
                                                s.y[i])
                    : 0;
        });
    }
    if (!overburden_)
        return;
    rates_.overburden.resize(n);
    if (!scene_.multiphase()) {
        parallel_for_each(n, [&](std::size_t i) {
            rates_.overburden[i] =
                P_.kind[i] == Kind::fluid
                    ? buoyant_weight_[P_.phase[i]] * g *
                          std::max<real>(0, column_top_[P_.phase[i] * ncol + column(i)] +
                                                real(0.5) * dx - s.y[i])
                    : 0;
        });
        return;
    }
    // Two phases: the grains' effective stress (Terzaghi) where the water stands in the
    // column, the dry overburden where it does not. With T the phase's surface and S the
    // carrier's (its top + dx/2, -inf where the column holds none):
    //   sigma'(y) = g [rho_s (T - y) + rho_f max(0, S - T) - rho_f max(0, S - y)]
    // = (rho_s - rho_f) g (T - y) under water (S >= T), rho_s g (T - y) above it (no water
    // in the column), and the soil's weight less the pore pressure below a water table
    // inside it. overburden_wall is the same dx/2 lower, at a wall line under a first row.
    const auto carrier = static_cast<std::size_t>(scene_.carrier_phase());
    const real rho_f = scene_.phases[carrier].rho0;
    rates_.overburden_wall.resize(n);
    auto sigma = [&](std::size_t i, real y) {
        const std::size_t ph = P_.phase[i], col = column(i);
        const real T = column_top_[ph * ncol + col] + real(0.5) * dx;
        if (ph == carrier) // not used: the carrier is Newtonian or takes its own rho0 g depth
            return buoyant_weight_[ph] * g * std::max<real>(0, T - y);
        const real S = column_top_[carrier * ncol + col] + real(0.5) * dx;
        const real rho_s = scene_.phases[ph].rho0;
        const real v =
            rho_s * (T - y) + rho_f * std::max<real>(0, S - T) - rho_f * std::max<real>(0, S - y);
        return g * std::max<real>(0, v);
    };
    parallel_for_each(n, [&](std::size_t i) {
        const bool fluid = P_.kind[i] == Kind::fluid;
        rates_.overburden[i] = fluid ? sigma(i, s.y[i]) : 0;
        rates_.overburden_wall[i] = fluid ? sigma(i, s.y[i] - real(0.5) * dx) : 0;
    });
}

real Simulation::stable_dt(DtLimit& limit, std::size_t& neighbour_sum) const {
    // One pass over the particles gathers every bound of the step (force, acoustic and
    // viscous, the fluidity's stiffness) and the neighbour count of the summary; min, max
    // and an integer sum are exact, so the result is the same for any thread count.
    const real h = ctx_.h;
    constexpr real inf = std::numeric_limits<real>::infinity();
    const bool variable_nu = scene_.non_newtonian() || scene_.multiphase();
    const bool nonlocal = nonlocal_;
    struct Bounds {
        real f, cv, nu, k;
        std::size_t nb;
    };
    const Bounds m = parallel_reduce_det(
        P_.size(), Bounds{inf, inf, 0, 0, 0},
        [&](std::size_t i) {
            Bounds b{inf, inf, 0, nonlocal ? rates_.dg_stiffness[i] : real{0}, 0};
            if (P_.kind[i] != Kind::fluid)
                return b;
            const real a = std::hypot(rates_.ax[i], rates_.ay[i]);
            const real c0 = scene_.phases[P_.phase[i]].c0;
            b.f = a > 0 ? std::sqrt(h / a) : inf;
            b.cv = h / (c0 + rates_.max_mu[i]);
            if (variable_nu)
                b.nu = std::max(rates_.eta[i], rates_.eta_wall[i]) / P_.rho[i];
            b.nb = rates_.neighbours[i];
            return b;
        },
        [](Bounds a, const Bounds& b) {
            return Bounds{std::min(a.f, b.f), std::min(a.cv, b.cv), std::max(a.nu, b.nu),
                          std::max(a.k, b.k), a.nb + b.nb};
        });
    neighbour_sum = m.nb;
    real dt = scene_.cfl * std::min(m.f, m.cv);
    limit = m.f < m.cv ? DtLimit::force : DtLimit::acoustic;
    const bool laminar = scene_.viscosity == ViscosityKind::laminar ||
                         scene_.viscosity == ViscosityKind::laminar_sps;
    const real nu_max = variable_nu ? m.nu : nu_max_;
    if (laminar && nu_max > 0) {
        const real dt_nu = real(0.125) * h * h / nu_max;
        if (dt_nu < dt) {
            dt = dt_nu;
            limit = DtLimit::viscous;
        }
    }
    // The explicit fluidity update: dt k < 1 (its midpoint scheme is stable to dt k < 2).
    if (nonlocal && m.k > 0 && 1 / m.k < dt) {
        dt = 1 / m.k;
        limit = DtLimit::fluidity;
    }
    return dt;
}

void Simulation::release_step_scratch() {
    for (auto* a : {&xh_, &yh_, &vxh_, &vyh_, &rhoh_, &ph_, &gh_, &rates_.gradient_sums})
        std::vector<real>().swap(*a);
}

void Simulation::size_scratch() {
    const std::size_t n = P_.size();
    for (auto* a : {&xh_, &yh_, &vxh_, &vyh_, &rhoh_, &ph_})
        if (a->size() != n)
            a->resize(n);
    if (nonlocal_ && gh_.size() != n)
        gh_.resize(n);
    if (rates_.ax.size() == n)
        return;
    rates_.resize(n);
    if (scene_.viscosity == ViscosityKind::laminar_sps) {
        rates_.txx.resize(n);
        rates_.txy.resize(n);
        rates_.tyy.resize(n);
    }
    if (scene_.non_newtonian() || scene_.multiphase()) {
        rates_.eta.resize(n);
        rates_.eta_wall.resize(n);
        for (auto* a : {&rates_.wall_mu, &rates_.wall_share, &rates_.wall_px, &rates_.wall_py,
                        &rates_.wall_vx, &rates_.wall_vy})
            a->resize(n);
        rates_.strain_rate.resize(n);
        rates_.yield_stress.resize(n);
        if (scene_.rheology_form == RheologyForm::stress) {
            rates_.rxx.assign(n, 0);
            rates_.rxy.assign(n, 0);
            rates_.ryy.assign(n, 0);
        }
    }
    if (scene_.multiphase())
        rates_.concentration.resize(n);
    if (nonlocal_) {
        rates_.dg.resize(n);
        rates_.dg_stiffness.resize(n);
    }
}

const Rates& Simulation::compute_rates() {
    prepare_neighbours(P_.x.data(), P_.y.data(), false);
    size_scratch();
    evaluate_owned(P_.x.data(), P_.y.data(), P_.vx.data(), P_.vy.data(), P_.rho.data(), P_.p.data(),
                   nonlocal_ ? P_.fluidity.data() : nullptr);
    return rates_;
}

void Simulation::step(real max_dt) {
    prepare_neighbours(P_.x.data(), P_.y.data(), true);
    const std::size_t n = P_.size();
    size_scratch();

    // Forces of state n, then the step they allow.
    evaluate_owned(P_.x.data(), P_.y.data(), P_.vx.data(), P_.vy.data(), P_.rho.data(), P_.p.data(),
                   nonlocal_ ? P_.fluidity.data() : nullptr);
    DtLimit lim;
    std::size_t nb = 0;
    real dt = stable_dt(lim, nb);
    {
        const std::size_t nf = fluid_count();
        mean_neighbours_ = nf ? static_cast<double>(nb) / static_cast<double>(nf) : 0;
    }
    // The floor applies to the step the flow allows, checked before the step is cut short
    // to land on an output or log time (a sliver there would end a healthy run).
    if (!(dt >= scene_.dt_min)) {
        std::ostringstream o;
        o << "time step " << dt << " s fell below the floor dt_min = " << scene_.dt_min
          << " s at t = " << t_ << " s (limit: " << to_string(lim)
          << "); the flow has become violent or unstable";
        throw SimulationFault(o.str());
    }
    if (max_dt < dt) {
        dt = max_dt;
        lim = DtLimit::output;
    }
    dt_ = dt;
    limit_ = lim;
    const real half = real(0.5) * dt;
    const bool dynamic = scene_.boundary == BoundaryKind::dynamic;

    // Predictor (eq. 22).
    parallel_for_each(n, [&](std::size_t i) {
        if (P_.kind[i] == Kind::fluid) {
            const auto hx = symplectic::predict(P_.x[i], P_.vx[i], rates_.ax[i], dt);
            const auto hy = symplectic::predict(P_.y[i], P_.vy[i], rates_.ay[i], dt);
            xh_[i] = hx.x;
            vxh_[i] = hx.v;
            yh_[i] = hy.x;
            vyh_[i] = hy.v;
            rhoh_[i] = symplectic::predict_density(P_.rho[i], rates_.drho[i], dt);
            if (nonlocal_)
                gh_[i] = std::max<real>(P_.fluidity[i] + half * rates_.dg[i], 0);
        } else {
            xh_[i] = P_.x[i];
            yh_[i] = P_.y[i];
            vxh_[i] = P_.vx[i];
            vyh_[i] = P_.vy[i];
            if (nonlocal_)
                gh_[i] = 0;
            // mDBC walls: their density is set from the fluid at each evaluation.
            rhoh_[i] = dynamic && !mdbc_
                           ? std::max(symplectic::predict_density(P_.rho[i], rates_.drho[i], dt),
                                      eos_rho0_[P_.phase[i]])
                           : P_.rho[i];
        }
    });
    wrap_periodic(xh_.data());
    place_walls(t_ + half, xh_.data(), yh_.data(), vxh_.data(), vyh_.data());
    update_pressure(rhoh_.data(), ph_.data());

    // Forces of the half-step state.
    prepare_neighbours(xh_.data(), yh_.data(), false);
    evaluate_owned(xh_.data(), yh_.data(), vxh_.data(), vyh_.data(), rhoh_.data(), ph_.data(),
                   nonlocal_ ? gh_.data() : nullptr);

    // Corrector (eq. 23).
    parallel_for_each(n, [&](std::size_t i) {
        if (P_.kind[i] == Kind::fluid) {
            const auto cx = symplectic::correct(xh_[i], P_.vx[i], rates_.ax[i], dt);
            const auto cy = symplectic::correct(yh_[i], P_.vy[i], rates_.ay[i], dt);
            P_.x[i] = cx.x;
            P_.vx[i] = cx.v;
            P_.y[i] = cy.x;
            P_.vy[i] = cy.v;
            P_.rho[i] = symplectic::correct_density(P_.rho[i], rates_.drho[i], rhoh_[i], dt);
            if (nonlocal_) // midpoint rule, g >= 0
                P_.fluidity[i] = std::max<real>(P_.fluidity[i] + dt * rates_.dg[i], 0);
        } else if (dynamic && !mdbc_) {
            // Wall density is not let below rho0, so walls never pull fluid in
            // (DualSPHysics does the same).
            P_.rho[i] =
                std::max(symplectic::correct_density(P_.rho[i], rates_.drho[i], rhoh_[i], dt),
                         eos_rho0_[P_.phase[i]]);
        }
    });
    wrap_periodic(P_.x.data());
    t_ += dt;
    place_walls(t_, P_.x.data(), P_.y.data(), P_.vx.data(), P_.vy.data());
    update_pressure(P_.rho.data(), P_.p.data());
    ++steps_;
}

Diagnostics Simulation::diagnostics() const {
    struct D {
        real ke, vmax, mass, rmax, rmin;
    };
    const real inf = std::numeric_limits<real>::infinity();
    const D d = parallel_reduce_det(
        P_.size(), D{0, 0, 0, -inf, inf},
        [&](std::size_t i) {
            if (P_.kind[i] != Kind::fluid)
                return D{0, 0, 0, -inf, inf};
            const real v2 = P_.vx[i] * P_.vx[i] + P_.vy[i] * P_.vy[i];
            const real r = P_.rho[i] / eos_rho0_[P_.phase[i]];
            return D{real(0.5) * P_.m[i] * v2, std::sqrt(v2), P_.m[i], r, r};
        },
        [](D a, D b) {
            return D{a.ke + b.ke, std::max(a.vmax, b.vmax), a.mass + b.mass,
                     std::max(a.rmax, b.rmax), std::min(a.rmin, b.rmin)};
        });
    return {d.ke, d.vmax, d.mass, d.rmax, d.rmin};
}

std::optional<StateFault> Simulation::check_state() const {
    // The first bad particle in index order (deterministic).
    const std::size_t bad = parallel_reduce_det(
        P_.size(), P_.size(),
        [&](std::size_t i) -> std::size_t {
            const bool ok = std::isfinite(P_.x[i]) && std::isfinite(P_.y[i]) &&
                            std::isfinite(P_.vx[i]) && std::isfinite(P_.vy[i]) &&
                            std::isfinite(P_.rho[i]) && std::isfinite(P_.p[i]) && P_.rho[i] > 0 &&
                            (P_.fluidity.empty() || std::isfinite(P_.fluidity[i]));
            return ok ? P_.size() : i;
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
    if (bad == P_.size())
        return std::nullopt;
    const std::size_t i = bad;
    StateFault f{P_.id[i], "", 0, {P_.x[i], P_.y[i]}};
    const std::pair<const char*, real> q[] = {
        {"x", P_.x[i]},
        {"y", P_.y[i]},
        {"velocity_x", P_.vx[i]},
        {"velocity_y", P_.vy[i]},
        {"density", P_.rho[i]},
        {"pressure", P_.p[i]},
        {"fluidity", P_.fluidity.empty() ? real(0) : P_.fluidity[i]}};
    for (auto [name, v] : q)
        if (!std::isfinite(v) || (std::string(name) == "density" && v <= 0)) {
            f.quantity = name;
            f.value = v;
            break;
        }
    return f;
}

} // namespace sedisph
