// Which terms a derivation computes and prints: their standard order, the
// partials, --only, and the forward-dynamics partials from the others.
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

const std::vector<std::string>& standard_term_order() {
  static const std::vector<std::string> order = {"P", "Pdot", "T", "U", "D", "C", "Cqd", "G", "B"};
  return order;
}

const std::vector<std::string>& partial_terms() {
  static const std::vector<std::string> terms = {"dG_dq",   "dCqd_dq", "dCqd_dv",  "dtau_dq",
                                                 "dtau_dv", "dqdd_dq", "dqdd_dv", "dqdd_dtau"};
  return terms;
}

const std::vector<std::string>& selectable_terms() {
  static const std::vector<std::string> terms = [] {
    std::vector<std::string> t = standard_term_order();
    t.push_back("tau");
    for (const std::string& p : partial_terms()) t.push_back(p);
    return t;
  }();
  return terms;
}

namespace {

// the term a partial differentiates ("dtau_dq" -> "tau") and by what ("q" or "v")
std::pair<std::string, std::string> partial_of(const std::string& partial) {
  const std::size_t bar = partial.find('_');
  return {partial.substr(1, bar - 1), partial.substr(bar + 2)};
}

}  // namespace

void check_partials_fit(const std::set<std::string>& only, int nv) {
  constexpr int kMaxSize = 6;  // the closed-form forward-dynamics partials stay readable up to this many velocities
  bool forward = false;
  for (const std::string& t : only) forward = forward || t.rfind("dqdd_", 0) == 0;
  if (forward && nv > kMaxSize) {
    throw ArgumentError(fmt::format("the closed-form forward-dynamics partials are for models of at most {} velocities "
                                    "(this one has {}; D^-1 by cofactors grows as n!): eom eval --derivatives evaluates "
                                    "them for any model",
                                    kMaxSize, nv));
  }
}

std::set<std::string> terms_needed(const std::set<std::string>& only) {
  std::set<std::string> needed;
  for (const std::string& t : only) {
    const bool partial = std::find(partial_terms().begin(), partial_terms().end(), t) != partial_terms().end();
    const std::string base = partial ? partial_of(t).first : t;
    if (base == "tau" || base == "qdd") {
      needed.insert({"D", "Cqd", "G"});
    } else {
      needed.insert(base);
    }
  }
  return needed;
}

