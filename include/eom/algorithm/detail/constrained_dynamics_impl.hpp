// Template bodies of constrained_dynamics.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include <cmath>

#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/algorithm/detail/contact_impl.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"

namespace eom {

template <typename Scalar>
const VecX<Scalar>& compute_constrained_dynamics_tau(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                     const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                                                     const VecRef<Scalar>& tau, ContactSet active,
                                                     const ConstraintOptions& options) {
  constexpr const char* kFunction = "compute_constrained_dynamics";
  detail::check_size(kFunction, "tau", tau.size(), "nv", model.nv);
  detail::check_contacts(kFunction, model, data, active);
  // one kinematics pass feeds the contacts, CRBA and the bias forces
  compute_contact_kinematics(model, data, q, qd);
  detail::composite_rigid_body(model, data);
  detail::rnea_pass<Scalar>(model, data, q, qd, nullptr, true, data.rhs, true);
  data.rhs = tau - data.rhs;  // tau - C qd - G
  const int m = detail::factor_contact_system(kFunction, model, data, active);
  // the rows' acceleration without contact forces, J D^-1 (tau - C qd - G) + dJ/dt qd,
  // and the forces that bring it to the target
  if (m > 0) {
    data.qdd = data.rhs;
    detail::project_on_contacts(data, m, data.qdd);
  }
  const bool position = options.baumgarte_kp != 0, velocity = options.baumgarte_kd != 0;
  for (int a = 0; a < m; ++a) {
    const int row = data.active_row[static_cast<std::size_t>(a)];
    Scalar target = Scalar(0);
    if (velocity || position) {
      const int c = model.contact_of_row(row);
      const int axis = row - model.contact_row[c];
      if (velocity) target -= Scalar(options.baumgarte_kd) * data.contact_v_W(axis, c);
      if (position) {
        const Scalar anchor = data.contact_anchor_W(axis, c);
        if constexpr (detail::is_comparable_v<Scalar>) {
          using std::abs;  // and the scalar's own, by argument-dependent lookup
          if (!(abs(anchor) < std::numeric_limits<double>::infinity())) {
            throw ArgumentError(std::string(kFunction) + ": contact '" + model.contact_name[c] +
                                "' has no anchor for Baumgarte stabilisation (call anchor_contacts)");
          }
        }
        target -= Scalar(options.baumgarte_kp) * (data.contact_p_W(axis, c) - anchor);
      }
    }
    data.contact_rhs[a] = target - data.contact_Jdqd[row] - data.contact_rhs[a];
  }
  detail::solve_contact_system(data, m);
  // qdd = D^-1 (tau - C qd - G + J^T lambda): one more solve
  data.contact_force.setZero();
  for (int a = 0; a < m; ++a) data.contact_force[data.active_row[static_cast<std::size_t>(a)]] = data.contact_rhs[a];
  data.qdd = data.rhs;
  detail::solve_with_contact_forces(data, m, data.qdd);
  return data.qdd;
}

template <typename Scalar>
const VecX<Scalar>& compute_constrained_dynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                 const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                                                 const VecRef<Scalar>& u, ContactSet active,
                                                 const ConstraintOptions& options) {
  detail::check_size("compute_constrained_dynamics", "u", u.size(), "nu", model.nu);
  data.tau.noalias() = model.input_matrix * u;
  return compute_constrained_dynamics_tau(model, data, q, qd, data.tau, active, options);
}

template <typename Scalar>
const MatX<Scalar>& compute_constrained_input_response(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, ContactSet active) {
  detail::check_contacts("compute_constrained_input_response", model, data, active);
  const int m = detail::active_rows(model, active);
  data.contact_force_du.setZero();
  for (int i = 0; i < model.nu; ++i) {
    // the KKT system with r1 = b_i, r2 = 0: lambda_i = -(J D^-1 J^T)^-1 J D^-1 b_i, then D^-1 (b_i + J^T lambda_i)
    auto column = data.qdd_du.col(i);
    column = model.input_matrix.col(i);
    data.contact_rhs.head(m).setZero();
    detail::solve_contact_kkt(data, m, column, data.rhs);
    for (int a = 0; a < m; ++a) data.contact_force_du(data.active_row[static_cast<std::size_t>(a)], i) = data.contact_rhs[a];
  }
  return data.qdd_du;
}

}  // namespace eom

#define EOM_INSTANTIATE_CONSTRAINED_DYNAMICS(S)                                                            \
  template const MatX<S>& compute_constrained_input_response(const ModelTpl<S>&, DataTpl<S>&, ContactSet); \
  template const VecX<S>& compute_constrained_dynamics_tau(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, \
                                                           const VecRef<S>&, const VecRef<S>&, ContactSet,    \
                                                           const ConstraintOptions&);                         \
  template const VecX<S>& compute_constrained_dynamics(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,     \
                                                       const VecRef<S>&, const VecRef<S>&, ContactSet,        \
                                                       const ConstraintOptions&);
