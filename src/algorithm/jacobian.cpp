#include "eom/algorithm/detail/jacobian_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                      \
  template const Mat6X<S>& compute_point_jacobian(const ModelTpl<S>&, DataTpl<S>&,            \
                                                  const VecRef<S>&, int, const Vec3<S>&);     \
  template const Mat6X<S>& compute_com_jacobian(const ModelTpl<S>&, DataTpl<S>&,              \
                                                const VecRef<S>&, int);                       \
  template const Mat6X<S>& compute_link_jacobian(const ModelTpl<S>&, DataTpl<S>&,             \
                                                 const VecRef<S>&, int);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
