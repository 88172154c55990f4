// Forward kinematics as eom computed it on 16 December 2026, frozen here on
// purpose (not shared with the library) so that eom_bench_steps can show what
// the next change bought: one libm sincos per revolute joint inside the loop,
// and each link's world inertia as R I R^T then the parallel-axis shift.
#pragma once

#include <cmath>

#include "eom/eom.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom::bench::baseline {

inline void forward_kinematics_per_joint_sincos(const Model& model, Data& data, const Eigen::VectorXd& q) {
  for (int i = 0; i < model.nlink; ++i) {
    const Transform<double>& X_PJ = model.joint_placement[i];
    const int parent = model.link_parent[i];
    Mat3<double> R_WJ = X_PJ.R;
    Vec3<double> p_WJ = X_PJ.p;
    if (parent >= 0) {
      R_WJ.noalias() = data.link_R_WL[parent] * X_PJ.R;
      p_WJ.noalias() = data.link_R_WL[parent] * X_PJ.p;
      p_WJ += data.link_p_WL[parent];
    }
    Mat3<double>& R_WL = data.link_R_WL[i];
    Vec3<double>& p_WL = data.link_p_WL[i];
    const int qi = model.joint_q_index[i];
    const int vi = model.joint_v_index[i];
    switch (model.joint_type[i]) {
      case JointType::kRevolute: {
        Vec3<double> axis_W;
        const int unit = unit_axis(model.joint_axis[i]);
        if (unit >= 0) {
          rotate_about_unit_axis(R_WJ, unit, std::cos(q[qi]), std::sin(q[qi]), R_WL);
          axis_W = unit < 3 ? Vec3<double>(R_WL.col(unit)) : Vec3<double>(-R_WL.col(unit - 3));
        } else {
          axis_W.noalias() = R_WJ * model.joint_axis[i];
          R_WL.noalias() = R_WJ * axis_angle_rotation<double>(model.joint_axis[i], q[qi]);
        }
        p_WL = p_WJ;
        data.joint_S_W.col(vi).head<3>() = p_WJ.cross(axis_W);
        data.joint_S_W.col(vi).tail<3>() = axis_W;
        break;
      }
      case JointType::kPrismatic: {
        const Vec3<double> axis_W = R_WJ * model.joint_axis[i];
        R_WL = R_WJ;
        p_WL = p_WJ + axis_W * q[qi];
        data.joint_S_W.col(vi).head<3>() = axis_W;
        data.joint_S_W.col(vi).tail<3>().setZero();
        break;
      }
      case JointType::kFree: {
        R_WL.noalias() = R_WJ * quaternion_rotation<double>(q[qi + 3], q[qi + 4], q[qi + 5], q[qi + 6]);
        p_WL.noalias() = R_WJ * q.segment<3>(qi);
        p_WL += p_WJ;
        for (int k = 0; k < 3; ++k) {
          const Vec3<double> a = R_WL.col(k);
          data.joint_S_W.col(vi + k).head<3>() = a;
          data.joint_S_W.col(vi + k).tail<3>().setZero();
          data.joint_S_W.col(vi + 3 + k).head<3>() = p_WL.cross(a);
          data.joint_S_W.col(vi + 3 + k).tail<3>() = a;
        }
        break;
      }
      case JointType::kFixed:
        R_WL = R_WJ;
        p_WL = p_WJ;
        break;
    }
    data.link_com_W[i] = p_WL + R_WL * model.link_com[i];
    data.link_I_W[i] = BodyInertia<double>::from_com(model.link_mass[i], data.link_com_W[i],
                                                      rotate_symmetric(R_WL, model.link_inertia[i]));
  }
  for (std::size_t b = 0; b < model.body_link.size(); ++b) data.P.col(b) = data.link_com_W[model.body_link[b]];
}

}  // namespace eom::bench::baseline
