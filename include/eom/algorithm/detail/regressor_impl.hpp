// Template bodies of regressor.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

template <typename Scalar>
void inertial_parameters(const ModelTpl<Scalar>& model, VecX<Scalar>& pi) {
  pi.resize(regressor_columns(model));
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    const int i = model.body_link[b];
    const Scalar& m = model.link_mass[i];
    const Vec3<Scalar>& c = model.link_com[i];
    const Mat3<Scalar> cx = skew(c);
    const Mat3<Scalar> I = model.link_inertia[i] - m * cx * cx;  // parallel axes to the origin
    const Eigen::Index o = static_cast<Eigen::Index>(10 * b);
    pi[o] = m;
    pi.template segment<3>(o + 1) = m * c;
    pi[o + 4] = I(0, 0);
    pi[o + 5] = I(0, 1);
    pi[o + 6] = I(0, 2);
    pi[o + 7] = I(1, 1);
    pi[o + 8] = I(1, 2);
    pi[o + 9] = I(2, 2);
  }
}

template <typename Scalar>
void compute_regressor(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                       const VecRef<Scalar>& qdd, MatX<Scalar>& Y) {
  detail::check_size("compute_regressor", "qdd", qdd.size(), "nv", model.nv);
  compute_velocities(model, data, q, qd);
  // forward pass: spatial accelerations, gravity as an upward world acceleration
  Vec6<Scalar> a_world = Vec6<Scalar>::Zero();
  a_world.template head<3>() = -model.gravity;
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    Vec6<Scalar>& a = data.link_a_W[i];
    a = parent >= 0 ? data.link_a_W[parent] : a_world;
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
      a += data.joint_dS_W.col(k) * qd[k] + data.joint_S_W.col(k) * qdd[k];
    }
  }
  Y.resize(model.nv, regressor_columns(model));
  Y.setZero();
  for (std::size_t b = 0; b < model.body_link.size(); ++b) {
    const int i = model.body_link[b];
    // the body's velocity and acceleration in its own frame, about its origin
    const Mat3<Scalar>& R = data.link_R_WL[i];
    const Vec3<Scalar>& p = data.link_p_WL[i];
    const auto to_link = [&](const Vec6<Scalar>& m_W) {
      Vec6<Scalar> m_L;
      const Vec3<Scalar> w = m_W.template tail<3>();
      m_L.template head<3>() = R.transpose() * (m_W.template head<3>() + w.cross(p));
      m_L.template tail<3>() = R.transpose() * w;
      return m_L;
    };
    const Vec6<Scalar> v = to_link(data.link_v_W[i]);
    const Vec6<Scalar> a = to_link(data.link_a_W[i]);
    const Vec3<Scalar> vl = v.template head<3>(), w = v.template tail<3>();
    const Vec3<Scalar> al = a.template head<3>(), dw = a.template tail<3>();
    // net force of a unit parameter: f = E a + v x* (E v), E the inertia with that parameter 1
    const auto net_force = [&](const Scalar& m, const Vec3<Scalar>& h, const Mat3<Scalar>& I) {
      const auto apply = [&](const Vec3<Scalar>& lin, const Vec3<Scalar>& ang) {
        Vec6<Scalar> f;
        f.template head<3>() = m * lin - h.cross(ang);
        f.template tail<3>() = h.cross(lin) + I * ang;
        return f;
      };
      return Vec6<Scalar>(apply(al, dw) + force_cross<Scalar>(v, apply(vl, w)));
    };
    for (int j = 0; j < 10; ++j) {
      Scalar m = Scalar(0);
      Vec3<Scalar> h = Vec3<Scalar>::Zero();
      Mat3<Scalar> I = Mat3<Scalar>::Zero();
      if (j == 0) m = Scalar(1);
      if (j >= 1 && j <= 3) h[j - 1] = Scalar(1);
      static constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
      if (j >= 4) {
        I(kRow[j - 4], kCol[j - 4]) = Scalar(1);
        I(kCol[j - 4], kRow[j - 4]) = Scalar(1);
      }
      const Vec6<Scalar> f_L = net_force(m, h, I);
      // back to the world: f_W = R f, n_W = R n + p x R f
      Vec6<Scalar> f_W;
      f_W.template head<3>() = R * f_L.template head<3>();
      f_W.template tail<3>() = R * f_L.template tail<3>() + p.cross(Vec3<Scalar>(f_W.template head<3>()));
      // every joint between the body and the world carries it
      const Eigen::Index col = static_cast<Eigen::Index>(10 * b + j);
      for (int l = i; l >= 0; l = model.link_parent[l]) {
        const int v0 = model.joint_v_index[l];
        for (int k = v0; k < v0 + joint_nv(model.joint_type[l]); ++k) Y(k, col) = data.joint_S_W.col(k).dot(f_W);
      }
    }
  }
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_REGRESSOR(S)                                                                    \
  template void inertial_parameters(const ModelTpl<S>&, VecX<S>&);                           \
  template void compute_regressor(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,         \
                                  const VecRef<S>&, const VecRef<S>&, MatX<S>&);
