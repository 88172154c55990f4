#include "eom/algorithm/detail/regressor_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                    \
  template void inertial_parameters(const ModelTpl<S>&, VecX<S>&);                           \
  template void compute_regressor(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,         \
                                  const VecRef<S>&, const VecRef<S>&, MatX<S>&);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
