// The workspace an algorithm writes into. Built once from a Model; after that
// no algorithm allocates.
#pragma once

#include <vector>

#include "eom/model/model.hpp"
#include "eom/spatial/body_inertia.hpp"
#include "eom/spatial/coriolis_factor.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// Everything the algorithms compute, sized for one model. All spatial
/// quantities are expressed in the world frame W and taken about W's origin.
template <typename Scalar>
struct DataTpl {
  explicit DataTpl(const ModelTpl<Scalar>& model);

  // kinematics (compute_forward_kinematics)
  std::vector<Mat3<Scalar>> link_R_WL;  // orientation of link frame L in W    (nlink)
  std::vector<Vec3<Scalar>> link_p_WL;  // origin of link frame L in W, m      (nlink)
  std::vector<Vec3<Scalar>> link_com_W; // centre of mass in W, m              (nlink)
  Mat6X<Scalar> joint_S_W;              // motion axis (unit twist) of each velocity, columns (6 x nv)
  std::vector<BodyInertia<Scalar>> link_I_W;  // spatial inertia of the link   (nlink)
  Mat3X<Scalar> P;                      // CoM of each body (model.body_link), columns (3 x nbody)
  VecX<Scalar> joint_cos, joint_sin;    // of each revolute joint's angle; per link, one spare to pair them (nlink rounded up to even)

  // velocities (compute_velocities)
  std::vector<Vec6<Scalar>> link_v_W;       // spatial velocity of link      (nlink)
  std::vector<Vec3<Scalar>> link_com_vel_W; // velocity of the CoM, m/s      (nlink)
  Mat6X<Scalar> joint_dS_W;                 // time derivative of joint_S_W  (6 x nv)
  Mat3X<Scalar> Pdot;                       // CoM velocity of each body, columns (3 x nbody)

  // the closed forms' mass matrix (compute_mass_matrix for symbolic scalars):
  // each root joint held at zero and each root's subtree in that root link's
  // frame R, a rigid motion that D does not see. Scratch in R, never the world's
  std::vector<Mat3<Scalar>> link_R_RL;  // orientation of link frame L in its root link's frame R (nlink)
  std::vector<Vec3<Scalar>> link_p_RL;  // origin of L in R, m                  (nlink)
  Mat6X<Scalar> joint_S_R;              // joint_S_W's axes about R's origin     (6 x nv)
  std::vector<BodyInertia<Scalar>> link_I_R, composite_I_R;  // link_I_W, composite_I_W in R (nlink)

  // inertias and recursions
  std::vector<BodyInertia<Scalar>> composite_I_W; // inertia of the subtree rooted at link (nlink)
  std::vector<CoriolisFactor<Scalar>> composite_B_W; // Coriolis factor of the subtree (nlink)
  std::vector<Vec6<Scalar>> link_a_W;      // spatial acceleration (RNEA)           (nlink)
  std::vector<Vec6<Scalar>> link_f_W;      // force transmitted by the joint (RNEA) (nlink)
  // articulated-body algorithm (forward dynamics), numeric scalars
  std::vector<Mat6<Scalar>> articulated_I_W; // articulated inertia of the subtree     (nlink)
  std::vector<Vec6<Scalar>> articulated_p_W; // its bias force                         (nlink)
  std::vector<Vec6<Scalar>> link_c_W;        // velocity-product acceleration dS qd    (nlink)
  std::vector<Mat6<Scalar>> joint_Dinv;      // (S^T IA S)^-1, top-left nv_j x nv_j    (nlink)
  Mat6X<Scalar> joint_U_W;                   // IA S, one column per velocity          (6 x nv)
  VecX<Scalar> joint_u;                      // tau - S^T p, per velocity              (nv)
  std::vector<Scalar> subtree_mass;        // kg                                    (nlink)
  std::vector<Vec3<Scalar>> subtree_mass_com; // sum of m c over the subtree, kg m  (nlink)

