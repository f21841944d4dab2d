// Scene enums -> one compiled RatesLoop instantiation. Each choice is turned into a type
// by exactly one `with_*` function: the kernel and boundary type here, the others in
// registry_impl.hpp; adding a pair model means adding it to its table in registry.hpp and
// one branch in its `with_*` function. A phase's rheology is not a type: the loop's
// LoopPhysics (newtonian, rheology, multiphase) is, and the law is per-phase data
// (PhaseRheology, filled in Simulation::Simulation; docs/extending.md).
#include "registry_impl.hpp"

namespace sedisph {

namespace {

using registry_detail::Tag;
using registry_detail::Value;

template <class F> auto with_kernel(KernelKind k, F&& f) {
    switch (k) {
    case KernelKind::cubic_spline:
        return f(Tag<CubicSpline>{});
    case KernelKind::wendland_c2:
        break;
    }
    return f(Tag<WendlandC2>{});
}

template <class F> auto with_boundary(BoundaryKind b, F&& f) {
    if (b == BoundaryKind::repulsive)
        return f(Value<BoundaryKind::repulsive>{});
    return f(Value<BoundaryKind::dynamic>{});
}

} // namespace

RatesFunction make_rates_function(const SceneSpec& s) {
    return with_kernel(s.kernel, [&](auto k) {
        return with_boundary(s.boundary, [&](auto b) {
            return registry_detail::rates_function_for<typename decltype(k)::type,
                                                       decltype(b)::value>(s);
        });
    });
}

} // namespace sedisph
