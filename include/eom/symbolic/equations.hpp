// Closed-form equations of motion: what `eom derive` and `eom lagrange`
// produce and every printer reads.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace eom {

/// A dense matrix of GiNaC expressions (a vector is one column, a scalar 1x1).
struct ExMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<GiNaC::ex> entries;  // row-major

  ExMatrix() = default;
  ExMatrix(int r, int c) : rows(r), cols(c), entries(static_cast<std::size_t>(r * c), 0) {}
  GiNaC::ex& operator()(int r, int c) { return entries[static_cast<std::size_t>(r * cols + c)]; }
  const GiNaC::ex& operator()(int r, int c) const {
    return entries[static_cast<std::size_t>(r * cols + c)];
  }
};

/// A named symbolic parameter kept in the results, with the value the model
/// file gives it (used to evaluate the closed forms).
struct SymbolicParameter {
  std::string name;
  GiNaC::symbol symbol;
  double value = 0;
};

/// The arithmetic an evaluation costs (the recursive form reports it).
struct OperationCount {
  long multiplications = 0;  // and divisions
  long additions = 0;        // and subtractions
  long functions = 0;        // sin, cos, sqrt
  OperationCount& operator+=(const OperationCount& o) {
    multiplications += o.multiplications;
    additions += o.additions;
    functions += o.functions;
    return *this;
  }
};

/// An intermediate variable of the recursive form: name = value, where value
/// uses the state, the parameters and earlier intermediates only.
struct Intermediate {
  GiNaC::symbol name;
  GiNaC::ex value;
};

/// The closed forms of a model's equations of motion.
struct Equations {
  std::string name;
  std::vector<GiNaC::symbol> q;         // coordinates, in order
  std::vector<GiNaC::symbol> qd;        // velocities, named q_i + "dot"
  std::vector<GiNaC::symbol> qdd;       // accelerations, q_i + "ddot" (regressor only)
  std::vector<SymbolicParameter> parameters;  // symbols left in the results
  std::vector<std::string> bodies;      // columns of P and Pdot
  std::vector<std::string> inputs;      // columns of B
  std::vector<std::string> order;       // term names in output order
  std::map<std::string, ExMatrix> terms;  // "P", "Pdot", "T", "U", "D", "C", "Cqd", "G", "B", ...
  std::map<std::string, std::string> descriptions;  // one line per term
  bool decimal_numbers = false;  // numbers came from decimals (URDF): print them so, where exact
  /// The recursive form: assignments in evaluation order that the terms'
  /// entries use (empty for the expanded forms), and what they cost.
  std::vector<Intermediate> intermediates;
  OperationCount operations;

  /// The intermediates that the entries of `term` need, directly or through
  /// others, in evaluation order (indices into `intermediates`).
  std::vector<std::size_t> intermediates_of(const std::string& term) const;

  /// Substitutions {q = ..., qd = ..., parameter = default} for numeric checks.
  GiNaC::lst point(const std::vector<double>& q_values, const std::vector<double>& qd_values) const;
};

/// Term names in the order outputs list them.
const std::vector<std::string>& standard_term_order();

/// The terms `--only` may name: the standard ones and "tau".
const std::vector<std::string>& selectable_terms();

/// Adds "tau" = D qdd + C qd + G, the inverse dynamics in closed form, with
/// acceleration symbols named after the coordinates (q1ddot, xddot). Needs
/// the terms D, Cqd and G.
void add_inverse_dynamics(Equations& eq);

/// The partial derivatives `--only` may also name, each of one term by q or qd:
/// dG_dq, dCqd_dq, dCqd_dv, dtau_dq, dtau_dv; and the forward dynamics'
/// dqdd_dq, dqdd_dv (-D^-1 dtau/dq, -D^-1 dtau/dqd, at qdd the forward
/// dynamics' acceleration) and dqdd_dtau (D^-1), each entry one numerator
/// over det D.
const std::vector<std::string>& partial_terms();

/// Throws ArgumentError if `only` names a forward-dynamics partial and the
/// model has more than 6 velocities (before anything is derived).
void check_partials_fit(const std::set<std::string>& only, int nv);

/// The terms to derive for `only`: the standard terms it names, and those
/// tau and the partials are made from (D, Cqd, G).
std::set<std::string> terms_needed(const std::set<std::string>& only);

/// After deriving terms_needed(only): adds tau and the partials `only` names.
/// A partial's column k is d/dq_k (or d/dqd_k) of the term; that is the
/// derivative along integrate()'s tangents only when q has no quaternion, so
/// partials of a model with nq != nv are refused (ArgumentError), and the
/// forward dynamics' for more than 6 velocities (D^-1 by cofactors). Its
/// TrigPoly arithmetic counts against the current WorkBudget.
void add_requested_terms(Equations& eq, const std::set<std::string>& only);

/// Keeps only the terms in `only` (all when it is empty), in output order.
void select_terms(Equations& eq, const std::set<std::string>& only);

}  // namespace eom
