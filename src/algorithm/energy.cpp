#include "eom/algorithm/detail/energy_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
#define EOM_INSTANTIATE(S)                                                                   \
  template const S& compute_kinetic_energy(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, \
                                           const VecRef<S>&);                               \
  template const S& compute_potential_energy(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
EOM_INSTANTIATE(double)
EOM_INSTANTIATE(TrigPoly)
}  // namespace eom