  // derivatives (algorithm/derivatives.hpp), along integrate()'s tangent directions for q
  Mat6X<Scalar> joint_psi_W;   // v_parent x S of each velocity           (6 x nv)
  Mat6X<Scalar> joint_dpsi_W;  // a_parent x S + v_parent x psi           (6 x nv)
  MatX<Scalar> dtau_dq, dtau_dv;               // inverse dynamics          (nv x nv)
  MatX<Scalar> dqdd_dq, dqdd_dv, dqdd_dtau;    // forward dynamics          (nv x nv)
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dqdd_rhs;  // their solve (nv x 3 nv)
  MatX<Scalar> dqd_plus_dq, dqd_plus_dqd_minus;  // impact map (compute_impact_derivatives) (nv x nv)
  MatX<Scalar> dimpulse_dq, dimpulse_dqd_minus;  // of its impulse Lambda, 0 on rows not closed (ncontact_row x nv)
  MatX<Scalar> contact_dJu_dq;                   // d(J u)/dq of the impact's u, or of qd (ncontact_row x nv)
  // constrained dynamics (compute_constrained_dynamics_derivatives): dqdd_* above, and
  MatX<Scalar> dlambda_dq, dlambda_dv, dlambda_dtau;  // of the contact forces, 0 on inactive rows (ncontact_row x nv)
  MatX<Scalar> contact_da_dq, contact_da_dv;          // of the rows' acceleration J qdd + dJ/dt qd (ncontact_row x nv)
  MatX<Scalar> dlambda_rhs;                           // their solve: the rows' side, then dlambda (ncontact_row x 3 nv)
  MatX<Scalar> contact_Dinv_Jt;                       // D^-1 J^T of the held rows             (nv x ncontact_row)
  MatX<Scalar> derivative_scratch;               // (nv x 4)
  // energies
  Scalar T = Scalar(0);  // kinetic energy, J
  Scalar U = Scalar(0);  // potential energy, J (zero at the world origin)

  // equations of motion D(q) qdd + C(q, qd) qd + G(q) = B u
  MatX<Scalar> D;    // mass matrix                               (nv x nv)
  MatX<Scalar> C;    // Coriolis matrix, Christoffel symbols      (nv x nv)
  VecX<Scalar> Cqd;  // C(q, qd) qd                               (nv)
  VecX<Scalar> G;    // gravity vector dU/dq                      (nv)
  VecX<Scalar> tau;  // inverse dynamics D qdd + C qd + G         (nv)
  VecX<Scalar> qdd;  // forward dynamics                          (nv)
  Mat6X<Scalar> J;   // last Jacobian computed, [linear; angular] (6 x nv)

  // contacts (compute_contact_kinematics): every contact of the model, rows
  // stacked as model.contact_row says
  Mat3X<Scalar> contact_p_W;  // position of each contact point, m        (3 x ncontact)
  Mat3X<Scalar> contact_v_W;  // its velocity, m/s                        (3 x ncontact)
  MatX<Scalar> contact_J;     // Jacobian of the constrained rows         (ncontact_row x nv)
  VecX<Scalar> contact_Jdqd;  // dJ/dt qd: the rows' acceleration at qdd = 0 (ncontact_row)
  // constrained dynamics and impacts: rows of contacts that are not active are 0
  VecX<Scalar> contact_force;    // lambda, N: D qdd + C qd + G = B u + J^T lambda (ncontact_row)
  VecX<Scalar> contact_impulse;  // Lambda, N s: D (qd+ - qd-) = J^T Lambda (ncontact_row)
  MatX<Scalar> qdd_du;           // dqdd/du with the contacts held (compute_constrained_input_response) (nv x nu)
  MatX<Scalar> contact_force_du; // dlambda/du with them held, the same call: lambda(u) = lambda(0) + this u (ncontact_row x nu)
  VecX<Scalar> qd_plus;          // velocity just after the impact (compute_impact)  (nv)
  VecX<Scalar> contact_v_plus;   // J qd+: every contact row's velocity after it     (ncontact_row)
  VecX<Scalar> reset_q, reset_qd;  // state after impact and relabel (compute_reset) (nq, nv)
  Mat3X<Scalar> contact_anchor_W;  // where Baumgarte stabilisation holds each point; NaN until anchor_contacts (3 x ncontact)

  // the tree among velocities, from the model: velocity_parent[k] is the
  // velocity next above k on the way to the world (-1 at the top);
  // velocity_tree_order lists the velocities parents first
  std::vector<int> velocity_parent;      // (nv)
  std::vector<int> velocity_free_root;   // the last velocity of the free root joint above k, or -1 (nv)
  std::vector<int> link_free_root;       // the free root link at or above each link, or -1 (nlink)
  std::vector<int> velocity_tree_order;  // (nv)

  // scratch
  VecX<Scalar> rhs;       // B u - C qd - G (nv)
  MatX<Scalar> D_factor;  // D = L^T diag L, factored in place along the tree (forward dynamics)
  // contact solves: the active rows, diag^-1/2 L^-T J^T (D = L^T diag L) and
  // J D^-1 J^T for them (first m used)
  std::vector<int> active_row;     // (ncontact_row)
  MatX<Scalar> contact_Y;          // (nv x ncontact_row)
  MatX<Scalar> contact_inverse_inertia;  // J D^-1 J^T, factored in place (ncontact_row x ncontact_row)
  VecX<Scalar> contact_rhs;        // (ncontact_row)
  VecX<Scalar> scratch_v;          // (nv)
};

using Data = DataTpl<double>;

extern template struct DataTpl<double>;

}  // namespace eom
