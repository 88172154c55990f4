#include "eom/algorithm/detail/impact_derivatives_impl.hpp"

namespace eom {
EOM_INSTANTIATE_IMPACT_DERIVATIVES(double)
}  // namespace eom
