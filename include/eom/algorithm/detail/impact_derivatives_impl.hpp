// Template body of the impact map's partials (derivatives.hpp), included only
// by src/algorithm/*.cpp (and by tests of other scalars): compute_impact, then
// the KKT system for all nv columns at once with the factors it left (D along
// the tree, J D^-1 J^T; detail::solve_contact_kkt_columns).
#pragma once

#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_derivatives_impl.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"

namespace eom {

template <typename Scalar>
void compute_impact_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                const VecRef<Scalar>& qd_minus, ContactSet closed, const ImpactOptions& options) {
  compute_impact(model, data, q, qd_minus, closed, options);  // J, Lambda, qd+ and the factors
  const int nv = model.nv;
  const Scalar e = options.restitution;
  const int m = detail::active_rows(model, closed);
  const auto row_of = [&](int a) { return data.active_row[static_cast<std::size_t>(a)]; };
  MatX<Scalar>& X = data.derivative_scratch;  // columns: w, u, a zero
  X.col(0) = data.qd_plus - qd_minus;
  X.col(1) = data.qd_plus + e * qd_minus;
  X.col(2).setZero();
  // right-hand sides: R1 = -d(D w)/dq + d(J^T Lambda)/dq, R2 = -d(J u)/dq
  const VecRef<Scalar> zero(X.col(2)), w(X.col(0)), u(X.col(1));
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, zero, &w, false);
  data.dqd_plus_dq = -data.dtau_dq;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!closed.contains(c)) continue;
    detail::add_contact_force_partials(model, data, c, data.contact_impulse, data.dqd_plus_dq);
    detail::contact_velocity_partials(model, data, c, u);
  }
  auto R1 = data.dqdd_rhs.leftCols(nv);
  auto R2 = data.dlambda_rhs.topLeftCorner(m, nv);
  R1 = data.dqd_plus_dq;
  for (int a = 0; a < m; ++a) R2.row(a) = -data.contact_dJu_dq.row(row_of(a));
  detail::solve_contact_kkt_columns(data, m, R1, R2);
  data.dqd_plus_dq = R1;
  // the solve leaves the impulse's block in R2
  data.dimpulse_dq.setZero();
  data.dimpulse_dqd_minus.setZero();
  for (int a = 0; a < m; ++a) data.dimpulse_dq.row(row_of(a)) = R2.row(a);
  // d qd+ / d qd- = I - (1 + e) D^-1 J^T (J D^-1 J^T)^-1 J: linear in qd- (D^-1 J^T is there from the solve above)
  data.dqd_plus_dqd_minus.setIdentity();
  if (m > 0) {
    for (int a = 0; a < m; ++a) R2.row(a) = data.contact_J.row(row_of(a));
    const auto L = data.contact_inverse_inertia.topLeftCorner(m, m).template triangularView<Eigen::Lower>();
    L.solveInPlace(R2);
    L.transpose().solveInPlace(R2);
    data.dqd_plus_dqd_minus.noalias() -= (Scalar(1) + e) * data.contact_Dinv_Jt.leftCols(m) * R2;
    // Lambda = -(1 + e) (J D^-1 J^T)^-1 J qd-: linear in qd- too
    for (int a = 0; a < m; ++a) data.dimpulse_dqd_minus.row(row_of(a)) = -(Scalar(1) + e) * R2.row(a);
  }
}

template <typename Scalar>
void compute_contact_velocity_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& u) {
  detail::check_size("compute_contact_velocity_derivatives", "u", u.size(), "nv", model.nv);
  for (int c = 0; c < model.ncontact; ++c) detail::contact_velocity_partials(model, data, c, u);
}

}  // namespace eom

// Explicit instantiation for a scalar S.

#define EOM_INSTANTIATE_IMPACT_DERIVATIVES(S)                                                                     \
  template void compute_impact_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, const VecRef<S>&, \
                                           ContactSet, const ImpactOptions&);                                    \
  template void compute_contact_velocity_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
