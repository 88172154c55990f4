#include "eom/algorithm/detail/regressor_impl.hpp"

namespace eom {
EOM_INSTANTIATE_REGRESSOR(double)
}  // namespace eom
