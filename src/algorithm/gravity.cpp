#include "eom/algorithm/detail/gravity_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
template const VecX<double>& compute_gravity(const Model&, Data&, const VecRef<double>&);
template const VecX<TrigPoly>& compute_gravity(const ModelTpl<TrigPoly>&, DataTpl<TrigPoly>&,
                                               const VecRef<TrigPoly>&);
}  // namespace eom
