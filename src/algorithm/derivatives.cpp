#include "eom/algorithm/detail/derivatives_impl.hpp"

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/detail/mass_matrix_factor_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"
#include "eom/algorithm/forward_dynamics.hpp"

namespace eom {

EOM_INSTANTIATE_DERIVATIVES(double)

void compute_forward_dynamics_derivatives(const Model& model, Data& data, const VecRef<double>& q, const VecRef<double>& qd,
                                          const VecRef<double>& tau) {
  detail::check_size("compute_forward_dynamics_derivatives", "tau", tau.size(), "nv", model.nv);
  // kinematics once; D and its factor along the tree; qdd = D^-1 (tau - C qd - G)
  compute_velocities(model, data, q, qd);
  detail::composite_rigid_body(model, data);
  detail::factor_mass_matrix("compute_forward_dynamics_derivatives", model, data);
  detail::rnea_pass<double>(model, data, q, qd, nullptr, true, data.qdd, true);
  data.qdd = tau - data.qdd;
  detail::solve_mass_matrix(data, data.qdd);
  // D qdd + C qd + G = tau: d qdd = -D^-1 (d tau_ID), d qdd / d tau = D^-1, all 3 nv columns in one solve
  const VecRef<double> qdd(data.qdd);
  detail::inverse_dynamics_derivatives<double>(model, data, q, qd, &qdd, true, true);
  const int nv = model.nv;
  auto& B = data.dqdd_rhs;
  B.leftCols(nv) = -data.dtau_dq;
  B.middleCols(nv, nv) = -data.dtau_dv;
  B.rightCols(nv).setIdentity();
  detail::solve_mass_matrix_rows(data, B);
  data.dqdd_dq = B.leftCols(nv);
  data.dqdd_dv = B.middleCols(nv, nv);
  data.dqdd_dtau = B.rightCols(nv);
}

}  // namespace eom
