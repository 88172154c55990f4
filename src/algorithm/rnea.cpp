#include "eom/algorithm/detail/rnea_impl.hpp"

namespace eom {
template const VecX<double>& compute_inverse_dynamics(const Model&, Data&, const VecRef<double>&,
                                                      const VecRef<double>&,
                                                      const VecRef<double>&);
}  // namespace eom
