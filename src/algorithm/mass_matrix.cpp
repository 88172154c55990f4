#include "eom/algorithm/detail/mass_matrix_impl.hpp"

namespace eom {
template const MatX<double>& compute_mass_matrix(const Model&, Data&, const VecRef<double>&);
}  // namespace eom
