// Internal: what the closed forms' derivations share (the symbolic scalar,
// conversions to expressions, the symbolic state, adding a term). Included by
// src/symbolic/'s derivation sources only.
#pragma once

#include <string>
#include <vector>

#include "eom/symbolic/derive.hpp"

namespace eom::detail {


using Sym = TrigPoly;

// the ten inertial parameters of a body, in pi's order, as named in closed forms
inline constexpr const char* kInertial[10] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

inline Vec3<Sym> vec3(const Expr3& e, const GiNaC::ex& substitutions) {
  return {Sym(e[0].subs(substitutions)), Sym(e[1].subs(substitutions)), Sym(e[2].subs(substitutions))};
}

// The magnitude of a monomial's constant factor (0.5 for 0.5*m*cos(q1),
// 0.5*sqrt(2) for sqrt(2)/2*cos(q1)): its factors that hold no symbol.
inline double coefficient_of(const GiNaC::ex& term) {
  GiNaC::ex c = 1;
  const auto symbol_free = [](const GiNaC::ex& f) {
    for (GiNaC::const_preorder_iterator it = f.preorder_begin(); it != f.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it)) return false;
    return true;
  };
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (std::size_t i = 0; i < term.nops(); ++i)
      if (symbol_free(term.op(i))) c *= term.op(i);
  } else if (symbol_free(term)) {
    c = term;
  }
  const GiNaC::ex v = GiNaC::evalf(c);
  return GiNaC::is_a<GiNaC::numeric>(v) ? std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) : 1.0;
}

inline std::vector<GiNaC::ex> terms_of(const GiNaC::ex& e) {
  std::vector<GiNaC::ex> out;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) out.push_back(e.op(i));
  } else if (!e.is_zero()) {
    out.push_back(e);
  }
  return out;
}

// Round-off of floating-point rotations: the Fourier coefficients (each
// monomial's number) below SymbolicModel::kRoundoff times the largest of
// the matrix are zero to the precision of the inputs.
inline MatX<Sym> without_roundoff(const MatX<Sym>& m) {
  double largest = 0;
  std::vector<std::vector<std::pair<GiNaC::ex, double>>> entries(static_cast<std::size_t>(m.size()));
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    for (const GiNaC::ex& t : terms_of(m(k).to_ex().expand())) {
      const double c = coefficient_of(t);
      largest = std::max(largest, c);
      entries[static_cast<std::size_t>(k)].push_back({t, c});
    }
  }
  MatX<Sym> out(m.rows(), m.cols());
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    GiNaC::ex kept = 0;
    for (const auto& [t, c] : entries[static_cast<std::size_t>(k)])
      if (c >= SymbolicModel::kRoundoff * largest) kept += t;
    out(k) = Sym::from_ex(kept);
  }
  return out;
}

// whether to_ex drops round-off (the model being derived is inexact)
inline thread_local bool drop_roundoff = false;

inline ExMatrix to_ex(const MatX<Sym>& in) {
  const MatX<Sym> m = drop_roundoff ? without_roundoff(in) : in;
  ExMatrix out(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out(r, c) = m(r, c).to_ex();
  return out;
}

inline ExMatrix scalar(const Sym& s) {
  MatX<Sym> m(1, 1);
  m(0, 0) = s;
  return to_ex(m);
}


// The symbolic state: q and qd as TrigPolys of their symbols.
inline void symbolic_state(const SymbolicModel& sm, VecX<Sym>& q, VecX<Sym>& qd) {
  q.resize(sm.model.nq);
  qd.resize(sm.model.nv);
  for (int k = 0; k < sm.model.nq; ++k) {
    q[k] = Sym(sm.q[static_cast<std::size_t>(k)]);
    qd[k] = Sym(sm.qd[static_cast<std::size_t>(k)]);
  }
}

// What every derivation starts from: the model's angles in scope, the result's
// names and symbols, a workspace, and the symbolic state q, qd.
struct Derivation {
  explicit Derivation(const SymbolicModel& sm)
      : scope(*sm.angles), roundoff(sm.inexact), model(sm.model), eq(equations_of(sm)), data(sm.model) {
    symbolic_state(sm, q, qd);
  }
  struct RoundoffScope {
    explicit RoundoffScope(bool on) : previous(drop_roundoff) { drop_roundoff = on; }
    ~RoundoffScope() { drop_roundoff = previous; }
    RoundoffScope(const RoundoffScope&) = delete;
    RoundoffScope& operator=(const RoundoffScope&) = delete;
    bool previous;
  };
  const AngleScope scope;
  const RoundoffScope roundoff;
  const SymModel& model;
  Equations eq;
  DataTpl<Sym> data;
  VecX<Sym> q, qd;
};

inline void add_term(Equations& eq, const std::string& name, const std::string& description, ExMatrix value) {
  eq.order.push_back(name);
  eq.descriptions[name] = description;
  eq.terms[name] = std::move(value);
}


}  // namespace eom::detail
