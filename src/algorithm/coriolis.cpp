#include "eom/algorithm/detail/coriolis_impl.hpp"

namespace eom {
template const MatX<double>& compute_coriolis_matrix(const Model&, Data&, const VecRef<double>&,
                                                     const VecRef<double>&);
template const VecX<double>& compute_coriolis_vector(const Model&, Data&, const VecRef<double>&,
                                                     const VecRef<double>&);
}  // namespace eom
