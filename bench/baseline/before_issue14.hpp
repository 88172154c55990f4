// The mass and Coriolis matrices as eom computed them before issue 14, frozen
// here on purpose (not shared with the library) so that eom_bench_steps can
// show what each later change bought: forward kinematics with Rodrigues'
// matrix for every revolute joint and a general R I R^T, spatial products as
// Eigen expressions over 3-blocks, and the Coriolis factor B(I, v) as a 6x6
// matrix built from two 6x6 products per link.
#pragma once

#include <type_traits>
#include <vector>

#include "eom/eom.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom::bench::baseline {

// the spatial products as Eigen expressions over 3-blocks, as they were
inline Vec6<double> apply(const BodyInertia<double>& I, const Vec6<double>& motion) {
  const Vec3<double> v = motion.head<3>(), w = motion.tail<3>();
  Vec6<double> out;
  out.head<3>() = I.mass * v - I.first_moment.cross(w);
  out.tail<3>() = I.first_moment.cross(v) + I.rotational * w;
  return out;
}
inline Vec6<double> motion_cross(const Vec6<double>& m1, const Vec6<double>& m2) {
  Vec6<double> out;
  const Vec3<double> v1 = m1.head<3>(), w1 = m1.tail<3>();
  const Vec3<double> v2 = m2.head<3>(), w2 = m2.tail<3>();
  out.head<3>() = w1.cross(v2) + v1.cross(w2);
  out.tail<3>() = w1.cross(w2);
  return out;
}

inline void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q) {
  using Scalar = double;
  for (int i = 0; i < model.nlink; ++i) {
    // joint frame J in the world, from the parent's pose and the placement
    const Transform<Scalar>& X_PJ = model.joint_placement[i];
    const int parent = model.link_parent[i];
    Mat3<Scalar> R_WJ = X_PJ.R;
    Vec3<Scalar> p_WJ = X_PJ.p;
    if (parent >= 0) {
      R_WJ.noalias() = data.link_R_WL[parent] * X_PJ.R;
      p_WJ.noalias() = data.link_R_WL[parent] * X_PJ.p;
      p_WJ += data.link_p_WL[parent];
    }

    // joint motion, and its unit twists about the world origin
    Mat3<Scalar>& R_WL = data.link_R_WL[i];
    Vec3<Scalar>& p_WL = data.link_p_WL[i];
    const int qi = model.joint_q_index[i];
    const int vi = model.joint_v_index[i];
    switch (model.joint_type[i]) {
      case JointType::kRevolute: {
        const Vec3<Scalar> axis_W = R_WJ * model.joint_axis[i];
        R_WL.noalias() = R_WJ * axis_angle_rotation<Scalar>(model.joint_axis[i], q[qi]);
        p_WL = p_WJ;
        data.joint_S_W.col(vi).template head<3>() = p_WJ.cross(axis_W);
        data.joint_S_W.col(vi).template tail<3>() = axis_W;
        break;
      }
      case JointType::kPrismatic: {
        const Vec3<Scalar> axis_W = R_WJ * model.joint_axis[i];
        R_WL = R_WJ;
        p_WL = p_WJ + axis_W * q[qi];
        data.joint_S_W.col(vi).template head<3>() = axis_W;
        data.joint_S_W.col(vi).template tail<3>().setZero();
        break;
      }
      case JointType::kFree: {
        // q = (position of L in J, quaternion x y z w); v = (linear, angular) in L
        R_WL.noalias() = R_WJ * quaternion_rotation<Scalar>(q[qi + 3], q[qi + 4], q[qi + 5], q[qi + 6]);
        p_WL.noalias() = R_WJ * q.template segment<3>(qi);
        p_WL += p_WJ;
        for (int k = 0; k < 3; ++k) {
          const Vec3<Scalar> a = R_WL.col(k);
          data.joint_S_W.col(vi + k).template head<3>() = a;
          data.joint_S_W.col(vi + k).template tail<3>().setZero();
          data.joint_S_W.col(vi + 3 + k).template head<3>() = p_WL.cross(a);
          data.joint_S_W.col(vi + 3 + k).template tail<3>() = a;
        }
        break;
      }
      case JointType::kFixed:
        R_WL = R_WJ;
        p_WL = p_WJ;
        break;
    }

    // centre of mass and spatial inertia in the world
    data.link_com_W[i] = p_WL + R_WL * model.link_com[i];
    data.link_I_W[i] = BodyInertia<Scalar>::from_com(
        model.link_mass[i], data.link_com_W[i], R_WL * model.link_inertia[i] * R_WL.transpose());
  }
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    data.P.col(b) = data.link_com_W[model.body_link[b]];
  }
}

