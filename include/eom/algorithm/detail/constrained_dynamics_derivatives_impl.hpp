// Template body of the constrained dynamics' partials (derivatives.hpp),
// included only by src/algorithm/*.cpp (and by tests of other scalars):
// compute_constrained_dynamics_tau, the inverse dynamics' partials at its qdd,
// the contact terms, then the KKT system for all 3 nv right-hand sides at once
// with the factors the dynamics left (detail::solve_contact_kkt_columns).
#pragma once

#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_derivatives_impl.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"

namespace eom {

template <typename Scalar>
void compute_constrained_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                              const VecRef<Scalar>& qd, const VecRef<Scalar>& tau, ContactSet active,
                                              const ConstraintOptions& options) {
  // checked here too, so that a wrong size names this function, not the one it calls
  constexpr const char* kName = "compute_constrained_dynamics_derivatives";
  detail::check_size(kName, "q", q.size(), "nq", model.nq);
  detail::check_size(kName, "qd", qd.size(), "nv", model.nv);
  detail::check_size(kName, "tau", tau.size(), "nv", model.nv);
  compute_constrained_dynamics_tau(model, data, q, qd, tau, active, options);  // qdd, lambda, J and the factors
  const int nv = model.nv;
  const int m = detail::active_rows(model, active);
  const auto row_of = [&](int a) { return data.active_row[static_cast<std::size_t>(a)]; };
  const VecRef<Scalar> qdd(data.qdd);  // the sweep below writes data.tau, never qdd
  // the velocities are those compute_contact_kinematics left at (q, qd)
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, qd, &qdd, true, true);
  // R1 = [-dtau_ID/dq + d(J^T lambda)/dq, -dtau_ID/dqd, I]
  auto& R1 = data.dqdd_rhs;
  data.dqdd_dq = -data.dtau_dq;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!active.contains(c)) continue;
    detail::add_contact_force_partials(model, data, c, data.contact_force, data.dqdd_dq);
    detail::contact_acceleration_partials(model, data, c, qd, qdd);
  }
  R1.leftCols(nv) = data.dqdd_dq;
  R1.middleCols(nv, nv) = -data.dtau_dv;
  R1.rightCols(nv).setIdentity();
  // R2 = [-d(J qdd + dJ/dt qd)/dq + d a_c/dq, ... /dqd, 0] on the held rows
  const Scalar kp(options.baumgarte_kp), kd(options.baumgarte_kd);
  auto R2 = data.dlambda_rhs.topRows(m);
  for (int a = 0; a < m; ++a) {
    const int row = row_of(a);
    R2.row(a).head(nv) = -data.contact_da_dq.row(row) - kd * data.contact_dJu_dq.row(row) - kp * data.contact_J.row(row);
    R2.row(a).segment(nv, nv) = -data.contact_da_dv.row(row) - kd * data.contact_J.row(row);
    R2.row(a).tail(nv).setZero();
  }
  detail::solve_contact_kkt_columns(data, m, R1, R2);
  data.dqdd_dq = R1.leftCols(nv);
  data.dqdd_dv = R1.middleCols(nv, nv);
  data.dqdd_dtau = R1.rightCols(nv);
  data.dlambda_dq.setZero();
  data.dlambda_dv.setZero();
  data.dlambda_dtau.setZero();
  for (int a = 0; a < m; ++a) {
    const int row = row_of(a);
    data.dlambda_dq.row(row) = R2.row(a).head(nv);
    data.dlambda_dv.row(row) = R2.row(a).segment(nv, nv);
    data.dlambda_dtau.row(row) = R2.row(a).tail(nv);
  }
}

}  // namespace eom

// Explicit instantiation for a scalar S.
#define EOM_INSTANTIATE_CONSTRAINED_DYNAMICS_DERIVATIVES(S)                                                                 \
  template void compute_constrained_dynamics_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, const VecRef<S>&, \
                                                         const VecRef<S>&, ContactSet, const ConstraintOptions&);
