#include "eom/algorithm/detail/energy_impl.hpp"

namespace eom {
template const double& compute_kinetic_energy(const Model&, Data&, const VecRef<double>&,
                                              const VecRef<double>&);
template const double& compute_potential_energy(const Model&, Data&, const VecRef<double>&);
}  // namespace eom
