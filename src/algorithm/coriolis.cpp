#include "eom/algorithm/detail/coriolis_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                  \
  template const MatX<S>& compute_coriolis_matrix(const ModelTpl<S>&, DataTpl<S>&,         \
                                                  const VecRef<S>&, const VecRef<S>&);     \
  template const VecX<S>& compute_coriolis_vector(const ModelTpl<S>&, DataTpl<S>&,         \
                                                  const VecRef<S>&, const VecRef<S>&);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
