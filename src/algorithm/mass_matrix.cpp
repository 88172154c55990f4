#include "eom/algorithm/detail/mass_matrix_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
template const MatX<double>& compute_mass_matrix(const Model&, Data&, const VecRef<double>&);
template const MatX<TrigPoly>& compute_mass_matrix(const ModelTpl<TrigPoly>&, DataTpl<TrigPoly>&,
                                                   const VecRef<TrigPoly>&);
}  // namespace eom
