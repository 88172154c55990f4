// Template bodies of impact.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/detail/contact_impl.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"
#include "eom/algorithm/impact.hpp"

namespace eom {

template <typename Scalar>
const VecX<Scalar>& compute_impact(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                   const VecRef<Scalar>& qd_minus, ContactSet closed, const ImpactOptions& options) {
  constexpr const char* kFunction = "compute_impact";
  detail::check_size(kFunction, "qd_minus", qd_minus.size(), "nv", model.nv);
  detail::check_contacts(kFunction, model, data, closed);
  if (!(options.restitution >= 0 && options.restitution <= 1)) {
    throw ArgumentError(std::string(kFunction) + ": restitution must be in [0, 1], got " + std::to_string(options.restitution));
  }
  compute_contact_kinematics(model, data, q, qd_minus);  // J, and the velocities before
  detail::composite_rigid_body(model, data);
  const int m = detail::factor_contact_system(kFunction, model, data, closed);
  // Lambda = -(1 + e) (J D^-1 J^T)^-1 J qd-,  qd+ = qd- + D^-1 J^T Lambda
  const Scalar scale = -(Scalar(1) + Scalar(options.restitution));
  for (int a = 0; a < m; ++a) {
    data.contact_rhs[a] = scale * data.contact_J.row(data.active_row[static_cast<std::size_t>(a)]).dot(qd_minus);
  }
  detail::solve_contact_system(data, m);
  data.contact_impulse.setZero();
  for (int a = 0; a < m; ++a) data.contact_impulse[data.active_row[static_cast<std::size_t>(a)]] = data.contact_rhs[a];
  data.qd_plus.setZero();
  detail::solve_with_contact_forces(data, m, data.qd_plus);
  data.qd_plus += qd_minus;
  data.contact_v_plus.noalias() = data.contact_J * data.qd_plus;
  return data.qd_plus;
}

}  // namespace eom

#define EOM_INSTANTIATE_IMPACT(S)                                                                          \
  template const VecX<S>& compute_impact(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, const VecRef<S>&, \
                                         ContactSet, const ImpactOptions&);
