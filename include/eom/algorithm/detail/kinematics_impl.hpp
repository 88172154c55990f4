// Template bodies of kinematics.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

template <typename Scalar>
void compute_forward_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                const VecRef<Scalar>& q) {
  detail::check_size("compute_forward_kinematics", "q", q.size(), "nq", model.nq);
  for (int i = 0; i < model.nlink; ++i) {
    // joint frame J in the world, from the parent's pose and the placement
    const Transform<Scalar>& X_PJ = model.joint_placement[i];
    const int parent = model.link_parent[i];
    Mat3<Scalar> R_WJ = X_PJ.R;
    Vec3<Scalar> p_WJ = X_PJ.p;
    if (parent >= 0) {
      R_WJ = data.link_R_WL[parent] * X_PJ.R;
      p_WJ = data.link_R_WL[parent] * X_PJ.p + data.link_p_WL[parent];
    }

    // joint motion, and its unit twist about the world origin
    const Vec3<Scalar> axis_W = R_WJ * model.joint_axis[i];
    Vec6<Scalar>& S = data.joint_S_W[i];
    switch (model.joint_type[i]) {
      case JointType::kRevolute: {
        const Scalar& qi = q[model.joint_q_index[i]];
        data.link_R_WL[i] = R_WJ * axis_angle_rotation<Scalar>(model.joint_axis[i], qi);
        data.link_p_WL[i] = p_WJ;
        S.template head<3>() = p_WJ.cross(axis_W);
        S.template tail<3>() = axis_W;
        break;
      }
      case JointType::kPrismatic: {
        const Scalar& qi = q[model.joint_q_index[i]];
        data.link_R_WL[i] = R_WJ;
        data.link_p_WL[i] = p_WJ + axis_W * qi;
        S.template head<3>() = axis_W;
        S.template tail<3>().setZero();
        break;
      }
      case JointType::kFixed:
        data.link_R_WL[i] = R_WJ;
        data.link_p_WL[i] = p_WJ;
        S.setZero();
        break;
    }

    // centre of mass and spatial inertia in the world
    const Mat3<Scalar>& R_WL = data.link_R_WL[i];
    data.link_com_W[i] = data.link_p_WL[i] + R_WL * model.link_com[i];
    data.link_I_W[i] = spatial_inertia<Scalar>(
        model.link_mass[i], data.link_com_W[i], R_WL * model.link_inertia[i] * R_WL.transpose());
  }
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    data.P.col(b) = data.link_com_W[model.body_link[b]];
  }
}

template <typename Scalar>
void compute_velocities(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                        const VecRef<Scalar>& q, const VecRef<Scalar>& qd) {
  detail::check_size("compute_velocities", "qd", qd.size(), "nv", model.nv);
  compute_forward_kinematics(model, data, q);
  for (int i = 0; i < model.nlink; ++i) {
    // v_i = v_parent + S_i qd_i; the axis turns with the link: dS_i = v_i x S_i
    const int parent = model.link_parent[i];
    Vec6<Scalar>& v = data.link_v_W[i];
    if (parent >= 0) {
      v = data.link_v_W[parent];
    } else {
      v.setZero();
    }
    const int k = model.joint_q_index[i];
    if (k >= 0) v += data.joint_S_W[i] * qd[k];
    data.joint_dS_W[i] = motion_cross<Scalar>(v, data.joint_S_W[i]);
    data.link_com_vel_W[i] =
        v.template head<3>() + v.template tail<3>().cross(data.link_com_W[i]);
  }
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    data.Pdot.col(b) = data.link_com_vel_W[model.body_link[b]];
  }
}

}  // namespace eom