namespace {

// d f / d x of a column f, column k by x_k, expanded
ExMatrix jacobian_of(const ExMatrix& f, const std::vector<GiNaC::symbol>& x) {
  const int n = static_cast<int>(x.size());
  ExMatrix out(f.rows, n);
  for (int i = 0; i < f.rows; ++i) {
    for (int k = 0; k < n; ++k) out(i, k) = f(i, 0).diff(x[static_cast<std::size_t>(k)]).expand();
  }
  return out;
}

// The cofactors of a symmetric matrix M (D) and its determinant, in TrigPoly
// arithmetic (so sin^2 + cos^2 = 1 and angle sums recombine as they go, and
// the work budget counts): each minor by Laplace expansion along its rows,
// memoised over the set of columns left (n 2^n products per removed row);
// M symmetric, so C is too and only its upper triangle is expanded.
struct Cofactors {
  std::vector<std::vector<TrigPoly>> C;  // C[i][j] = (-1)^(i+j) det(M without row i, column j)
  TrigPoly det;
};

Cofactors cofactors(const std::vector<std::vector<TrigPoly>>& M) {
  const int n = static_cast<int>(M.size());
  Cofactors out{std::vector<std::vector<TrigPoly>>(n, std::vector<TrigPoly>(n)), TrigPoly(0)};
  for (int removed_row = 0; removed_row < n; ++removed_row) {
    std::vector<int> rows;
    for (int r = 0; r < n; ++r) {
      if (r != removed_row) rows.push_back(r);
    }
    // det of rows[depth..] on the columns of `mask`, depth = n - 1 - popcount(mask)
    std::map<unsigned, TrigPoly> memo;
    const std::function<TrigPoly(unsigned)> minor = [&](unsigned mask) -> TrigPoly {
      if (mask == 0) return TrigPoly(1);
      const auto found = memo.find(mask);
      if (found != memo.end()) return found->second;
      const int depth = n - 1 - __builtin_popcount(mask);
      TrigPoly sum(0);
      int position = 0;
      for (int c = 0; c < n; ++c) {
        if ((mask & (1u << c)) == 0) continue;
        const TrigPoly& entry = M[static_cast<std::size_t>(rows[static_cast<std::size_t>(depth)])][static_cast<std::size_t>(c)];
        if (!entry.is_zero()) {
          const TrigPoly term = entry * minor(mask & ~(1u << c));
          if (position % 2 == 0) sum += term; else sum -= term;
        }
        ++position;
      }
      return memo.emplace(mask, sum).first->second;
    };
    const unsigned all = (1u << n) - 1;
    for (int c = removed_row; c < n; ++c) {
      TrigPoly m = minor(all & ~(1u << c));
      const auto i = static_cast<std::size_t>(removed_row), j = static_cast<std::size_t>(c);
      out.C[i][j] = (removed_row + c) % 2 == 0 ? m : -m;
      out.C[j][i] = out.C[i][j];
    }
  }
  for (int c = 0; c < n; ++c) out.det += M[0][static_cast<std::size_t>(c)] * out.C[0][static_cast<std::size_t>(c)];
  return out;
}

// dqdd/dtau = D^-1 and dqdd/dq, dqdd/dqd = -D^-1 dtau/dq, -D^-1 dtau/dqd at
// qdd the forward dynamics' acceleration: each entry one numerator over det D
// (D^-1 = adj D / det D, D symmetric)
void add_forward_dynamics_partials(Equations& eq, const std::set<std::string>& only) {
  const ExMatrix& D = eq.terms.at("D");
  const int n = D.rows;
  check_partials_fit(only, n);
  const ExMatrix& tau = eq.terms.at("tau");
  std::vector<std::pair<std::string, ExMatrix>> wanted;  // numerators' right factors: dtau/dx, or -1 for dtau
  if (only.count("dqdd_dq") != 0) wanted.emplace_back("dqdd_dq", jacobian_of(tau, eq.q));
  if (only.count("dqdd_dv") != 0) wanted.emplace_back("dqdd_dv", jacobian_of(tau, eq.qd));
  if (only.count("dqdd_dtau") != 0) {
    ExMatrix minus_one(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) minus_one(i, j) = i == j ? -1 : 0;
    wanted.emplace_back("dqdd_dtau", minus_one);
  }
  std::vector<GiNaC::ex> all;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) all.push_back(D(i, j));
  for (const auto& w : wanted)
    for (int i = 0; i < w.second.rows; ++i)
      for (int j = 0; j < w.second.cols; ++j) all.push_back(w.second(i, j));
  const AngleSet angles(angles_in(all, eq.q));
  const AngleScope scope(angles);
  std::vector<std::vector<TrigPoly>> M(static_cast<std::size_t>(n), std::vector<TrigPoly>(static_cast<std::size_t>(n)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = TrigPoly::from_ex(D(i, j));
  const Cofactors adj = cofactors(M);
  const GiNaC::ex det = adj.det.to_ex();
  for (const auto& [name, right] : wanted) {
    std::vector<std::vector<TrigPoly>> R(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < right.cols; ++k) R[static_cast<std::size_t>(j)].push_back(TrigPoly::from_ex(right(j, k)));
    ExMatrix out(n, right.cols);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < right.cols; ++k) {
        TrigPoly numerator(0);
        for (int j = 0; j < n; ++j) {
          const TrigPoly& r = R[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
          if (!r.is_zero()) numerator -= adj.C[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] * r;
        }
        out(i, k) = numerator.is_zero() ? GiNaC::ex(0) : numerator.to_ex() / det;
      }
    }
    const std::string by = name == "dqdd_dq" ? "q" : name == "dqdd_dv" ? "qd" : "tau";
    eq.order.push_back(name);
    eq.descriptions[name] = "d qdd / d " + by + " of the forward dynamics (column k: by " + by + "_k)" +
                            (by == "tau" ? ", D^-1" : ", at qdd the forward dynamics' acceleration");
    eq.terms[name] = out;
  }
}

}  // namespace

