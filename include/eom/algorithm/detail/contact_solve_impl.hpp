// The linear algebra shared by constrained dynamics and impacts: with D and J
// computed, factor D along the tree, form D^-1 J^T and the contact-space
// inverse inertia J D^-1 J^T for the active rows, and Cholesky-factor the
// latter in place (no allocation). Included only by src/algorithm/*.cpp.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <type_traits>

#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/detail/mass_matrix_factor_impl.hpp"
#include "eom/model/add_contact.hpp"

namespace eom {
namespace detail {

// Which contact makes the active set lose rank, in the user's names (error
// path only: allocates).
[[noreturn]] inline void throw_redundant_named(const char* function, const Model& model, const Data& data, ContactSet active) {
  std::vector<int> rows;
  std::string before;
  Eigen::Index rank = 0;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!active.contains(c)) continue;
    const int dim = contact_dim(model.contact_type[c]);
    for (int r = 0; r < dim; ++r) rows.push_back(model.contact_row[c] + r);
    MatX<double> J(static_cast<Eigen::Index>(rows.size()), model.nv);
    for (std::size_t k = 0; k < rows.size(); ++k) J.row(static_cast<Eigen::Index>(k)) = data.contact_J.row(rows[k]);
    Eigen::FullPivLU<MatX<double>> lu(J);
    lu.setThreshold(1e-9);
    const Eigen::Index now = lu.rank();
    if (now < rank + dim) {
      std::string why = "contact '" + model.contact_name[c] + "' holds " + std::to_string(rank + dim - now) + " of its " +
                        std::to_string(dim) + " directions already held";
      why += before.empty() ? std::string(" by the robot's joints (it cannot move that way)") : " by " + before;
      if (model.contact_type[c] == ContactType::kPoint && planar_problem(model).empty()) {
        why += "; in a planar model use type planar_point";
      }
      throw ArgumentError(std::string(function) + ": the active contacts' Jacobian loses rank here: " + why +
                          "; leave a redundant contact out");
    }
    rank = now;
    before += (before.empty() ? "'" : ", '") + model.contact_name[c] + "'";
  }
  throw ArgumentError(std::string(function) + ": the active contacts' inverse inertia J D^-1 J^T is nearly singular: their "
                      "rows are nearly dependent at this configuration (say, two feet of coinciding legs)");
}

template <typename Scalar>
[[noreturn]] void throw_redundant(const char* function, const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data,
                                  ContactSet active) {
  if constexpr (std::is_same_v<Scalar, double>) {
    throw_redundant_named(function, model, data, active);
  } else {  // other scalars (automatic differentiation) say less
    throw ArgumentError(std::string(function) + ": the active contacts' Jacobian loses rank here; leave a redundant contact out");
  }
}

// M = L L^T in M's lower triangle, unpivoted, for scalars that cannot be
// compared (codegen's Traced: Eigen's LLT tests its pivots' values). The
// generated code's precondition is then the active contacts' full rank.
template <typename Block>
void cholesky_lower_in_place(Block&& M, int m) {
  using std::sqrt;  // and the scalar's own, by argument-dependent lookup
  for (int j = 0; j < m; ++j) {
    for (int k = 0; k < j; ++k) M(j, j) -= M(j, k) * M(j, k);
    M(j, j) = sqrt(M(j, j));
    for (int i = j + 1; i < m; ++i) {
      for (int k = 0; k < j; ++k) M(i, j) -= M(i, k) * M(j, k);
      M(i, j) /= M(j, j);
    }
  }
}

// Steps above; returns m, the number of active rows (data.active_row[0..m)).
// With D = L^T diag L: Y = L^-T J^T (half a solve per row, on one branch of
// the tree), J D^-1 J^T = Y^T diag^-1 Y.
template <typename Scalar>
int factor_contact_system(const char* function, const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                          ContactSet active) {
  factor_mass_matrix(function, model, data);
  int m = 0;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!active.contains(c)) continue;
    for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) data.active_row[static_cast<std::size_t>(m++)] = model.contact_row[c] + r;
  }
  for (int a = 0; a < m; ++a) {
    auto column = data.contact_Y.col(a);
    column = data.contact_J.row(data.active_row[static_cast<std::size_t>(a)]).transpose();
    solve_factor_transposed(data, column);
  }
  if (m == 0) return 0;
  // scaled by diag^-1/2 so that the product is symmetric by construction
  data.scratch_v = data.D_factor.diagonal().cwiseSqrt().cwiseInverse();
  for (int a = 0; a < m; ++a) data.contact_Y.col(a).array() *= data.scratch_v.array();
  auto M = data.contact_inverse_inertia.topLeftCorner(m, m);
  M.template triangularView<Eigen::Lower>() = data.contact_Y.leftCols(m).transpose() * data.contact_Y.leftCols(m);
  if constexpr (is_comparable_v<Scalar>) {
    Scalar largest = Scalar(0);
    for (int a = 0; a < m; ++a) largest = std::max(largest, M(a, a));
    Eigen::Ref<MatX<Scalar>> in_place(M);
    Eigen::LLT<Eigen::Ref<MatX<Scalar>>, Eigen::Lower> llt(in_place);
    // a pivot at round-off level is a lost rank, not a stiff contact
    bool singular = llt.info() != Eigen::Success || !(largest > 0);
    for (int a = 0; a < m && !singular; ++a) singular = !(M(a, a) * M(a, a) > Scalar(1e-11) * largest);
    if (singular) throw_redundant(function, model, data, active);
  } else {
    cholesky_lower_in_place(M, m);
  }
  return m;
}

