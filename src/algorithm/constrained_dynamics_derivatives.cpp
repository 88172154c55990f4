// The constrained dynamics' partials (derivatives.hpp): compute_constrained_
// dynamics_tau, the inverse dynamics' partials at its qdd, the contact terms,
// then one KKT solve per column with the factors it left.
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_derivatives.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"

namespace eom {

void compute_constrained_dynamics_derivatives(const Model& model, Data& data, const VecRef<double>& q,
                                              const VecRef<double>& qd, const VecRef<double>& tau, ContactSet active,
                                              const ConstraintOptions& options) {
  compute_constrained_dynamics_tau(model, data, q, qd, tau, active, options);  // qdd, lambda, J and the factors
  const int nv = model.nv;
  const int m = detail::active_rows(model, active);
  const auto row_of = [&](int a) { return data.active_row[static_cast<std::size_t>(a)]; };
  MatX<double>& X = data.derivative_scratch;  // columns: qdd, a work vector
  X.col(0) = data.qdd;
  const VecRef<double> qdd(X.col(0));
  // the velocities are those compute_contact_kinematics left at (q, qd)
  detail::inverse_dynamics_derivatives<double>(model, data, q, qd, &qdd, true, true);
  data.dqdd_dq = -data.dtau_dq;
  data.dqdd_dv = -data.dtau_dv;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!active.contains(c)) continue;
    detail::add_contact_force_partials(model, data, c, data.contact_force, data.dqdd_dq);
    detail::contact_acceleration_partials(model, data, c, qd, qdd);
  }
  const double kp = options.baumgarte_kp, kd = options.baumgarte_kd;
  data.dlambda_dq.setZero();
  data.dlambda_dv.setZero();
  data.dlambda_dtau.setZero();
  const auto solve = [&](auto&& x, MatX<double>& dlambda, int k) {
    detail::solve_contact_kkt(data, m, x, X.col(1));
    for (int a = 0; a < m; ++a) dlambda(row_of(a), k) = data.contact_rhs[a];
  };
  for (int k = 0; k < nv; ++k) {
    for (int a = 0; a < m; ++a) {
      const int row = row_of(a);
      data.contact_rhs[a] = -data.contact_da_dq(row, k) - kd * data.contact_dJu_dq(row, k) - kp * data.contact_J(row, k);
    }
    solve(data.dqdd_dq.col(k), data.dlambda_dq, k);
    for (int a = 0; a < m; ++a) {
      const int row = row_of(a);
      data.contact_rhs[a] = -data.contact_da_dv(row, k) - kd * data.contact_J(row, k);
    }
    solve(data.dqdd_dv.col(k), data.dlambda_dv, k);
    auto e_k = data.dqdd_dtau.col(k);
    e_k.setZero();
    e_k[k] = 1;
    data.contact_rhs.head(m).setZero();
    solve(e_k, data.dlambda_dtau, k);
  }
}

}  // namespace eom
