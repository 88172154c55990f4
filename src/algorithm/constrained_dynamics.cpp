#include "eom/algorithm/detail/constrained_dynamics_impl.hpp"

namespace eom {
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS(double)
}  // namespace eom
