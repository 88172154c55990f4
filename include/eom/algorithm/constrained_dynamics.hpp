// Forward dynamics with contacts held: the accelerations and contact forces of
//   D qdd + C qd + G = tau + J^T lambda,   J qdd + dJ/dt qd = a_c
// (a_c = 0, or Baumgarte's -kd J qd - kp (p - p_anchor)).
#pragma once

#include "eom/algorithm/contact.hpp"

namespace eom {

/// Baumgarte stabilisation of the held contacts: the constraint rows
/// accelerate by -kd v - kp (p - anchor) instead of 0, so drift of a
/// simulation decays (kd = 2 w, kp = w^2 for a critically damped rate w).
/// The anchors are data.contact_anchor_W (anchor_contacts sets them).
struct ConstraintOptions {
  double baumgarte_kp = 0;  // 1/s^2
  double baumgarte_kd = 0;  // 1/s
};

/// Constrained forward dynamics with the contacts in `active` held, from the
/// KKT system [D -J^T; J 0] [qdd; lambda] = [tau - C qd - G; a_c - dJ/dt qd],
/// solved through the tree-sparse factor of D and the contact-space inverse
/// inertia J D^-1 J^T (Featherstone 2008, sec. 8.1): CRBA, one LTDL, m
/// sparse solves and an m x m Cholesky, for m held rows. No allocation.
///
/// \param[in] tau generalized forces (dim model.nv)
/// \return data.qdd (nv); data.contact_force holds lambda (N) on the active
/// rows, 0 elsewhere; data.contact_J, contact_Jdqd as compute_contact_kinematics.
/// Throws ArgumentError when D is singular or the active contacts' Jacobian
/// loses rank (naming the redundant contact).
template <typename Scalar>
const VecX<Scalar>& compute_constrained_dynamics_tau(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                     const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                                                     const VecRef<Scalar>& tau, ContactSet active,
                                                     const ConstraintOptions& options = {});

/// The same with inputs u (dim model.nu), tau = B u.
template <typename Scalar>
const VecX<Scalar>& compute_constrained_dynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                 const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                                                 const VecRef<Scalar>& u, ContactSet active,
                                                 const ConstraintOptions& options = {});

/// After compute_constrained_dynamics[_tau] with the same `active` contacts at
/// the same state: how the accelerations respond to the inputs,
///   dqdd/du = (D^-1 - D^-1 J^T (J D^-1 J^T)^-1 J D^-1) B,
/// from the factors already there (the constrained dynamics are affine in u:
/// qdd(u) = qdd(0) + dqdd/du u) — nu solves, no new factorisation. What
/// input-output linearisation needs. Into data.qdd_du (nv x nu), and the
/// contact forces' response into data.contact_force_du (ncontact_row x nu:
/// lambda(u) = lambda(0) + dlambda/du u, 0 on rows not held); overwrites
/// the scratch data.rhs and data.contact_rhs. No allocation.
template <typename Scalar>
const MatX<Scalar>& compute_constrained_input_response(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, ContactSet active);

extern template const MatX<double>& compute_constrained_input_response(const Model&, Data&, ContactSet);
extern template const VecX<double>& compute_constrained_dynamics_tau(const Model&, Data&, const VecRef<double>&,
                                                                     const VecRef<double>&, const VecRef<double>&,
                                                                     ContactSet, const ConstraintOptions&);
extern template const VecX<double>& compute_constrained_dynamics(const Model&, Data&, const VecRef<double>&,
                                                                 const VecRef<double>&, const VecRef<double>&,
                                                                 ContactSet, const ConstraintOptions&);

}  // namespace eom
