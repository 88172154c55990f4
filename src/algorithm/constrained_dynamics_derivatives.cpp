#include "eom/algorithm/detail/constrained_dynamics_derivatives_impl.hpp"

namespace eom {
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS_DERIVATIVES(double)
}  // namespace eom