// velocities on top of a forward kinematics already computed (as the library's compute_velocities)
inline void velocities(const Model& model, Data& data, const Eigen::VectorXd& qd) {
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    Vec6<double>& v = data.link_v_W[i];
    if (parent >= 0) {
      v = data.link_v_W[parent];
    } else {
      v.setZero();
    }
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) v += data.joint_S_W.col(k) * qd[k];
    for (int k = v0; k < v0 + n; ++k) data.joint_dS_W.col(k) = motion_cross(v, data.joint_S_W.col(k));
    data.link_com_vel_W[i] = v.head<3>() + v.tail<3>().cross(data.link_com_W[i]);
  }
}

// the composite-rigid-body pass (unchanged by issue 14; frozen with the rest)
inline void composite_rigid_body(const Model& model, Data& data) {
  for (int i = model.nlink - 1; i >= 0; --i) data.composite_I_W[i] = data.link_I_W[i];
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent >= 0) data.composite_I_W[parent] += data.composite_I_W[i];
  }
  for (int i = 0; i < model.nlink; ++i) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<double> F = apply(data.composite_I_W[i], data.joint_S_W.col(k));
      data.D(k, k) = data.joint_S_W.col(k).dot(F);
      for (int j = data.velocity_parent[k]; j >= 0; j = data.velocity_parent[j]) {
        data.D(j, k) = data.joint_S_W.col(j).dot(F);
        data.D(k, j) = data.D(j, k);
      }
    }
  }
}

// the 6x6 factor B(I, v) = 1/2 (v x* I - I v x + (I v) xbar*)
struct Factor6 {
  Mat6<double> B;
  Vec6<double> apply(const Vec6<double>& m) const { return B * m; }
  Vec6<double> apply_transpose(const Vec6<double>& m) const { return B.transpose() * m; }
};
inline Factor6 factor6(const BodyInertia<double>& I, const Vec6<double>& v) {
  const Mat6<double> Im = I.matrix();
  return {(force_cross_matrix<double>(v) * Im - Im * motion_cross_matrix<double>(v) +
           force_cross_bar_matrix<double>(apply(I, v))) /
          2.0};
}

// the Coriolis matrix from the subtree factors, with whichever factor type (6x6 or compact)
template <typename Factor, typename MakeFactor>
void coriolis_matrix(const Model& model, Data& data, std::vector<Factor>& Bc, MakeFactor make) {
  for (int i = 0; i < model.nlink; ++i) {
    data.composite_I_W[i] = data.link_I_W[i];
    Bc[i] = make(data.link_I_W[i], data.link_v_W[i]);
  }
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent < 0) continue;
    data.composite_I_W[parent] += data.composite_I_W[i];
    if constexpr (std::is_same_v<Factor, Factor6>) {
      Bc[parent].B += Bc[i].B;
    } else {
      Bc[parent] += Bc[i];
    }
  }
  for (int i = 0; i < model.nlink; ++i) {
    const BodyInertia<double>& Ic = data.composite_I_W[i];
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<double> S = data.joint_S_W.col(k);
      const Vec6<double> down = apply(Ic, data.joint_dS_W.col(k)) + Bc[i].apply(S);
      const Vec6<double> IcS = apply(Ic, S);
      const Vec6<double> BcS = Bc[i].apply_transpose(S);
      data.C(k, k) = S.dot(down);
      for (int j = data.velocity_parent[k]; j >= 0; j = data.velocity_parent[j]) {
        data.C(j, k) = data.joint_S_W.col(j).dot(down);
        data.C(k, j) = IcS.dot(data.joint_dS_W.col(j)) + BcS.dot(data.joint_S_W.col(j));
      }
    }
  }
}

}  // namespace eom::bench::baseline
