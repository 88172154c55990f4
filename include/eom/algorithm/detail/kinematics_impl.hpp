// Template bodies of kinematics.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include <cmath>
#include <type_traits>

#include "eom/core/check.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/spatial/sin_cos.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

namespace detail {

// Whether joint i's angle turns: a revolute joint, not a root held at rest.
template <typename Scalar, bool roots_at_rest>
bool joint_turns(const ModelTpl<Scalar>& model, int i) {
  return model.joint_type[i] == JointType::kRevolute && !(roots_at_rest && model.link_parent[i] < 0);
}

// data.joint_cos, joint_sin of every revolute joint's angle, all before the
// kinematics' loop: for double in one vector call (sin_cos.hpp); other scalars
// (AutoDiff, symbolic, traced) take their own sin and cos, revolute joints only
// (roots_at_rest: the root joints' angles are left out, as 0)
template <typename Scalar, bool roots_at_rest>
void joint_sin_cos(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q) {
  if constexpr (std::is_same_v<Scalar, double>) {
    int turning = 0;  // the revolute joints that move
    for (int i = 0; i < model.nlink; ++i) {
      const bool turns = joint_turns<Scalar, roots_at_rest>(model, i);
      data.joint_sin[i] = turns ? q[model.joint_q_index[i]] : 0.0;
      turning += turns;
    }
    if (turning <= 2) {
      // one or two angles: libm's scalar calls, on those joints only (a pair's
      // latency is lower there than through SLEEF; the rest need none)
      for (int i = 0; turning > 0 && i < model.nlink; ++i) {
        if (!joint_turns<Scalar, roots_at_rest>(model, i)) continue;
        const double x = data.joint_sin[i];  // one sincos (the compiler fuses the two)
        data.joint_cos[i] = std::cos(x);
        data.joint_sin[i] = std::sin(x);
        --turning;
      }
    } else {
      // SLEEF in pairs over every entry; the spare entry pads an odd count into a last pair
      sin_cos_in_place(data.joint_sin.data(), data.joint_cos.data(), static_cast<int>(data.joint_sin.size()));
    }
  } else {
    using std::cos;
    using std::sin;
    for (int i = 0; i < model.nlink; ++i) {
      if (!joint_turns<Scalar, roots_at_rest>(model, i)) continue;
      data.joint_cos[i] = cos(q[model.joint_q_index[i]]);
      data.joint_sin[i] = sin(q[model.joint_q_index[i]]);
    }
  }
}

// Where the kinematics' loop writes: the world-frame fields, or, with the
// roots at rest, the root-frame scratch (DataTpl's link_R_RL ...), so that a
// field named for the world is never left holding another frame
template <typename Scalar, bool roots_at_rest>
struct KinematicsFields {
  explicit KinematicsFields(DataTpl<Scalar>& data)
      : R(roots_at_rest ? data.link_R_RL : data.link_R_WL),
        p(roots_at_rest ? data.link_p_RL : data.link_p_WL),
        S(roots_at_rest ? data.joint_S_R : data.joint_S_W),
        I(roots_at_rest ? data.link_I_R : data.link_I_W) {}
  std::vector<Mat3<Scalar>>& R;
  std::vector<Vec3<Scalar>>& p;
  Mat6X<Scalar>& S;
  std::vector<BodyInertia<Scalar>>& I;
};

// A free joint's six unit twists about the frame's origin (velocities vi..vi+5):
// along the link's axes, then about them through its origin p.
template <typename Scalar>
void free_joint_axes(Mat6X<Scalar>& S, int vi, const Mat3<Scalar>& R, const Vec3<Scalar>& p) {
  for (int k = 0; k < 3; ++k) {
    const Vec3<Scalar> a = R.col(k);
    S.col(vi + k).template head<3>() = a;
    S.col(vi + k).template tail<3>().setZero();
    S.col(vi + 3 + k).template head<3>() = p.cross(a);
    S.col(vi + 3 + k).template tail<3>() = a;
  }
}

// A root link held at rest, in its own frame: pose 1, its joint's axes those of
// the zero pose (there the link's frame is the joint's)
template <typename Scalar>
void root_link_at_rest(const ModelTpl<Scalar>& model, KinematicsFields<Scalar, true>& out, int i) {
  out.R[i].setIdentity();
  out.p[i].setZero();
  const int vi = model.joint_v_index[i];
  const Vec3<Scalar>& axis = model.joint_axis[i];
  switch (model.joint_type[i]) {
    case JointType::kRevolute:
      out.S.col(vi).template head<3>().setZero();
      out.S.col(vi).template tail<3>() = axis;
      break;
    case JointType::kPrismatic:
      out.S.col(vi).template head<3>() = axis;
      out.S.col(vi).template tail<3>().setZero();
      break;
    case JointType::kFree:
      free_joint_axes(out.S, vi, out.R[i], out.p[i]);
      break;
    case JointType::kFixed:
      break;
  }
  out.I[i] = BodyInertia<Scalar>::from_com(model.link_mass[i], model.link_com[i], model.link_inertia[i]);
}

// The kinematics' loop. roots_at_rest: every joint on the world (a root of
// the tree) is held at its zero, and each root's subtree is placed in that
// root link's own frame instead of the world's: a rigid motion of the whole
// subtree, which the mass matrix does not see. The closed forms' mass matrix
// uses it (its expressions then carry no root coordinate to cancel); it writes
// the root-frame scratch (KinematicsFields), never the world-frame fields
template <typename Scalar, bool roots_at_rest>
void forward_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q) {
  detail::joint_sin_cos<Scalar, roots_at_rest>(model, data, q);
  KinematicsFields<Scalar, roots_at_rest> out(data);
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    if constexpr (roots_at_rest) {
      if (parent < 0) {
        root_link_at_rest(model, out, i);
        continue;
      }
    }
    // joint frame J in the world, from the parent's pose and the placement
    // (a root at rest has pose 1: its children's J is their placement)
    const Transform<Scalar>& X_PJ = model.joint_placement[i];
    Mat3<Scalar> R_WJ = X_PJ.R;
    Vec3<Scalar> p_WJ = X_PJ.p;
    if (parent >= 0 && !(roots_at_rest && model.link_parent[parent] < 0)) {
      R_WJ.noalias() = out.R[parent] * X_PJ.R;
      p_WJ.noalias() = out.R[parent] * X_PJ.p;
      p_WJ += out.p[parent];
    }

    // joint motion, and its unit twists about the world origin
    Mat3<Scalar>& R_WL = out.R[i];
    Vec3<Scalar>& p_WL = out.p[i];
    const int qi = model.joint_q_index[i];
    const int vi = model.joint_v_index[i];
    const JointType type = model.joint_type[i];
    switch (type) {
      case JointType::kRevolute: {
        Vec3<Scalar> axis_W;
        const int unit = unit_axis(model.joint_axis[i]);
        if (unit >= 0) {
          // about +-x, y or z (most URDF joints): two columns of R_WJ turn, the axis column stays
          rotate_about_unit_axis(R_WJ, unit, data.joint_cos[i], data.joint_sin[i], R_WL);
          axis_W = unit < 3 ? Vec3<Scalar>(R_WL.col(unit)) : Vec3<Scalar>(-R_WL.col(unit - 3));
        } else {
          axis_W.noalias() = R_WJ * model.joint_axis[i];
          R_WL.noalias() = R_WJ * axis_angle_rotation<Scalar>(model.joint_axis[i], data.joint_cos[i], data.joint_sin[i]);
        }
        p_WL = p_WJ;
        out.S.col(vi).template head<3>() = p_WJ.cross(axis_W);
        out.S.col(vi).template tail<3>() = axis_W;
        break;
      }
      case JointType::kPrismatic: {
        const Vec3<Scalar> axis_W = R_WJ * model.joint_axis[i];
        R_WL = R_WJ;
        p_WL = p_WJ + axis_W * q[qi];
        out.S.col(vi).template head<3>() = axis_W;
        out.S.col(vi).template tail<3>().setZero();
        break;
      }
      case JointType::kFree: {
        // q = (position of L in J, quaternion x y z w); v = (linear, angular) in L
        R_WL.noalias() = R_WJ * quaternion_rotation<Scalar>(q[qi + 3], q[qi + 4], q[qi + 5], q[qi + 6]);
        p_WL.noalias() = R_WJ * q.template segment<3>(qi);
        p_WL += p_WJ;
        free_joint_axes(out.S, vi, R_WL, p_WL);
        break;
      }
      case JointType::kFixed:
        R_WL = R_WJ;
        p_WL = p_WJ;
        break;
    }

    // centre of mass and spatial inertia in the world (the root's frame at rest)
    const Vec3<Scalar> com = p_WL + R_WL * model.link_com[i];
    if constexpr (!roots_at_rest) data.link_com_W[i] = com;
    out.I[i] = BodyInertia<Scalar>::from_com(model.link_mass[i], com, R_WL, model.link_inertia[i]);
  }
}

}  // namespace detail

template <typename Scalar>
void compute_forward_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                const VecRef<Scalar>& q) {
  detail::check_size("compute_forward_kinematics", "q", q.size(), "nq", model.nq);
  detail::forward_kinematics<Scalar, false>(model, data, q);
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
    // v_i = v_parent + S_i qd_i; the axes turn with the link: dS_i = v_i x S_i
    const int parent = model.link_parent[i];
    Vec6<Scalar>& v = data.link_v_W[i];
    if (parent >= 0) {
      v = data.link_v_W[parent];
    } else {
      v.setZero();
    }
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) v += data.joint_S_W.col(k) * qd[k];
    for (int k = v0; k < v0 + n; ++k) {
      data.joint_dS_W.col(k) = motion_cross<Scalar>(v, data.joint_S_W.col(k));
    }
    data.link_com_vel_W[i] =
        v.template head<3>() + v.template tail<3>().cross(data.link_com_W[i]);
  }
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    data.Pdot.col(b) = data.link_com_vel_W[model.body_link[b]];
  }
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_KINEMATICS(S)                                                                       \
  template void compute_forward_kinematics(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&); \
  template void compute_velocities(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,          \
                                   const VecRef<S>&);
