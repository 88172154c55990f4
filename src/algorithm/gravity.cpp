#include "eom/algorithm/detail/gravity_impl.hpp"

namespace eom {
EOM_INSTANTIATE_GRAVITY(double)
}  // namespace eom
