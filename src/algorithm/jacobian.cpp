#include "eom/algorithm/detail/jacobian_impl.hpp"

namespace eom {
EOM_INSTANTIATE_JACOBIAN(double)
}  // namespace eom
