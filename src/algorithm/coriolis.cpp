#include "eom/algorithm/detail/coriolis_impl.hpp"

namespace eom {
EOM_INSTANTIATE_CORIOLIS(double)
}  // namespace eom
