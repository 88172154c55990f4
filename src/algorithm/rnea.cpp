#include "eom/algorithm/detail/rnea_impl.hpp"

namespace eom {
EOM_INSTANTIATE_RNEA(double)
}  // namespace eom
