// The one place where names in a scene file meet the solver's models.
//
// Each table lists the valid names of one model kind, in the order `--help` and error
// messages show them, with a one-line description. The reader (io/scene_reader) parses
// names through these tables only, so an unknown name is answered with this list.
// `make_rates_function` (registry.cpp, registry_impl.hpp) turns the chosen enums into one compiled
// combination of model types.
#pragma once

#include "scene.hpp"

#include <array>
#include <optional>
#include <string_view>

namespace sedisph {

template <class E> struct NameEntry {
    std::string_view name;
    E value;
    std::string_view description;
};

inline constexpr std::array kernel_names{
    NameEntry<KernelKind>{"wendland_c2", KernelKind::wendland_c2,
                          "Wendland C2 ('quintic'), support 2h; default"},
    NameEntry<KernelKind>{"cubic_spline", KernelKind::cubic_spline,
                          "Monaghan-Lattanzio cubic B-spline, support 2h"},
};

inline constexpr std::array continuity_names{
    NameEntry<ContinuityForm>{"density", ContinuityForm::density,
                              "sum m_j v_ij . grad W (method eq. 3); default"},
    NameEntry<ContinuityForm>{"volume", ContinuityForm::volume,
                              "rho_i sum (m_j/rho_j) v_ij . grad W (method eq. 6)"},
};

inline constexpr std::array density_diffusion_names{
    NameEntry<DensityDiffusionKind>{"fourtakas2019", DensityDiffusionKind::fourtakas2019,
                                    "delta-SPH with the hydrostatic part removed; default"},
    NameEntry<DensityDiffusionKind>{"molteni_colagrossi2009",
                                    DensityDiffusionKind::molteni_colagrossi2009,
                                    "delta-SPH of Molteni & Colagrossi (2009)"},
    NameEntry<DensityDiffusionKind>{"none", DensityDiffusionKind::none, "no density diffusion"},
};

inline constexpr std::array viscosity_names{
    NameEntry<ViscosityKind>{"artificial", ViscosityKind::artificial,
                             "Monaghan (1992) artificial viscosity, coefficient alpha; default"},
    NameEntry<ViscosityKind>{"laminar", ViscosityKind::laminar,
                             "Morris et al. (1997) laminar viscosity with each phase's nu"},
    NameEntry<ViscosityKind>{
        "laminar_sps", ViscosityKind::laminar_sps,
        "Morris laminar + SPS turbulence (Smagorinsky, Dalrymple & Rogers 2006)"},
    NameEntry<ViscosityKind>{"none", ViscosityKind::none, "inviscid"},
};

inline constexpr std::array boundary_names{
    NameEntry<BoundaryKind>{"dynamic", BoundaryKind::dynamic,
                            "dynamic boundary particles (Crespo et al. 2007); default"},
    NameEntry<BoundaryKind>{"repulsive", BoundaryKind::repulsive,
                            "Monaghan & Kos (1999) repulsive wall particles, as in the paper"},
};

inline constexpr std::array wall_density_names{
    NameEntry<WallDensity>{"continuity", WallDensity::continuity,
                           "integrated from the fluid by the continuity equation (DBC); default"},
    NameEntry<WallDensity>{"extrapolated", WallDensity::extrapolated,
                           "the fluid pressure extrapolated to each wall particle from its ghost "
                           "node, first-order corrected (mDBC, English et al. 2022)"},
};

inline constexpr std::array wall_continuity_names{
    NameEntry<WallContinuity>{"particle", WallContinuity::particle,
                              "the wall particle's own velocity: the normal relative velocity "
                              "vanishes at the wall particle (lets a layer's thin edge sink "
                              "below the wall line: docs/stability.md)"},
    NameEntry<WallContinuity>{"wall_line", WallContinuity::wall_line,
                              "within dx/2 of the wall line, the normal relative velocity "
                              "extrapolated to vanish at it, beta = min(3, 1 + d_j/d_i) as for "
                              "no-slip (mDBC walls only); default"},
};

inline constexpr std::array motion_names{
    NameEntry<MotionKind>{"linear", MotionKind::linear, "constant velocity between start and end"},
    NameEntry<MotionKind>{"sinusoidal", MotionKind::sinusoidal,
                          "displacement amplitude*sin(2 pi (t-start)/period)"},
};

inline constexpr std::array rheology_names{
    NameEntry<RheologyKind>{"newtonian", RheologyKind::newtonian, "constant viscosity nu; default"},
    NameEntry<RheologyKind>{
        "hbp", RheologyKind::hbp,
        "Herschel-Bulkley-Papanastasiou with Mohr-Coulomb yield (method eq. 14-15)"},
};

inline constexpr std::array friction_law_names{
    NameEntry<FrictionLaw>{"mohr_coulomb", FrictionLaw::mohr_coulomb,
                           "tau_y = p sin(phi) + c cos(phi) (method eq. 14); default"},
    NameEntry<FrictionLaw>{"mu_i", FrictionLaw::mu_i,
                           "tau_y = mu(I) p + c cos(phi), Jop et al. (2006); not the method's"},
    NameEntry<FrictionLaw>{"nonlocal", FrictionLaw::nonlocal,
                           "mu(I) spread over A d by a fluidity field, Kamrin & Henann (2015)"},
};

inline constexpr std::array yield_pressure_names{
    NameEntry<YieldPressure>{"total", YieldPressure::total,
                             "tau_y from the particle's pressure, clamped at 0; default"},
    NameEntry<YieldPressure>{"overburden", YieldPressure::overburden,
                             "rho0 |g| (depth below the phase's surface in the particle's column)"},
    NameEntry<YieldPressure>{"effective", YieldPressure::effective,
                             "pressure minus the local pore-water pressure (two-phase runs)"},
};

inline constexpr std::array viscosity_average_names{
    NameEntry<ViscosityAverage>{"harmonic", ViscosityAverage::harmonic,
                                "2 eta_i eta_j / (eta_i + eta_j) (method eq. 16); default"},
    NameEntry<ViscosityAverage>{"arithmetic", ViscosityAverage::arithmetic, "(eta_i + eta_j) / 2"},
};

inline constexpr std::array rheology_form_names{
    NameEntry<RheologyForm>{
        "morris", RheologyForm::morris,
        "Morris laminar term with the pair viscosity (method eq. 4, 16); default"},
    NameEntry<RheologyForm>{
        "stress", RheologyForm::stress,
        "m_j (tau_i/rho_i^2 + tau_j/rho_j^2) grad W, tau = eta (gammadot - div u I)"},
};

inline constexpr std::array pressure_gradient_names{
    NameEntry<PressureGradient>{"symmetric", PressureGradient::symmetric,
                                "m_j (P_i/rho_i^2 + P_j/rho_j^2) (method eq. 4, 7)"},
    NameEntry<PressureGradient>{
        "volume", PressureGradient::volume,
        "m_j (P_i + P_j)/(rho_i rho_j) (Colagrossi & Landrini 2003); default"},
};

template <class Table> auto lookup(const Table& table, std::string_view name) {
    using E = decltype(table[0].value);
    for (const auto& e : table)
        if (e.name == name)
            return std::optional<E>(e.value);
    return std::optional<E>{};
}

template <class Table, class E> std::string_view name_of(const Table& table, E value) {
    for (const auto& e : table)
        if (e.value == value)
            return e.name;
    return "?";
}

} // namespace sedisph