void add_requested_terms(Equations& eq, const std::set<std::string>& only) {
  bool tau = only.count("tau") != 0;
  for (const std::string& p : partial_terms()) {
    const std::string of = partial_of(p).first;
    tau = tau || (only.count(p) != 0 && (of == "tau" || of == "qdd"));
  }
  if (tau && eq.terms.count("tau") == 0) add_inverse_dynamics(eq);
  bool forward = false;
  for (const std::string& p : partial_terms()) {
    if (only.count(p) == 0) continue;
    if (eq.q.size() != eq.qd.size()) {
      throw ArgumentError("the closed-form partial " + p + " needs a model whose q has no quaternion (nq = nv); "
                          "eom eval --derivatives evaluates it for floating bases");
    }
    const auto [term, by] = partial_of(p);
    if (term == "qdd") {
      forward = true;
      continue;
    }
    eq.order.push_back(p);
    eq.descriptions[p] = "d " + term + " / d " + (by == "q" ? std::string("q") : std::string("qd")) + " (column k: by " +
                         (by == "q" ? std::string("q_k") : std::string("qd_k")) + ")";
    eq.terms[p] = jacobian_of(eq.terms.at(term), by == "q" ? eq.q : eq.qd);
  }
  if (forward) add_forward_dynamics_partials(eq, only);
}

void add_inverse_dynamics(Equations& eq) {
  const ExMatrix& D = eq.terms.at("D");
  const ExMatrix& Cqd = eq.terms.at("Cqd");
  const ExMatrix& G = eq.terms.at("G");
  if (eq.qdd.empty()) {
    for (const GiNaC::symbol& q : eq.q) eq.qdd.push_back(GiNaC::symbol(q.get_name() + "ddot"));
  }
  ExMatrix tau(D.rows, 1);
  for (int i = 0; i < D.rows; ++i) {
    GiNaC::ex sum = Cqd(i, 0) + G(i, 0);
    for (int j = 0; j < D.cols; ++j) sum += D(i, j) * eq.qdd[static_cast<std::size_t>(j)];
    tau(i, 0) = sum.expand();
  }
  eq.order.push_back("tau");
  eq.descriptions["tau"] = "inverse dynamics D(q) qdd + C(q, qd) qd + G(q)";
  eq.terms["tau"] = tau;
}

void select_terms(Equations& eq, const std::set<std::string>& only) {
  if (only.empty()) return;
  std::vector<std::string> order;
  for (const std::string& t : eq.order) {
    if (only.count(t) != 0) {
      order.push_back(t);
    } else {
      eq.terms.erase(t);
      eq.descriptions.erase(t);
    }
  }
  eq.order = order;
  // accelerations are arguments only where tau (or its partials, or Y) is printed
  if (eq.terms.count("tau") == 0 && eq.terms.count("Y") == 0 && eq.terms.count("dtau_dq") == 0 &&
      eq.terms.count("dtau_dv") == 0 && eq.terms.count("dqdd_dq") == 0 && eq.terms.count("dqdd_dv") == 0) {
    eq.qdd.clear();
  }
}

GiNaC::lst Equations::point(const std::vector<double>& q_values,
                            const std::vector<double>& qd_values) const {
  GiNaC::lst out;
  for (std::size_t k = 0; k < q.size() && k < q_values.size(); ++k) out.append(q[k] == q_values[k]);
  for (std::size_t k = 0; k < qd.size() && k < qd_values.size(); ++k) out.append(qd[k] == qd_values[k]);
  for (const SymbolicParameter& p : parameters) out.append(p.symbol == p.value);
  return out;
}

}  // namespace eom
