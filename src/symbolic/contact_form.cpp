// Closed forms of contacts: positions, Jacobians, dJ/dt qd, the
// constrained dynamics and the impact map.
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

namespace {

// the impact map's symbolic solve stays small up to this many unknowns
// (the seed's biped striking with one foot: 5 + 2)
constexpr int kImpactMapMaxSize = 10;

// Delta(q), with qd+ = Delta qd- for the plastic impact that holds `rows`:
// [D -J^T; J 0] [qd+; Lambda] = [D qd-; 0] solved by GiNaC as rational
// functions of the sines and cosines, then each numerator and denominator
// put back into TrigPoly's canonical form (sin^2 + cos^2 = 1 and angle sums
// recombine), so the result reads like the textbook's.
struct ImpactMap {
  ExMatrix delta;   // (nv x nv)
  ExMatrix impulse; // Lambda = impulse qd- (m x nv)
};

GiNaC::ex canonical_ratio(const GiNaC::ex& e) {
  const GiNaC::ex nd = GiNaC::normal(e).numer_denom();
  const GiNaC::ex n = TrigPoly::from_ex(nd.op(0).expand()).to_ex(), d = TrigPoly::from_ex(nd.op(1).expand()).to_ex();
  if (n.is_zero()) return 0;
  return GiNaC::normal(n / d);
}

ImpactMap impact_map(const MatX<Sym>& D, const MatX<Sym>& J) {
  const auto n = static_cast<unsigned>(D.rows()), m = static_cast<unsigned>(J.rows());
  GiNaC::matrix K(n + m, n + m), rhs(n + m, n), vars(n + m, n);
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; j < n; ++j) {
      K(i, j) = D(i, j).to_ex();
      rhs(i, j) = K(i, j);
    }
  }
  for (unsigned a = 0; a < m; ++a) {
    for (unsigned j = 0; j < n; ++j) {
      K(n + a, j) = J(a, j).to_ex();
      K(j, n + a) = -K(n + a, j);
    }
  }
  for (unsigned i = 0; i < n + m; ++i)
    for (unsigned j = 0; j < n; ++j) vars(i, j) = GiNaC::symbol();
  const GiNaC::matrix X = K.solve(vars, rhs, GiNaC::solve_algo::gauss);
  ImpactMap out{ExMatrix(static_cast<int>(n), static_cast<int>(n)), ExMatrix(static_cast<int>(m), static_cast<int>(n))};
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) out.delta(static_cast<int>(i), static_cast<int>(j)) = canonical_ratio(X(i, j));
  for (unsigned a = 0; a < m; ++a)
    for (unsigned j = 0; j < n; ++j) out.impulse(static_cast<int>(a), static_cast<int>(j)) = canonical_ratio(X(n + a, j));
  return out;
}

}  // namespace

