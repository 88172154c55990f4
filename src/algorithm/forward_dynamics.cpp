#include "eom/algorithm/forward_dynamics.hpp"

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/algorithm/mass_matrix.hpp"

namespace eom {

const VecX<double>& compute_forward_dynamics_tau(const Model& model, Data& data,
                                                 const VecRef<double>& q,
                                                 const VecRef<double>& qd,
                                                 const VecRef<double>& tau) {
  detail::check_size("compute_forward_dynamics", "tau", tau.size(), "nv", model.nv);
  // rhs = tau - (C qd + G): one Newton-Euler sweep at zero acceleration
  detail::rnea_pass<double>(model, data, q, qd, nullptr, true, data.rhs);
  data.rhs = tau - data.rhs;
  compute_mass_matrix(model, data, q);
  data.D_cholesky.compute(data.D);
  if (data.D_cholesky.info() != Eigen::Success) {
    throw ArgumentError("compute_forward_dynamics: the mass matrix is not positive definite");
  }
  data.qdd = data.rhs;
  data.D_cholesky.solveInPlace(data.qdd);
  return data.qdd;
}

const VecX<double>& compute_forward_dynamics(const Model& model, Data& data,
                                             const VecRef<double>& q, const VecRef<double>& qd,
                                             const VecRef<double>& u) {
  detail::check_size("compute_forward_dynamics", "u", u.size(), "nu", model.nu);
  data.tau.noalias() = model.input_matrix * u;
  return compute_forward_dynamics_tau(model, data, q, qd, data.tau);
}

}  // namespace eom
