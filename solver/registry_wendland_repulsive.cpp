// The rates loops for the WendlandC2 kernel with repulsive boundaries (registry_impl.hpp).
#include "registry_impl.hpp"

namespace sedisph::registry_detail {

template RatesFunction rates_function_for<WendlandC2, BoundaryKind::repulsive>(const SceneSpec&);

} // namespace sedisph::registry_detail
