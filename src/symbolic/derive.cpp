// The model route: the same algorithms as the numeric path, on the symbolic
// model (D, C, G, B, energies, inverse dynamics), and Craig's form.
#include "eom/symbolic/derive.hpp"

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/energy.hpp"
#include "eom/algorithm/gravity.hpp"
#include "eom/algorithm/jacobian.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/symbolic/build_model.hpp"
#include "eom/model/data.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <functional>
#include <map>
#include <random>

#include <fmt/format.h>

#include "derive_support.hpp"

namespace eom {

using namespace detail;

Equations derive_equations(const SymbolicModel& sm, const std::set<std::string>& only) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  const auto wanted = [&](const std::string& t) { return only.empty() || only.count(t) != 0; };
  // d.eq, not the binding: clang before 16 cannot capture structured bindings
  const auto add = [&d](const std::string& name, const std::string& description, ExMatrix value) {
    add_term(d.eq, name, description, std::move(value));
  };
  if (wanted("P") || wanted("Pdot")) {
    compute_velocities(model, data, q, qd);
    if (wanted("P")) add("P", "centre of mass of each body, world frame (columns: bodies)", to_ex(data.P));
    if (wanted("Pdot")) add("Pdot", "velocity of each centre of mass (columns: bodies)", to_ex(data.Pdot));
  }
  if (wanted("T")) add("T", "kinetic energy", scalar(compute_kinetic_energy(model, data, q, qd)));
  if (wanted("U")) add("U", "potential energy", scalar(compute_potential_energy(model, data, q)));
  if (wanted("D")) add("D", "mass matrix", to_ex(compute_mass_matrix(model, data, q)));
  if (wanted("C")) add("C", "Coriolis matrix, Christoffel symbols of the first kind", to_ex(compute_coriolis_matrix(model, data, q, qd)));
  if (wanted("Cqd")) add("Cqd", "C(q, qd) qd", to_ex(compute_coriolis_vector(model, data, q, qd)));
  if (wanted("G")) add("G", "gravity vector dU/dq", to_ex(compute_gravity(model, data, q)));
  if (wanted("B")) add("B", "input matrix (d q_act / d q)^T", to_ex(model.input_matrix));
  return std::move(eq);  // eq names d.eq
}

Equations derive_craig(const SymbolicModel& sm, bool partials) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  const MatX<Sym> M = compute_mass_matrix(model, data, q);
  const int n = model.nv;
  // m_ijk = dM_ij / dq_k, exact (TrigPoly differentiates its canonical form)
  std::vector<MatX<Sym>> dM(static_cast<std::size_t>(n), MatX<Sym>(n, n));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) dM[k](i, j) = dM[k](j, i) = M(i, j).diff(sm.q[static_cast<std::size_t>(k)]);
  const auto m = [&](int i, int j, int k) -> const Sym& { return dM[static_cast<std::size_t>(k)](i, j); };
  MatX<Sym> centrifugal(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) centrifugal(i, j) = m(i, j, j) - m(j, j, i) / Sym(2);
  const int pairs = n * (n - 1) / 2;
  MatX<Sym> coriolis(n, pairs);
  ExMatrix pair_list(pairs, 1);
  int column = 0;
  for (int j = 0; j < n; ++j) {
    for (int k = j + 1; k < n; ++k, ++column) {
      pair_list(column, 0) = sm.qd[static_cast<std::size_t>(j)] * sm.qd[static_cast<std::size_t>(k)];
      for (int i = 0; i < n; ++i) coriolis(i, column) = m(i, j, k) + m(i, k, j) - m(j, k, i);
    }
  }
  add_term(eq, "M", "mass matrix", to_ex(M));
  add_term(eq, "centrifugal", "centrifugal matrix: coefficients of qd_j^2", to_ex(centrifugal));
  add_term(eq, "coriolis", "Coriolis matrix: coefficients of the products in coriolis_pairs", to_ex(coriolis));
  add_term(eq, "coriolis_pairs", "the velocity products qd_j qd_k, j < k, in column order", pair_list);
  add_term(eq, "G", "gravity vector", to_ex(compute_gravity(model, data, q)));
  if (partials) {
    for (int k = 0; k < n; ++k) {
      add_term(eq, "dM_d" + model.coordinate_name[static_cast<std::size_t>(k)],
               "partial derivatives m_ijk = dM_ij/dq_k for q_k = " + model.coordinate_name[static_cast<std::size_t>(k)],
               to_ex(dM[static_cast<std::size_t>(k)]));
    }
  }
  return std::move(eq);
}


}  // namespace eom
