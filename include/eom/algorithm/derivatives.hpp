// Partial derivatives of inverse and forward dynamics, analytically: one
// Newton-Euler sweep plus subtree sums, not finite differences (after
// Carpentier and Mansard, "Analytical derivatives of rigid body dynamics
// algorithms", RSS 2018, in eom's world-frame formulation).
//
// Derivatives with respect to q are taken along integrate()'s tangent
// directions: column k is d/de of f(integrate(q, e_k e)) at e = 0, so they
// have nv columns also for free joints (whose v is the body-frame twist).
//
// Every function is a template on the scalar, compiled here for double; the
// bodies are in detail/*derivatives_impl.hpp for other scalars (AutoDiff, the
// codegen tracer), as the tests and `eom codegen` use them.
#pragma once
#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/model/data.hpp"
#include "eom/model/model.hpp"

namespace eom {

/// The partials of tau = ID(q, qd, qdd): data.dtau_dq and data.dtau_dv
/// (nv x nv; d tau / d qdd is D). Also fills data.tau. No allocation.
///
/// With psi_k = v_p x S_k and dpsi_k = a_p x S_k + v_p x psi_k (p the parent
/// of k's link, a including gravity), and over the subtree of the deeper of
/// the two links: Ic (inertia), Mc = 2 Bc (Coriolis factor, as in
/// compute_coriolis_matrix) and F (force),
///   d tau_j / d q_k  = S_j . (Ic dpsi_k + Mc psi_k) [+ S_j . (S_k x* F_k) when j is above k's joint]
///   d tau_j / d qd_k = S_j . (Ic (psi_k + dS_k) + Mc S_k).
template <typename Scalar>
void compute_inverse_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                          const VecRef<Scalar>& qd, const VecRef<Scalar>& qdd);

/// The partials of qdd = FD(q, qd, tau): data.dqdd_dq, data.dqdd_dv and
/// data.dqdd_dtau = D^-1 (nv x nv), from -D^-1 times the inverse dynamics'
/// partials at qdd (the factor of D along the tree). Also fills data.qdd.
/// No allocation.
template <typename Scalar>
void compute_forward_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                          const VecRef<Scalar>& qd, const VecRef<Scalar>& tau);

/// d G / d q (nv x nv) into data.dtau_dq: the inverse dynamics' partial at qd = qdd = 0.
template <typename Scalar>
void compute_gravity_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q);

/// The partials of C(q, qd) qd into data.dtau_dq and data.dtau_dv: the
/// inverse dynamics' at qdd = 0 without gravity.
template <typename Scalar>
void compute_coriolis_vector_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                         const VecRef<Scalar>& qd);

/// The partials of the impact map qd+ = Delta(q, qd-) of compute_impact (same
/// contacts, same restitution e): data.dqd_plus_dq (along integrate()'s
/// tangents) and data.dqd_plus_dqd_minus (nv x nv), and those of the impulse
/// Lambda, data.dimpulse_dq and dimpulse_dqd_minus (ncontact_row x nv, 0 on
/// the rows not closed); compute_impact's results
/// stay in data. Differentiating [D -J^T; J 0] [qd+; Lambda] = [D qd-; -e J qd-]
/// with w = qd+ - qd- and u = qd+ + e qd- held:
///   D dqd+ - J^T dLambda = -d(D w)/dq + d(J^T Lambda)/dq,   J dqd+ = -d(J u)/dq,
/// where d(D w)/dq is the inverse dynamics' partial at qd = 0, qdd = w without
/// gravity, and the contact terms move each point and axis with the twists
/// above it. Solved with compute_impact's factors. No allocation.
template <typename Scalar>
void compute_impact_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                const VecRef<Scalar>& qd_minus, ContactSet closed, const ImpactOptions& options = {});

/// The partials of the constrained dynamics of compute_constrained_dynamics_tau
/// (same contacts held, same Baumgarte gains and anchors): data.dqdd_dq,
/// dqdd_dv, dqdd_dtau (nv x nv) of the accelerations and data.dlambda_dq,
/// dlambda_dv, dlambda_dtau (ncontact_row x nv, 0 on the rows not held) of the
/// contact forces; its results (qdd, contact_force) stay in data. Differentiating
/// [D -J^T; J 0] [qdd; lambda] = [tau - C qd - G; a_c - dJ/dt qd] with qdd and
/// lambda held:
///   D dqdd - J^T dlambda = -d tau_ID / dx + d(J^T lambda)/dq,
///   J dqdd = -d(J qdd + dJ/dt qd)/dx + d a_c / dx,
/// with tau_ID = D qdd + C qd + G the inverse dynamics at the solution, the
/// rows' acceleration partials in data.contact_da_dq, contact_da_dv and
/// d a_c = -kd d(J qd) - kp J dq. One KKT solve per column with the factors
/// compute_constrained_dynamics left. d/du is dqdd_dtau B. No allocation.
template <typename Scalar>
void compute_constrained_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                              const VecRef<Scalar>& qd, const VecRef<Scalar>& tau, ContactSet active,
                                              const ConstraintOptions& options = {});

/// d(J u)/dq of every contact row into data.contact_dJu_dq with u held
/// (after compute_contact_kinematics at q): how the contacts' velocities
/// J(q) qd move with the configuration (u = qd), along integrate()'s
/// tangents. No allocation.
template <typename Scalar>
void compute_contact_velocity_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& u);

extern template void compute_contact_velocity_derivatives(const Model&, Data&, const VecRef<double>&);
extern template void compute_coriolis_vector_derivatives(const Model&, Data&, const VecRef<double>&, const VecRef<double>&);
extern template void compute_inverse_dynamics_derivatives(const Model&, Data&, const VecRef<double>&, const VecRef<double>&,
                                                          const VecRef<double>&);
extern template void compute_gravity_derivatives(const Model&, Data&, const VecRef<double>&);
extern template void compute_forward_dynamics_derivatives(const Model&, Data&, const VecRef<double>&, const VecRef<double>&,
                                                          const VecRef<double>&);
extern template void compute_impact_derivatives(const Model&, Data&, const VecRef<double>&, const VecRef<double>&, ContactSet,
                                                const ImpactOptions&);
extern template void compute_constrained_dynamics_derivatives(const Model&, Data&, const VecRef<double>&,
                                                              const VecRef<double>&, const VecRef<double>&, ContactSet,
                                                              const ConstraintOptions&);

}  // namespace eom
