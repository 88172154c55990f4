// The impact map's partials (derivatives.hpp): compute_impact, then one KKT
// solve per column with the factors it left (D along the tree, J D^-1 J^T).
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_derivatives.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"

namespace eom {

void compute_impact_derivatives(const Model& model, Data& data, const VecRef<double>& q, const VecRef<double>& qd_minus,
                                ContactSet closed, const ImpactOptions& options) {
  compute_impact(model, data, q, qd_minus, closed, options);  // J, Lambda, qd+ and the factors
  const int nv = model.nv;
  const double e = options.restitution;
  const int m = detail::active_rows(model, closed);
  const auto row_of = [&](int a) { return data.active_row[static_cast<std::size_t>(a)]; };
  MatX<double>& X = data.derivative_scratch;  // columns: w, u, a zero, a work vector
  X.col(0) = data.qd_plus - qd_minus;
  X.col(1) = data.qd_plus + e * qd_minus;
  X.col(2).setZero();
  // d qd+ / d qd- = I - (1 + e) D^-1 J^T (J D^-1 J^T)^-1 J: linear in qd-
  for (int k = 0; k < nv; ++k) {
    for (int a = 0; a < m; ++a) data.contact_rhs[a] = -(1 + e) * data.contact_J(row_of(a), k);
    detail::solve_contact_system(data, m);
    auto x = data.dqd_plus_dqd_minus.col(k);
    x.setZero();
    detail::solve_with_contact_forces(data, m, x);
    x[k] += 1;
  }
  // right-hand sides: R1 = -d(D w)/dq + d(J^T Lambda)/dq into dqd_plus_dq, R2 = -d(J u)/dq
  const VecRef<double> zero(X.col(2)), w(X.col(0)), u(X.col(1));
  detail::inverse_dynamics_derivatives<double>(model, data, q, zero, &w, false);
  MatX<double>& R1 = data.dqd_plus_dq;
  R1 = -data.dtau_dq;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!closed.contains(c)) continue;
    detail::add_contact_force_partials(model, data, c, data.contact_impulse, R1);
    detail::contact_velocity_partials(model, data, c, u);
  }
  for (int k = 0; k < nv; ++k) {
    for (int a = 0; a < m; ++a) data.contact_rhs[a] = -data.contact_dJu_dq(row_of(a), k);
    detail::solve_contact_kkt(data, m, R1.col(k), X.col(3));
  }
}

}  // namespace eom
