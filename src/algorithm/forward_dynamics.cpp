#include "eom/algorithm/forward_dynamics.hpp"

#include "eom/core/check.hpp"
#include "eom/algorithm/detail/mass_matrix_factor_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/spatial/spatial.hpp"

#include <Eigen/Cholesky>

namespace eom {
using detail::throw_singular;

void factor_mass_matrix(const Model& model, Data& data) { detail::factor_mass_matrix("factor_mass_matrix", model, data); }

void solve_mass_matrix(const Model& model, const Data& data, VecX<double>& b) {
  (void)model;
  detail::solve_mass_matrix(data, b);
}

const VecX<double>& compute_forward_dynamics_tau(const Model& model, Data& data,
                                                 const VecRef<double>& q,
                                                 const VecRef<double>& qd,
                                                 const VecRef<double>& tau) {
  detail::check_size("compute_forward_dynamics", "tau", tau.size(), "nv", model.nv);
  // Featherstone's articulated-body algorithm (RBDA sec. 7.3) with every
  // quantity in the world frame, about its origin: no frame changes between
  // a link and its parent, so a subtree's inertia adds to its parent's as is.
  compute_velocities(model, data, q, qd);
  for (int i = 0; i < model.nlink; ++i) {
    const BodyInertia<double>& I = data.link_I_W[i];
    const Vec6<double>& v = data.link_v_W[i];
    data.articulated_I_W[i] = I.matrix();
    data.articulated_p_W[i] = force_cross<double>(v, I.apply(v));
    Vec6<double>& c = data.link_c_W[i];
    c.setZero();
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) c += data.joint_dS_W.col(k) * qd[k];
  }
  // leaves to root: project each joint out of its subtree's inertia
  for (int i = model.nlink - 1; i >= 0; --i) {
    Mat6<double>& IA = data.articulated_I_W[i];
    Vec6<double>& pA = data.articulated_p_W[i];
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    if (n == 1) {
      const Vec6<double> S = data.joint_S_W.col(v0);
      const Vec6<double> U = IA * S;
      const double D = S.dot(U);
      if (!(D > 0)) throw_singular("compute_forward_dynamics", model, i);
      const double Dinv = 1 / D;
      const double u = tau[v0] - S.dot(pA);
      data.joint_U_W.col(v0) = U;
      data.joint_u[v0] = u;
      data.joint_Dinv[i](0, 0) = Dinv;
      IA.noalias() -= (Dinv * U) * U.transpose();
      pA.noalias() += IA * data.link_c_W[i];
      pA += (Dinv * u) * U;
    } else if (n == 6) {
      const auto S = data.joint_S_W.middleCols<6>(v0);
      Mat6<double> U;
      U.noalias() = IA * S;
      const Mat6<double> D = S.transpose() * U;
      const Eigen::LLT<Mat6<double>> llt(D);
      if (llt.info() != Eigen::Success) throw_singular("compute_forward_dynamics", model, i);
      Mat6<double>& Dinv = data.joint_Dinv[i];
      Dinv = llt.solve(Mat6<double>::Identity());
      const Vec6<double> u = tau.segment<6>(v0) - S.transpose() * pA;
      data.joint_U_W.middleCols<6>(v0) = U;
      data.joint_u.segment<6>(v0) = u;
      IA.noalias() -= U * Dinv * U.transpose();
      pA.noalias() += IA * data.link_c_W[i];
      pA.noalias() += U * (Dinv * u);
    }
    const int parent = model.link_parent[i];
    if (parent >= 0) {
      data.articulated_I_W[parent] += IA;
      data.articulated_p_W[parent] += pA;
    }
  }
  // root to leaves: accelerations, gravity as an upward world acceleration
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    Vec6<double>& a = data.link_a_W[i];
    if (parent >= 0) {
      a = data.link_a_W[parent];
    } else {
      a.head<3>() = -model.gravity;
      a.tail<3>().setZero();
    }
    a += data.link_c_W[i];
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    if (n == 1) {
      const double qdd = data.joint_Dinv[i](0, 0) * (data.joint_u[v0] - data.joint_U_W.col(v0).dot(a));
      data.qdd[v0] = qdd;
      a += data.joint_S_W.col(v0) * qdd;
    } else if (n == 6) {
      const Vec6<double> qdd =
          data.joint_Dinv[i] * (data.joint_u.segment<6>(v0) - data.joint_U_W.middleCols<6>(v0).transpose() * a);
      data.qdd.segment<6>(v0) = qdd;
      a += data.joint_S_W.middleCols<6>(v0) * qdd;
    }
  }
  return data.qdd;
}

const VecX<double>& compute_forward_dynamics(const Model& model, Data& data,
                                             const VecRef<double>& q, const VecRef<double>& qd,
                                             const VecRef<double>& u) {
  detail::check_size("compute_forward_dynamics", "u", u.size(), "nu", model.nu);
  data.tau.noalias() = model.input_matrix * u;
  return compute_forward_dynamics_tau(model, data, q, qd, data.tau);
}

}  // namespace eom
