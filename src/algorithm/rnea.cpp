#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                  \
  template const VecX<S>& compute_inverse_dynamics(const ModelTpl<S>&, DataTpl<S>&,        \
                                                   const VecRef<S>&, const VecRef<S>&,     \
                                                   const VecRef<S>&);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
