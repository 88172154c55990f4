#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                       \
  template void compute_forward_kinematics(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&); \
  template void compute_velocities(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,          \
                                   const VecRef<S>&);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
