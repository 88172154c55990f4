#include "eom/algorithm/detail/kinematics_impl.hpp"

namespace eom {
template void compute_forward_kinematics(const Model&, Data&, const VecRef<double>&);
template void compute_velocities(const Model&, Data&, const VecRef<double>&,
                                 const VecRef<double>&);
}  // namespace eom
