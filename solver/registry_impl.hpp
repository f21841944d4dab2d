// The registry's model tables as types, shared by its translation units: a scene's
// viscosity, diffusion and rheology choices -> one RatesLoop instantiation, for one kernel
// and boundary type (the continuity form is a runtime switch inside the loop). Each
// (kernel, boundary) pair is instantiated in its own file (registry_<kernel>_<boundary>.cpp)
// so that the build compiles them in parallel: every RatesLoop's pair-once loops are
// compiled three times (instruction-set clones), and the single file took 15 minutes on
// 2 cores. registry.cpp picks the kernel and boundary.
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

/// Rheology and phases: a scene with a non-Newtonian phase gets the variant of the loop
/// that computes effective viscosities; a two-phase scene the variant that adds the
/// interface terms. Both act through the Morris laminar term and the two-phase one
/// needs the volume continuity form, so the variants exist only with those (the reader
/// enforces it with a message naming the key; this is the solver's own guard).
template <class K, class V, bool Sps, class D, BoundaryKind B>
RatesFunction pick_physics(bool non_newtonian, bool multiphase, ContinuityForm continuity) {
    if constexpr (std::is_same_v<V, ViscosityMorris1997>) {
        if (multiphase) {
            if (continuity != ContinuityForm::volume)
                throw std::invalid_argument("a two-phase scene needs continuity = \"volume\"");
            return &RatesLoop<K, V, Sps, D, B, LoopPhysics::multiphase>::run;
        }
        if (non_newtonian)
            return &RatesLoop<K, V, Sps, D, B, LoopPhysics::rheology>::run;
    } else if (non_newtonian || multiphase) {
        throw std::invalid_argument(
            "rheology and two-phase scenes need viscosity = \"laminar\" or \"laminar_sps\"");
    }
    return &RatesLoop<K, V, Sps, D, B, LoopPhysics::newtonian>::run;
}

/// The RatesLoop for kernel K and boundary B with the scene's other model choices.
template <class K, BoundaryKind B> RatesFunction rates_function_for(const SceneSpec& s) {
    const bool nn = s.non_newtonian(), mp = s.multiphase();
    return with_viscosity(s.viscosity, [&](auto v, auto sps) {
        return with_diffusion(s.density_diffusion, [&](auto d) -> RatesFunction {
            return pick_physics<K, typename decltype(v)::type, decltype(sps)::value,
                                typename decltype(d)::type, B>(nn, mp, s.continuity);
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
