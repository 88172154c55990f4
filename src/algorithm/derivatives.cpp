#include "eom/algorithm/detail/derivatives_impl.hpp"
#include "eom/algorithm/detail/forward_dynamics_derivatives_impl.hpp"

namespace eom {

EOM_INSTANTIATE_DERIVATIVES(double)
EOM_INSTANTIATE_FORWARD_DYNAMICS_DERIVATIVES(double)

}  // namespace eom
