// The contact terms shared by the impact map's and the constrained dynamics'
// partials; template bodies, included only by src/algorithm/*.cpp (and by
// tests of other scalars). Perturbing q along tangent k moves every link at or
// below k's joint by the twist S_k: points by s_k(p) = S_k,lin + S_k,ang x p,
// motion axes there by S_k x S_j; axes above stay. For the point p of contact
// c on link i with twist V = (v, w) and spatial acceleration A = (a, alpha)
// about the world origin: its velocity is pd = v + w x p and its acceleration
// J qdd + dJ/dt qd = a + alpha x p + w x pd. Along tangent k, with "below"
// the sums over k's joint and the joints under it on the way to i, and V_p
// the twist of the link above k's joint:
//   dp = s_k,  dV = S_k x V_below,  dA = S_k x A_below - (S_k x V_p) x V_below
// (the latter by Jacobi's identity on d(V_j x S_j) = dV_j x S_j + V_j x dS_j);
// and by qd_k: dV = S_k, dA = S_k x V_below + dS_k.
// Each function handles one contact c and writes its rows only.
#pragma once

#include "eom/algorithm/kinematics.hpp"
#include "eom/model/add_contact.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {
namespace detail {

/// R(j, k) += d(J^T lambda)_j / d q_k for contact c's rows of `lambda` (a
/// force or an impulse, ncontact_row) held.
template <typename Scalar>
void add_contact_force_partials(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, int c, const VecX<Scalar>& lambda_rows,
                                MatX<Scalar>& R) {
  const int link = model.contact_link[c];
  const int row = model.contact_row[c];
  const int dim = contact_dim(model.contact_type[c]);
  const Vec3<Scalar> p = data.contact_p_W.col(c);
  Vec3<Scalar> lambda = Vec3<Scalar>::Zero();
  for (int r = 0; r < dim; ++r) lambda[r] = lambda_rows[row + r];
  Vec6<Scalar> F;  // as a wrench about the world origin
  F << lambda, p.cross(lambda);
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
      const Vec6<Scalar> Sk = data.joint_S_W.col(k);
      const Vec3<Scalar> sk = Sk.template head<3>() + Sk.template tail<3>().cross(p);
      // d(J^T lambda)_j / dq_k = S_j . (0, s_k x lambda) [+ (S_k x S_j) . F for j at or below k's joint]
      Vec6<Scalar> dF;
      dF << Vec3<Scalar>::Zero(), sk.cross(lambda);
      bool at_or_below = true;
      for (int l = link; l >= 0; l = model.link_parent[l]) {
        const int u0 = model.joint_v_index[l];
        for (int j = u0; j < u0 + joint_nv(model.joint_type[l]); ++j) {
          const Vec6<Scalar> Sj = data.joint_S_W.col(j);
          Scalar term = Sj.dot(dF);
          if (at_or_below) term += motion_cross<Scalar>(Sk, Sj).dot(F);
          R(j, k) += term;
        }
        if (l == i) at_or_below = false;
      }
    }
  }
}

/// d(J u)/dq of contact c's rows into data.contact_dJu_dq (u held).
template <typename Scalar>
void contact_velocity_partials(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, int c, const VecRef<Scalar>& u) {
  const int link = model.contact_link[c];
  const int row = model.contact_row[c];
  const int dim = contact_dim(model.contact_type[c]);
  const Vec3<Scalar> p = data.contact_p_W.col(c);
  data.contact_dJu_dq.middleRows(row, dim).setZero();
  Vec6<Scalar> V = Vec6<Scalar>::Zero();  // the link's twist under u
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) V += data.joint_S_W.col(k) * u[k];
  }
  const Vec3<Scalar> w = V.template tail<3>();
  Vec6<Scalar> below = Vec6<Scalar>::Zero();
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) below += data.joint_S_W.col(k) * u[k];
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> Sk = data.joint_S_W.col(k);
      const Vec3<Scalar> sk = Sk.template head<3>() + Sk.template tail<3>().cross(p);
      const Vec6<Scalar> dV = motion_cross<Scalar>(Sk, below);
      const Vec3<Scalar> dv = dV.template head<3>() + dV.template tail<3>().cross(p) + w.cross(sk);
      for (int r = 0; r < dim; ++r) data.contact_dJu_dq(row + r, k) = dv[r];
    }
  }
}

/// The partials of contact c's rows' acceleration J qdd + dJ/dt qd (qd, qdd
/// held) into data.contact_da_dq and contact_da_dv, and d(J qd)/dq into
/// data.contact_dJu_dq. After compute_contact_kinematics at (q, qd).
template <typename Scalar>
void contact_acceleration_partials(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, int c, const VecRef<Scalar>& qd,
                                   const VecRef<Scalar>& qdd) {
  const int link = model.contact_link[c];
  const int row = model.contact_row[c];
  const int dim = contact_dim(model.contact_type[c]);
  const Vec3<Scalar> p = data.contact_p_W.col(c);
  data.contact_dJu_dq.middleRows(row, dim).setZero();
  data.contact_da_dq.middleRows(row, dim).setZero();
  data.contact_da_dv.middleRows(row, dim).setZero();
  const Vec6<Scalar>& V = data.link_v_W[link];
  Vec6<Scalar> A = Vec6<Scalar>::Zero();  // without gravity
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
      A += data.joint_S_W.col(k) * qdd[k] + data.joint_dS_W.col(k) * qd[k];
    }
  }
  const Vec3<Scalar> w = V.template tail<3>(), alpha = A.template tail<3>();
  const Vec3<Scalar> pd = V.template head<3>() + w.cross(p);
  Vec6<Scalar> V_below = Vec6<Scalar>::Zero(), A_below = Vec6<Scalar>::Zero();
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      V_below += data.joint_S_W.col(k) * qd[k];
      A_below += data.joint_S_W.col(k) * qdd[k] + data.joint_dS_W.col(k) * qd[k];
    }
    const int parent = model.link_parent[i];
    const Vec6<Scalar> V_p = parent >= 0 ? data.link_v_W[parent] : Vec6<Scalar>::Zero();
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> Sk = data.joint_S_W.col(k);
      const Vec3<Scalar> sk = Sk.template head<3>() + Sk.template tail<3>().cross(p);
      // along q's tangent k
      const Vec6<Scalar> dV = motion_cross<Scalar>(Sk, V_below);
      const Vec6<Scalar> dA = motion_cross<Scalar>(Sk, A_below) - motion_cross<Scalar>(motion_cross<Scalar>(Sk, V_p), V_below);
      const Vec3<Scalar> dw = dV.template tail<3>();
      const Vec3<Scalar> dpd = dV.template head<3>() + dw.cross(p) + w.cross(sk);
      const Vec3<Scalar> da = dA.template head<3>() + dA.template tail<3>().cross(p) + alpha.cross(sk) + dw.cross(pd) + w.cross(dpd);
      // by qd_k
      const Vec6<Scalar> dA_v = motion_cross<Scalar>(Sk, V_below) + data.joint_dS_W.col(k);
      const Vec3<Scalar> da_v = dA_v.template head<3>() + dA_v.template tail<3>().cross(p) + Sk.template tail<3>().cross(pd) + w.cross(sk);
      for (int r = 0; r < dim; ++r) {
        data.contact_dJu_dq(row + r, k) = dpd[r];
        data.contact_da_dq(row + r, k) = da[r];
        data.contact_da_dv(row + r, k) = da_v[r];
      }
    }
  }
}

}  // namespace detail
}  // namespace eom
