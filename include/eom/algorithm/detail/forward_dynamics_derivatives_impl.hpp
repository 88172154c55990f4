// Template body of compute_forward_dynamics_derivatives (derivatives.hpp), and
// the forward dynamics it differentiates in the form it needs: D along the
// tree, its factor and two sparse solves. Included only by src/*.cpp (and by
// tests of other scalars); `eom codegen` traces both.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_factor_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"

namespace eom {

namespace detail {

// qdd = D^-1 (tau - C qd - G) into data.qdd, leaving the velocities, D and its
// factor in data (what the partials reuse). The articulated-body algorithm
// (compute_forward_dynamics) is faster for double; this form has no 6 x 6
// inverses, so a traced scalar unrolls it along the tree's sparsity.
template <typename Scalar>
void forward_dynamics_by_factor(const char* function, const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                const VecRef<Scalar>& q, const VecRef<Scalar>& qd, const VecRef<Scalar>& tau) {
  check_size(function, "tau", tau.size(), "nv", model.nv);
  compute_velocities(model, data, q, qd);
  composite_rigid_body(model, data);
  factor_mass_matrix(function, model, data);
  rnea_pass<Scalar>(model, data, q, qd, nullptr, true, data.qdd, true);
  data.qdd = tau - data.qdd;
  solve_mass_matrix(data, data.qdd);
}

}  // namespace detail

template <typename Scalar>
void compute_forward_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                          const VecRef<Scalar>& qd, const VecRef<Scalar>& tau) {
  detail::forward_dynamics_by_factor("compute_forward_dynamics_derivatives", model, data, q, qd, tau);
  // D qdd + C qd + G = tau: d qdd = -D^-1 (d tau_ID), d qdd / d tau = D^-1, all 3 nv columns in one solve
  const VecRef<Scalar> qdd(data.qdd);
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, qd, &qdd, true, true);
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

// Explicit instantiation for a scalar S.
#define EOM_INSTANTIATE_FORWARD_DYNAMICS_DERIVATIVES(S)                                                                  \
  template void compute_forward_dynamics_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, const VecRef<S>&, \
                                                     const VecRef<S>&);
