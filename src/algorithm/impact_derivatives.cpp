// The impact map's partials (derivatives.hpp): compute_impact, then one KKT
// solve per column with the factors it left (D along the tree, J D^-1 J^T).
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {
namespace {

// The contact terms for contact c: adds d(J^T Lambda)/dq into R1 and writes
// d(J u)/dq into data.contact_dJu_dq. Perturbing q along tangent k moves every
// link at or below k's joint by the twist S_k: points by s_k(p) = S_k,lin +
// S_k,ang x p, motion axes there by S_k x S_j; axes above stay.
void add_contact_partials(const Model& model, Data& data, int c, const VecRef<double>& u, MatX<double>& R1) {
  const int link = model.contact_link[c];
  const int row = model.contact_row[c];
  const int dim = contact_dim(model.contact_type[c]);
  const Vec3<double> p = data.contact_p_W.col(c);
  Vec3<double> lambda = Vec3<double>::Zero();
  for (int r = 0; r < dim; ++r) lambda[r] = data.contact_impulse[row + r];
  Vec6<double> F;  // the impulse as a wrench about the world origin
  F << lambda, p.cross(lambda);
  // the link's twist under u
  Vec6<double> V = Vec6<double>::Zero();
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) V += data.joint_S_W.col(k) * u[k];
  }
  const Vec3<double> w = V.tail<3>();
  Vec6<double> below = Vec6<double>::Zero();  // sum of S_j u_j over k's joint and the joints below it
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) below += data.joint_S_W.col(k) * u[k];
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<double> Sk = data.joint_S_W.col(k);
      const Vec3<double> sk = Sk.head<3>() + Sk.tail<3>().cross(p);
      const Vec6<double> dV = motion_cross<double>(Sk, below);
      const Vec3<double> dJu = dV.head<3>() + dV.tail<3>().cross(p) + w.cross(sk);
      for (int r = 0; r < dim; ++r) data.contact_dJu_dq(row + r, k) = dJu[r];
      // d(J^T Lambda)_j / dq_k = S_j . (0, s_k x lambda) [+ (S_k x S_j) . F for j at or below k's joint]
      Vec6<double> dF;
      dF << Vec3<double>::Zero(), sk.cross(lambda);
      bool at_or_below = true;
      for (int l = link; l >= 0; l = model.link_parent[l]) {
        const int u0 = model.joint_v_index[l];
        for (int j = u0; j < u0 + joint_nv(model.joint_type[l]); ++j) {
          const Vec6<double> Sj = data.joint_S_W.col(j);
          double term = Sj.dot(dF);
          if (at_or_below) term += motion_cross<double>(Sk, Sj).dot(F);
          R1(j, k) += term;
        }
        if (l == i) at_or_below = false;
      }
    }
  }
}

}  // namespace

void compute_impact_derivatives(const Model& model, Data& data, const VecRef<double>& q, const VecRef<double>& qd_minus,
                                ContactSet closed, const ImpactOptions& options) {
  compute_impact(model, data, q, qd_minus, closed, options);  // J, Lambda, qd+ and the factors
  const int nv = model.nv;
  const double e = options.restitution;
  int m = 0;
  for (int c = 0; c < model.ncontact; ++c) {
    if (closed.contains(c)) m += contact_dim(model.contact_type[c]);
  }
  const auto row_of = [&](int a) { return data.active_row[static_cast<std::size_t>(a)]; };
  MatX<double>& X = data.derivative_scratch;  // columns: w, u, a zero, a work vector
  X.col(0) = data.qd_plus - qd_minus;
  X.col(1) = data.qd_plus + e * qd_minus;
  X.col(2).setZero();
  // d qd+ / d qd- = I - (1 + e) D^-1 J^T (J D^-1 J^T)^-1 J: linear in qd-
  for (int k = 0; k < nv; ++k) {
    for (int a = 0; a < m; ++a) data.contact_rhs[a] = -(1 + e) * data.contact_J(row_of(a), k);
    detail::solve_contact_system(data, m);
    auto x = data.dqd_plus_dqd_minus.col(k);
    x.setZero();
    for (int a = 0; a < m; ++a) x += data.contact_J.row(row_of(a)).transpose() * data.contact_rhs[a];
    detail::solve_mass_matrix(data, x);
    x[k] += 1;
  }
  // right-hand sides: R1 = -d(D w)/dq + d(J^T Lambda)/dq into dqd_plus_dq, R2 = -d(J u)/dq
  const VecRef<double> zero(X.col(2)), w(X.col(0));
  detail::inverse_dynamics_derivatives<double>(model, data, q, zero, &w, false);
  MatX<double>& R1 = data.dqd_plus_dq;
  R1 = -data.dtau_dq;
  for (int c = 0; c < model.ncontact; ++c) {
    if (closed.contains(c)) add_contact_partials(model, data, c, VecRef<double>(X.col(1)), R1);
  }
  // each column: D x - J^T l = r1, J x = r2  =>  l = (J D^-1 J^T)^-1 (r2 - J D^-1 r1), x = D^-1 (r1 + J^T l)
  for (int k = 0; k < nv; ++k) {
    auto b = X.col(3);
    b = R1.col(k);
    detail::project_on_contacts(data, m, b);  // contact_rhs = J D^-1 r1
    for (int a = 0; a < m; ++a) data.contact_rhs[a] = -data.contact_dJu_dq(row_of(a), k) - data.contact_rhs[a];
    detail::solve_contact_system(data, m);
    auto x = R1.col(k);
    for (int a = 0; a < m; ++a) x += data.contact_J.row(row_of(a)).transpose() * data.contact_rhs[a];
    detail::solve_mass_matrix(data, x);
  }
}

}  // namespace eom
