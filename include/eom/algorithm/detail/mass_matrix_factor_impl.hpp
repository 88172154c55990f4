// Template bodies of factor_mass_matrix / solve_mass_matrix (forward_dynamics.hpp),
// shared with the constrained algorithms; included only by src/algorithm/*.cpp.
#pragma once

#include <type_traits>
#include <utility>

#include "eom/core/check.hpp"
#include "eom/model/data.hpp"
#include "eom/model/model.hpp"

namespace eom {
namespace detail {

// Whether a scalar holds a value that can be compared. Codegen's Traced holds
// an expression: it skips the tests below, and its generated code states
// their precondition (D positive definite) instead.
template <typename S, typename = void>
struct is_comparable : std::false_type {};
template <typename S>
struct is_comparable<S, std::void_t<decltype(bool(std::declval<const S&>() > std::declval<const S&>()))>> : std::true_type {};
template <typename S>
inline constexpr bool is_comparable_v = is_comparable<S>::value;

// Why D is singular, in the user's names: the joint whose subtree carries no
// mass or inertia along it (built only on the error path).
template <typename Scalar>
[[noreturn]] void throw_singular(const char* function, const ModelTpl<Scalar>& model, int link, bool finite = true) {
  // not a number: the state (a huge or non-finite coordinate), not the model
  if (!finite) throw ArgumentError(std::string(function) + ": the mass matrix is not finite at this configuration (a coordinate too large?)");
  const bool free = model.joint_type[link] == JointType::kFree;
  throw ArgumentError(std::string(function) + ": the mass matrix is singular: " +
                      (free ? "the free joint" : "coordinate '" + model.coordinate_name[model.joint_q_index[link]] + "'") + " of link '" +
                      model.link_name[link] + "' moves no mass or inertia" + (free ? " in some direction" : "") +
                      "; give link '" + model.link_name[link] + "' or a link below it a mass and inertia");
}

template <typename Scalar>
int link_of_velocity(const ModelTpl<Scalar>& model, int v) {
  for (int i = 0; i < model.nlink; ++i) {
    const int v0 = model.joint_v_index[i];
    if (v0 >= 0 && v >= v0 && v < v0 + joint_nv(model.joint_type[i])) return i;
  }
  return 0;
}

// D = L^T diag L along the tree (Featherstone's LTDL, RBDA sec. 6.5), in data.D_factor.
template <typename Scalar>
void factor_mass_matrix(const char* function, const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  MatX<Scalar>& H = data.D_factor;
  H = data.D;
  const std::vector<int>& parent = data.velocity_parent;
  // leaves first; every update touches only (descendant, ancestor) entries
  for (auto t = data.velocity_tree_order.rbegin(); t != data.velocity_tree_order.rend(); ++t) {
    const int k = *t;
    if constexpr (is_comparable_v<Scalar>) {
      if (!(H(k, k) > 0)) {
        bool finite = true;
        if constexpr (std::is_same_v<Scalar, double>) finite = data.D.allFinite();
        throw_singular(function, model, link_of_velocity(model, k), finite);
      }
    }
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const Scalar a = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = parent[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

// y = L^-T b in place (leaves first). Entries that are zero are skipped: a
// contact Jacobian's column lives on one branch, and stays there.
template <typename Scalar, typename Vector>
void solve_factor_transposed(const DataTpl<Scalar>& data, Vector&& b) {
  const MatX<Scalar>& H = data.D_factor;
  const std::vector<int>& parent = data.velocity_parent;
  const std::vector<int>& order = data.velocity_tree_order;
  for (auto t = order.rbegin(); t != order.rend(); ++t) {
    const Scalar bk = b[*t];
    if (bk == Scalar(0)) continue;
    for (int i = parent[*t]; i >= 0; i = parent[i]) b[i] -= H(*t, i) * bk;
  }
}

// x = L^-1 b in place (roots first).
template <typename Scalar, typename Vector>
void solve_factor(const DataTpl<Scalar>& data, Vector&& b) {
  const MatX<Scalar>& H = data.D_factor;
  const std::vector<int>& parent = data.velocity_parent;
  for (const int k : data.velocity_tree_order) {
    for (int i = parent[k]; i >= 0; i = parent[i]) b[k] -= H(k, i) * b[i];
  }
}

// D x = b in place, with the factor above: L^T y = b, then diag, then L x = y.
template <typename Scalar, typename Vector>
void solve_mass_matrix(const DataTpl<Scalar>& data, Vector&& b) {
  const MatX<Scalar>& H = data.D_factor;
  solve_factor_transposed(data, b);
  for (Eigen::Index k = 0; k < b.size(); ++k) b[k] /= H(k, k);
  solve_factor(data, b);
}

// D X = B in place for many right-hand sides at once, B row-major (or a
// block of one): every step of solve_mass_matrix becomes one contiguous
// (vectorised) row update.
template <typename Scalar, typename Rows>
void solve_mass_matrix_rows(const DataTpl<Scalar>& data, Rows&& B) {
  const MatX<Scalar>& H = data.D_factor;
  const std::vector<int>& parent = data.velocity_parent;
  const std::vector<int>& order = data.velocity_tree_order;
  for (auto t = order.rbegin(); t != order.rend(); ++t) {
    for (int i = parent[*t]; i >= 0; i = parent[i]) B.row(i) -= H(*t, i) * B.row(*t);
  }
  for (Eigen::Index k = 0; k < B.rows(); ++k) B.row(k) /= H(k, k);
  for (const int k : order) {
    for (int i = parent[k]; i >= 0; i = parent[i]) B.row(k) -= H(k, i) * B.row(i);
  }
}

}  // namespace detail
}  // namespace eom
