// Internal: the member definitions of DataTpl, for explicit instantiation
// (double in src/model, the symbolic scalar in src/symbolic).
#pragma once

#include <limits>

#include "eom/model/data.hpp"

namespace eom {

template <typename Scalar>
DataTpl<Scalar>::DataTpl(const ModelTpl<Scalar>& model)
    : link_R_WL(model.nlink, Mat3<Scalar>::Identity()),
      link_p_WL(model.nlink, Vec3<Scalar>::Zero()),
      link_com_W(model.nlink, Vec3<Scalar>::Zero()),
      joint_S_W(Mat6X<Scalar>::Zero(6, model.nv)),
      link_I_W(model.nlink),
      P(Mat3X<Scalar>::Zero(3, static_cast<Eigen::Index>(model.body_link.size()))),
      joint_cos(VecX<Scalar>::Ones((model.nlink + 1) / 2 * 2)),
      joint_sin(VecX<Scalar>::Zero((model.nlink + 1) / 2 * 2)),
      link_v_W(model.nlink, Vec6<Scalar>::Zero()),
      link_com_vel_W(model.nlink, Vec3<Scalar>::Zero()),
      joint_dS_W(Mat6X<Scalar>::Zero(6, model.nv)),
      Pdot(Mat3X<Scalar>::Zero(3, static_cast<Eigen::Index>(model.body_link.size()))),
      link_R_RL(model.nlink, Mat3<Scalar>::Identity()),
      link_p_RL(model.nlink, Vec3<Scalar>::Zero()),
      joint_S_R(Mat6X<Scalar>::Zero(6, model.nv)),
      link_I_R(model.nlink),
      composite_I_R(model.nlink),
      composite_I_W(model.nlink),
      composite_B_W(model.nlink),
      link_a_W(model.nlink, Vec6<Scalar>::Zero()),
      link_f_W(model.nlink, Vec6<Scalar>::Zero()),
      articulated_I_W(model.nlink, Mat6<Scalar>::Zero()),
      articulated_p_W(model.nlink, Vec6<Scalar>::Zero()),
      link_c_W(model.nlink, Vec6<Scalar>::Zero()),
      joint_Dinv(model.nlink, Mat6<Scalar>::Zero()),
      joint_U_W(Mat6X<Scalar>::Zero(6, model.nv)),
      joint_u(VecX<Scalar>::Zero(model.nv)),
      subtree_mass(model.nlink, Scalar(0)),
      subtree_mass_com(model.nlink, Vec3<Scalar>::Zero()),
      joint_psi_W(Mat6X<Scalar>::Zero(6, model.nv)),
      joint_dpsi_W(Mat6X<Scalar>::Zero(6, model.nv)),
      dtau_dq(MatX<Scalar>::Zero(model.nv, model.nv)),
      dtau_dv(MatX<Scalar>::Zero(model.nv, model.nv)),
      dqdd_dq(MatX<Scalar>::Zero(model.nv, model.nv)),
      dqdd_dv(MatX<Scalar>::Zero(model.nv, model.nv)),
      dqdd_dtau(MatX<Scalar>::Zero(model.nv, model.nv)),
      dqdd_rhs(MatX<Scalar>::Zero(model.nv, 3 * model.nv)),
      dqd_plus_dq(MatX<Scalar>::Zero(model.nv, model.nv)),
      dqd_plus_dqd_minus(MatX<Scalar>::Zero(model.nv, model.nv)),
      dimpulse_dq(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      dimpulse_dqd_minus(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      contact_dJu_dq(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      dlambda_dq(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      dlambda_dv(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      dlambda_dtau(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      contact_da_dq(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      contact_da_dv(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      dlambda_rhs(MatX<Scalar>::Zero(model.ncontact_row, 3 * model.nv)),
      contact_Dinv_Jt(MatX<Scalar>::Zero(model.nv, model.ncontact_row)),
      derivative_scratch(MatX<Scalar>::Zero(model.nv, 4)),
      D(MatX<Scalar>::Zero(model.nv, model.nv)),
      C(MatX<Scalar>::Zero(model.nv, model.nv)),
      Cqd(VecX<Scalar>::Zero(model.nv)),
      G(VecX<Scalar>::Zero(model.nv)),
      tau(VecX<Scalar>::Zero(model.nv)),
      qdd(VecX<Scalar>::Zero(model.nv)),
      J(Mat6X<Scalar>::Zero(6, model.nv)),
      contact_p_W(Mat3X<Scalar>::Zero(3, model.ncontact)),
      contact_v_W(Mat3X<Scalar>::Zero(3, model.ncontact)),
      contact_J(MatX<Scalar>::Zero(model.ncontact_row, model.nv)),
      contact_Jdqd(VecX<Scalar>::Zero(model.ncontact_row)),
      contact_force(VecX<Scalar>::Zero(model.ncontact_row)),
      contact_impulse(VecX<Scalar>::Zero(model.ncontact_row)),
      qdd_du(MatX<Scalar>::Zero(model.nv, model.nu)),
      contact_force_du(MatX<Scalar>::Zero(model.ncontact_row, model.nu)),
      qd_plus(VecX<Scalar>::Zero(model.nv)),
      contact_v_plus(VecX<Scalar>::Zero(model.ncontact_row)),
      reset_q(VecX<Scalar>::Zero(model.nq)),
      reset_qd(VecX<Scalar>::Zero(model.nv)),
      contact_anchor_W(Mat3X<Scalar>::Constant(3, model.ncontact, std::numeric_limits<Scalar>::quiet_NaN())),
      velocity_parent(model.nv, -1),
      velocity_free_root(model.nv, -1),
      link_free_root(model.nlink, -1),
      rhs(VecX<Scalar>::Zero(model.nv)),
      D_factor(MatX<Scalar>::Zero(model.nv, model.nv)),
      active_row(static_cast<std::size_t>(model.ncontact_row), 0),
      contact_Y(MatX<Scalar>::Zero(model.nv, model.ncontact_row)),
      contact_inverse_inertia(MatX<Scalar>::Zero(model.ncontact_row, model.ncontact_row)),
      contact_rhs(VecX<Scalar>::Zero(model.ncontact_row)),
      scratch_v(VecX<Scalar>::Zero(model.nv)) {
  // within a joint its velocities form a chain; a joint's first one hangs
  // from the last velocity of the nearest moving ancestor
  std::vector<int> last_velocity(model.nlink, -1), free_root(model.nlink, -1);
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    int above = parent >= 0 ? last_velocity[parent] : -1;
    const int v0 = model.joint_v_index[i];
    if (parent < 0 && model.joint_type[i] == JointType::kFree) {
      free_root[i] = v0 + 5;
      link_free_root[i] = i;
    }
    if (parent >= 0) {
      free_root[i] = free_root[parent];
      link_free_root[i] = link_free_root[parent];
    }
    for (int k = 0; k < joint_nv(model.joint_type[i]); ++k) {
      velocity_parent[v0 + k] = above;
      velocity_free_root[v0 + k] = parent >= 0 ? free_root[i] : -1;
      velocity_tree_order.push_back(v0 + k);
      above = v0 + k;
    }
    last_velocity[i] = above;
  }
}

}  // namespace eom