// J_a D^-1 b for the active rows, into data.contact_rhs: b is overwritten by
// diag^-1/2 L^-T b.
template <typename Scalar, typename Vector>
void project_on_contacts(DataTpl<Scalar>& data, int m, Vector&& b) {
  solve_factor_transposed(data, b);
  b.array() *= data.scratch_v.array();
  data.contact_rhs.head(m).noalias() = data.contact_Y.leftCols(m).transpose() * b;
}

// x = (J D^-1 J^T)^-1 x for the first m entries of data.contact_rhs.
template <typename Scalar>
void solve_contact_system(DataTpl<Scalar>& data, int m) {
  if (m == 0) return;
  const auto L = data.contact_inverse_inertia.topLeftCorner(m, m).template triangularView<Eigen::Lower>();
  auto x = data.contact_rhs.head(m);
  L.solveInPlace(x);
  L.transpose().solveInPlace(x);
}

// x = D^-1 (x + J_a^T l) with l the first m entries of data.contact_rhs: the
// last step of every solve with contacts (l a force, an impulse or their change).
template <typename Scalar, typename Vector>
void solve_with_contact_forces(DataTpl<Scalar>& data, int m, Vector&& x) {
  for (int a = 0; a < m; ++a) {
    x.noalias() += data.contact_J.row(data.active_row[static_cast<std::size_t>(a)]).transpose() * data.contact_rhs[a];
  }
  solve_mass_matrix(data, x);
}

// One column of the KKT system [D -J_a^T; J_a 0] [x; l] = [r1; r2]: x holds r1
// on entry and the solution on exit, data.contact_rhs[0..m) r2 and then l:
//   l = (J D^-1 J^T)^-1 (r2 - J D^-1 r1),  x = D^-1 (r1 + J^T l).
// work: an nv vector of scratch.
template <typename Scalar, typename X, typename Work>
void solve_contact_kkt(DataTpl<Scalar>& data, int m, X&& x, Work&& work) {
  if (m > 0) {
    work = x;
    solve_factor_transposed(data, work);
    work.array() *= data.scratch_v.array();
    data.contact_rhs.head(m).noalias() -= data.contact_Y.leftCols(m).transpose() * work;
    solve_contact_system(data, m);
  }
  solve_with_contact_forces(data, m, x);
}

// The KKT system for many columns at once: R1 (nv x n, row-major) holds the
// upper right-hand sides and then x, R2 (m x n) the lower ones and then l:
//   X = D^-1 R1 row-wise, l = (J D^-1 J^T)^-1 (R2 - J X), x = X + D^-1 J^T l,
// with D^-1 J^T = L^-1 diag^-1/2 Y from the contact system's half solves (into
// data.contact_Dinv_Jt).
template <typename Scalar, typename Upper, typename Lower>
void solve_contact_kkt_columns(DataTpl<Scalar>& data, int m, Upper&& R1, Lower&& R2) {
  solve_mass_matrix_rows(data, R1);
  if (m == 0) return;
  for (int a = 0; a < m; ++a) {
    R2.row(a).noalias() -= data.contact_J.row(data.active_row[static_cast<std::size_t>(a)]) * R1;
  }
  const auto L = data.contact_inverse_inertia.topLeftCorner(m, m).template triangularView<Eigen::Lower>();
  L.solveInPlace(R2);
  L.transpose().solveInPlace(R2);
  auto W = data.contact_Dinv_Jt.leftCols(m);
  for (int a = 0; a < m; ++a) {
    auto w = W.col(a);
    w = data.contact_Y.col(a).cwiseProduct(data.scratch_v);
    solve_factor(data, w);
  }
  R1.noalias() += W * R2;
}

// The number of active rows that factor_contact_system counted for `active`.
template <typename Scalar>
int active_rows(const ModelTpl<Scalar>& model, ContactSet active) {
  int m = 0;
  for (int c = 0; c < model.ncontact; ++c) {
    if (active.contains(c)) m += contact_dim(model.contact_type[c]);
  }
  return m;
}

}  // namespace detail
}  // namespace eom
