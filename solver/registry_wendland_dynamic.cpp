// The rates loops for the WendlandC2 kernel with dynamic boundaries (registry_impl.hpp).
#include "registry_impl.hpp"

namespace sedisph::registry_detail {

template RatesFunction rates_function_for<WendlandC2, BoundaryKind::dynamic>(const SceneSpec&);

} // namespace sedisph::registry_detail
