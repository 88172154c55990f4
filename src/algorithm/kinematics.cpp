#include "eom/algorithm/detail/kinematics_impl.hpp"

namespace eom {
EOM_INSTANTIATE_KINEMATICS(double)
}  // namespace eom
