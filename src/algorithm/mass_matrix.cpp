#include "eom/algorithm/detail/mass_matrix_impl.hpp"

namespace eom {
EOM_INSTANTIATE_MASS_MATRIX(double)
}  // namespace eom
