#include "eom/algorithm/detail/gravity_impl.hpp"

namespace eom {
template const VecX<double>& compute_gravity(const Model&, Data&, const VecRef<double>&);
}  // namespace eom
