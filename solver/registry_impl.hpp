// The registry's model tables as types, shared by its translation units: a scene's
// viscosity, diffusion, continuity and rheology choices -> one RatesLoop instantiation,
// for one kernel and boundary type. Each (kernel, boundary) pair is instantiated in its
// own file (registry_<kernel>_<boundary>.cpp) so that the build compiles them in
// parallel: every RatesLoop is compiled three times (instruction-set clones) and the
// single file took 15 minutes on 2 cores. registry.cpp picks the kernel and boundary.
#pragma once

#include "registry.hpp"

#include "rates.hpp"

#include <stdexcept>

namespace sedisph::registry_detail {

template <class T> struct Tag { using type = T; };
template <auto V> struct Value { static constexpr auto value = V; };

/// Viscosity choice -> (pair model, SPS on/off).
template <class F> auto with_viscosity(ViscosityKind v, F&& f) {
    switch (v) {
    case ViscosityKind::none:
        return f(Tag<NoViscosity>{}, Value<false>{});
    case ViscosityKind::laminar:
        return f(Tag<ViscosityMorris1997>{}, Value<false>{});
    case ViscosityKind::laminar_sps:
        return f(Tag<ViscosityMorris1997>{}, Value<true>{});
    case ViscosityKind::artificial:
        break;
    }
    return f(Tag<ArtificialViscosityMonaghan1992>{}, Value<false>{});
}

template <class F> auto with_diffusion(DensityDiffusionKind d, F&& f) {
    switch (d) {
    case DensityDiffusionKind::none:
        return f(Tag<NoDensityDiffusion>{});
    case DensityDiffusionKind::molteni_colagrossi2009:
        return f(Tag<DensityDiffusionMolteni2009>{});
    case DensityDiffusionKind::fourtakas2019:
        break;
    }
    return f(Tag<DensityDiffusionFourtakas2019>{});
}

template <class F> auto with_continuity(ContinuityForm c, F&& f) {
    if (c == ContinuityForm::volume)
        return f(Value<ContinuityForm::volume>{});
    return f(Value<ContinuityForm::density>{});
}

/// Rheology and phases: a scene with a non-Newtonian phase gets the variant of the loop
/// that computes effective viscosities; a two-phase scene the variant that adds the
/// interface terms. Both act through the Morris laminar term and the two-phase one
/// needs the volume continuity form, so the variants exist only with those (the reader
/// enforces it with a message naming the key; this is the solver's own guard).
template <class K, class V, bool Sps, class D, BoundaryKind B, ContinuityForm C>
RatesFunction pick_physics(bool non_newtonian, bool multiphase) {
    if constexpr (std::is_same_v<V, ViscosityMorris1997>) {
        if constexpr (C == ContinuityForm::volume)
            if (multiphase)
                return &RatesLoop<K, V, Sps, D, B, C, LoopPhysics::multiphase>::run;
        if (multiphase)
            throw std::invalid_argument("a two-phase scene needs continuity = \"volume\"");
        if (non_newtonian)
            return &RatesLoop<K, V, Sps, D, B, C, LoopPhysics::rheology>::run;
    } else if (non_newtonian || multiphase) {
        throw std::invalid_argument(
            "rheology and two-phase scenes need viscosity = \"laminar\" or \"laminar_sps\"");
    }
    return &RatesLoop<K, V, Sps, D, B, C, LoopPhysics::newtonian>::run;
}

/// The RatesLoop for kernel K and boundary B with the scene's other model choices.
template <class K, BoundaryKind B> RatesFunction rates_function_for(const SceneSpec& s) {
    const bool nn = s.non_newtonian(), mp = s.multiphase();
    return with_viscosity(s.viscosity, [&](auto v, auto sps) {
        return with_diffusion(s.density_diffusion, [&](auto d) {
            return with_continuity(s.continuity, [&](auto c) -> RatesFunction {
                return pick_physics<K, typename decltype(v)::type, decltype(sps)::value,
                                    typename decltype(d)::type, B, decltype(c)::value>(nn, mp);
            });
        });
    });
}

extern template RatesFunction
rates_function_for<CubicSpline, BoundaryKind::dynamic>(const SceneSpec&);
extern template RatesFunction
rates_function_for<CubicSpline, BoundaryKind::repulsive>(const SceneSpec&);
extern template RatesFunction
rates_function_for<WendlandC2, BoundaryKind::dynamic>(const SceneSpec&);
extern template RatesFunction
rates_function_for<WendlandC2, BoundaryKind::repulsive>(const SceneSpec&);

} // namespace sedisph::registry_detail