Equations derive_contacts(const SymbolicModel& sm, const std::vector<std::string>& contacts, bool impact,
                          std::string* why_no_impact_map, bool impact_partials) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  ContactSet held;
  for (const std::string& name : contacts) {
    const auto at = std::find(model.contact_name.begin(), model.contact_name.end(), name);
    if (at == model.contact_name.end()) {
      throw InputError({"--contact", 0}, "no contact '" + name + "' in model '" + model.name + "'" +
                                             (model.ncontact == 0 ? std::string(" (it has no contacts)") : did_you_mean(name, model.contact_name)));
    }
    held.insert(static_cast<int>(at - model.contact_name.begin()));
  }
  compute_contact_kinematics(model, data, q, qd);
  std::vector<int> rows;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!held.contains(c)) continue;
    const int dim = contact_dim(model.contact_type[c]);
    const int row = model.contact_row[c];
    const std::string& name = model.contact_name[c];
    const std::string axes = dim == 2 ? "x, y" : "x, y, z";
    const MatX<Sym> p = data.contact_p_W.col(c).head(dim), J = data.contact_J.middleRows(row, dim),
                    Jdqd = data.contact_Jdqd.segment(row, dim);
    for (int r = 0; r < dim; ++r) rows.push_back(row + r);
    add_term(eq, "p_" + name, "position of contact '" + name + "' in the world (" + axes + ")", to_ex(p));
    add_term(eq, "J_" + name, "Jacobian of contact '" + name + "': its velocity (" + axes + ") = J qd", to_ex(J));
    add_term(eq, "Jdqd_" + name, "dJ/dt qd of contact '" + name + "': its acceleration = J qdd + dJ/dt qd", to_ex(Jdqd));
  }
  // the impact map only where its symbolic solve stays small and exists
  const auto m = static_cast<int>(rows.size());
  std::string why;
  bool planar_contacts = true;
  for (int c = 0; c < model.ncontact; ++c) planar_contacts = planar_contacts && (!held.contains(c) || model.contact_type[c] == ContactType::kPlanarPoint);
  if (!planar_contacts) {
    why = "it is printed for planar_point contacts of planar models";
  } else if (model.nv + m > kImpactMapMaxSize) {
    why = "its system has nv + rows = " + std::to_string(model.nv + m) + " > " + std::to_string(kImpactMapMaxSize) + " unknowns";
  } else {
    // independent rows, checked at a generic configuration
    GiNaC::lst at;
    for (int k = 0; k < model.nq; ++k) at.append(sm.q[static_cast<std::size_t>(k)] == 0.3 + 0.7 * k);
    for (const SymbolicParameter& p : sm.parameters) at.append(p.symbol == p.value);
    Eigen::MatrixXd Jn(m, model.nv);
    for (int r = 0; r < m; ++r)
      for (int k = 0; k < model.nv; ++k)
        Jn(r, k) = GiNaC::ex_to<GiNaC::numeric>(data.contact_J(rows[static_cast<std::size_t>(r)], k).to_ex().subs(at).evalf()).to_double();
    Eigen::FullPivLU<Eigen::MatrixXd> lu(Jn);
    lu.setThreshold(1e-9);
    if (lu.rank() < m) why = "the contacts' rows are not independent (they hold " + std::to_string(lu.rank()) + " of their " + std::to_string(m) + " directions)";
  }
  if (why_no_impact_map != nullptr) *why_no_impact_map = impact ? why : "";
  if (impact && why.empty() && !rows.empty()) {
    const MatX<Sym> D = compute_mass_matrix(model, data, q);
    MatX<Sym> J(static_cast<Eigen::Index>(rows.size()), model.nv);
    for (std::size_t r = 0; r < rows.size(); ++r) J.row(static_cast<Eigen::Index>(r)) = data.contact_J.row(rows[r]);
    const ImpactMap map = impact_map(D, J);
    std::string names;
    for (const std::string& c : contacts) names += (names.empty() ? "" : ", ") + c;
    add_term(eq, "Delta", "impact map: qd+ = Delta(q) qd- when " + names + (contacts.size() == 1 ? " strikes" : " strike") + " (plastic impact)", map.delta);
    add_term(eq, "Lambda", "impulse map: the contact impulse (N s) = Lambda(q) qd-", map.impulse);
    if (impact_partials) {
      // d qd+ / dq_k = sum_j dDelta_ij/dq_k qd-_j, one denominator again
      const int n = model.nv;
      ExMatrix partial(n, n);
      for (int i = 0; i < n; ++i) {
        for (int k = 0; k < n; ++k) {
          GiNaC::ex sum = 0;
          for (int j = 0; j < n; ++j) {
            sum += map.delta(i, j).diff(sm.q[static_cast<std::size_t>(k)]) * sm.qd[static_cast<std::size_t>(j)];
          }
          partial(i, k) = canonical_ratio(sum);
        }
      }
      add_term(eq, "dqd_plus_dq", "d qd+ / d q of the impact map (column k: by q_k), qd+ = Delta(q) qd- with qd- the velocities qd",
               partial);
    }
  }
  return std::move(eq);
}


}  // namespace eom
