#include "eom/algorithm/forward_dynamics.hpp"

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/algorithm/mass_matrix.hpp"

namespace eom {

void factor_mass_matrix(const Model& model, Data& data) {
  (void)model;
  MatX<double>& H = data.D_factor;
  H = data.D;
  const std::vector<int>& parent = data.velocity_parent;
  // leaves first; every update touches only (descendant, ancestor) entries
  for (auto t = data.velocity_tree_order.rbegin(); t != data.velocity_tree_order.rend(); ++t) {
    const int k = *t;
    if (!(H(k, k) > 0)) {
      throw ArgumentError("compute_forward_dynamics: the mass matrix is not positive definite");
    }
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const double a = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = parent[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

void solve_mass_matrix(const Model& model, const Data& data, VecX<double>& b) {
  (void)model;
  const MatX<double>& H = data.D_factor;
  const std::vector<int>& parent = data.velocity_parent;
  const std::vector<int>& order = data.velocity_tree_order;
  // L^T y = b, leaves first; then diag; then L x = y, root first
  for (auto t = order.rbegin(); t != order.rend(); ++t) {
    for (int i = parent[*t]; i >= 0; i = parent[i]) b[i] -= H(*t, i) * b[*t];
  }
  for (int k = 0; k < b.size(); ++k) b[k] /= H(k, k);
  for (const int k : order) {
    for (int i = parent[k]; i >= 0; i = parent[i]) b[k] -= H(k, i) * b[i];
  }
}

const VecX<double>& compute_forward_dynamics_tau(const Model& model, Data& data,
                                                 const VecRef<double>& q,
                                                 const VecRef<double>& qd,
                                                 const VecRef<double>& tau) {
  detail::check_size("compute_forward_dynamics", "tau", tau.size(), "nv", model.nv);
  // rhs = tau - (C qd + G): one Newton-Euler sweep at zero acceleration
  detail::rnea_pass<double>(model, data, q, qd, nullptr, true, data.rhs);
  data.qdd = tau - data.rhs;
  compute_mass_matrix(model, data, q);
  factor_mass_matrix(model, data);
  solve_mass_matrix(model, data, data.qdd);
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
