#include "eom/algorithm/detail/energy_impl.hpp"

namespace eom {
EOM_INSTANTIATE_ENERGY(double)
}  // namespace eom
