// The model route: the numeric model's structure, exact numbers and kept
// symbols as TrigPolys, then the same algorithms as the numeric path.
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

namespace eom {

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

namespace {

using Sym = TrigPoly;

// the ten inertial parameters of a body, in pi's order, as named in closed forms
constexpr const char* kInertial[10] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

Vec3<Sym> vec3(const Expr3& e, const GiNaC::ex& substitutions) {
  return {Sym(e[0].subs(substitutions)), Sym(e[1].subs(substitutions)), Sym(e[2].subs(substitutions))};
}

// The magnitude of a monomial's constant factor (0.5 for 0.5*m*cos(q1),
// 0.5*sqrt(2) for sqrt(2)/2*cos(q1)): its factors that hold no symbol.
double coefficient_of(const GiNaC::ex& term) {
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

std::vector<GiNaC::ex> terms_of(const GiNaC::ex& e) {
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
MatX<Sym> without_roundoff(const MatX<Sym>& m) {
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
thread_local bool drop_roundoff = false;

ExMatrix to_ex(const MatX<Sym>& in) {
  const MatX<Sym> m = drop_roundoff ? without_roundoff(in) : in;
  ExMatrix out(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out(r, c) = m(r, c).to_ex();
  return out;
}

ExMatrix scalar(const Sym& s) {
  MatX<Sym> m(1, 1);
  m(0, 0) = s;
  return to_ex(m);
}


// The symbolic state: q and qd as TrigPolys of their symbols.
void symbolic_state(const SymbolicModel& sm, VecX<Sym>& q, VecX<Sym>& qd) {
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

void add_term(Equations& eq, const std::string& name, const std::string& description, ExMatrix value) {
  eq.order.push_back(name);
  eq.descriptions[name] = description;
  eq.terms[name] = std::move(value);
}

}  // namespace

Equations equations_of(const SymbolicModel& sm) {
  Equations eq;
  eq.name = sm.model.name;
  eq.q = sm.q;
  eq.qd = sm.qd;
  eq.parameters = sm.parameters;
  for (int i : sm.model.body_link) eq.bodies.push_back(sm.model.link_name[static_cast<std::size_t>(i)]);
  eq.inputs = sm.model.input_name;
  eq.decimal_numbers = sm.decimal_numbers;
  return eq;
}

SymbolicModel build_symbolic_model(const ModelSpec& spec, const KeepSymbolic& keep,
                                   const ParameterValues& overrides) {
  const Model numeric = build_model(spec, overrides);  // every check, with lines
  for (const LinkSpec& link : spec.links) {
    if (link.joint_type == JointType::kFree) {
      // quaternion coordinates (nq != nv) have no trigonometric closed form here
      throw InputError(link.joint_where, "link '" + link.name +
                                             "' has a free (floating-base) joint: closed-form equations "
                                             "need one coordinate per velocity; evaluate it numerically "
                                             "(eom eval), or model the base with prismatic and revolute joints");
    }
  }

  // parameters: kept ones stay symbols, the others become exact numbers
  SymbolicModel out;
  out.numeric = numeric;
  out.inexact = !spec.inexact.empty();
  if (out.inexact) out.inexact_at = spec.inexact.front();
  out.decimal_numbers = spec.decimal_numbers;
  std::vector<std::string> names;
  for (const ParameterSpec& p : spec.parameters) names.push_back(p.name);
  // a file without parameters (a URDF): its links' inertial parameters can
  // stay symbols, m, m c and the inertia about the link origin (the
  // regressor's pi): m_LINK, mx_LINK, ..., Izz_LINK
  const bool inertial_symbols = spec.parameters.empty() && (keep.all || !keep.names.empty());
  std::map<std::string, GiNaC::symbol> inertial;
  if (inertial_symbols) {
    for (const LinkSpec& l : spec.links) {
      if (!l.has_mass) continue;
      for (const char* k : kInertial) names.push_back(std::string(k) + "_" + l.name);
    }
  }
  for (const std::string& k : keep.names) {
    if (std::find(names.begin(), names.end(), k) == names.end()) {
      throw InputError({"--keep-symbolic", 0}, "unknown parameter '" + k + "'" + did_you_mean(k, names) +
                                                   " in " + spec.file);
    }
  }
  const std::vector<double> numbers = parameter_values(spec, overrides);
  GiNaC::lst values;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const ParameterSpec& p = spec.parameters[i];
    const auto o = overrides.find(p.name);
    const GiNaC::ex value = o != overrides.end() ? GiNaC::ex(TrigPoly::exact(o->second)) : p.value.subs(values);
    if (keep.all || keep.names.count(p.name) != 0) {
      out.parameters.push_back({p.name, p.symbol, numbers[i]});
    } else {
      values.append(p.symbol == value);
    }
  }

  // coordinates: revolute ones are the angles
  std::vector<GiNaC::symbol> angle_symbols;
  for (const std::string& c : numeric.coordinate_name) {
    out.q.push_back(spec.coordinate_symbols.at(c));
    out.qd.push_back(GiNaC::symbol(c + "dot"));
  }
  for (int i = 0; i < numeric.nlink; ++i) {
    if (numeric.joint_type[i] == JointType::kRevolute) {
      angle_symbols.push_back(out.q[static_cast<std::size_t>(numeric.joint_q_index[i])]);
    }
  }
  out.angles = std::make_shared<AngleSet>(angle_symbols);
  const AngleScope scope(*out.angles);

  // the same tree, with exact entries
  SymModel& m = out.model;
  m.name = numeric.name;
  m.nq = numeric.nq;
  m.nv = numeric.nv;
  m.nu = numeric.nu;
  m.nlink = numeric.nlink;
  m.link_name = numeric.link_name;
  m.link_parent = numeric.link_parent;
  m.joint_type = numeric.joint_type;
  m.joint_name = numeric.joint_name;
  m.joint_q_index = numeric.joint_q_index;
  m.joint_v_index = numeric.joint_v_index;
  m.velocity_name = numeric.velocity_name;
  m.body_link = numeric.body_link;
  m.coordinate_name = numeric.coordinate_name;
  m.input_name = numeric.input_name;
  m.gravity = vec3(spec.gravity, values);
  for (const std::string& name : numeric.link_name) {
    const LinkSpec& link = *std::find_if(spec.links.begin(), spec.links.end(),
                                         [&](const LinkSpec& l) { return l.name == name; });
    const Vec3<Sym> xyz = vec3(link.origin_xyz, values), rpy = vec3(link.origin_rpy, values);
    Mat3<Sym> R = rpy_rotation<Sym>(rpy[0], rpy[1], rpy[2]);
    if (link.origin_rotation) {
      for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = Sym((*link.origin_rotation)[k].subs(values));
    }
    m.joint_placement.push_back({R, xyz});
    // exact unit axis: a / |a|
    const GiNaC::ex ax = link.axis[0].subs(values), ay = link.axis[1].subs(values), az = link.axis[2].subs(values);
    GiNaC::ex norm = GiNaC::sqrt(ax * ax + ay * ay + az * az);
    // a unit axis in floating point (a description's) is unit: no sqrt of a
    // 34-digit integer in every formula
    if (const GiNaC::ex n2 = GiNaC::evalf(ax * ax + ay * ay + az * az);
        GiNaC::is_a<GiNaC::numeric>(n2) && std::abs(GiNaC::ex_to<GiNaC::numeric>(n2).to_double() - 1) < 1e-14) {
      norm = 1;
    }
    m.joint_axis.push_back(link.joint_type == JointType::kFixed
                               ? Vec3<Sym>(Sym(ax), Sym(ay), Sym(az))
                               : Vec3<Sym>(Sym(ax / norm), Sym(ay / norm), Sym(az / norm)));
    const int li = static_cast<int>(m.link_mass.size());
    if (link.has_mass && inertial_symbols && numeric.link_mass[static_cast<std::size_t>(li)] > 0) {
      // pi's ten as symbols where kept, numbers elsewhere; the spec's mass,
      // centre and inertia about it then follow from them exactly
      const double mass = numeric.link_mass[static_cast<std::size_t>(li)];
      const Vec3<double> c = numeric.link_com[static_cast<std::size_t>(li)];
      const Mat3<double> Io = numeric.link_inertia[static_cast<std::size_t>(li)] +
                              mass * (c.squaredNorm() * Mat3<double>::Identity() - c * c.transpose());
      const double value[10] = {mass, mass * c[0], mass * c[1], mass * c[2], Io(0, 0), Io(0, 1), Io(0, 2), Io(1, 1), Io(1, 2), Io(2, 2)};
      GiNaC::ex p[10];
      for (int k = 0; k < 10; ++k) {
        const std::string n = std::string(kInertial[k]) + "_" + name;
        if (keep.all || keep.names.count(n) != 0) {
          const GiNaC::symbol s(n);
          out.parameters.push_back({n, s, value[k]});
          p[k] = s;
        } else {
          p[k] = TrigPoly::exact(value[k]);
        }
      }
      const GiNaC::ex mm = p[0], h[3] = {p[1], p[2], p[3]};
      GiNaC::ex Iom[3][3] = {{p[4], p[5], p[6]}, {p[5], p[7], p[8]}, {p[6], p[8], p[9]}};
      const GiNaC::ex hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
      m.link_mass.push_back(Sym(mm));
      m.link_com.push_back(Vec3<Sym>(Sym(h[0] / mm), Sym(h[1] / mm), Sym(h[2] / mm)));
      Mat3<Sym> I;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) I(a, b) = Sym((Iom[a][b] - ((a == b ? hh : GiNaC::ex(0)) - h[a] * h[b]) / mm).expand());
      m.link_inertia.push_back(I);
    } else if (link.has_mass) {
      m.link_mass.push_back(Sym(link.mass.subs(values)));
      m.link_com.push_back(vec3(link.com, values));
      std::array<Sym, 6> v;
      for (int k = 0; k < 6; ++k) v[k] = Sym(link.inertia[k].subs(values));
      Mat3<Sym> I;
      I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      m.link_inertia.push_back(I);
    } else {
      m.link_mass.push_back(Sym(0));
      m.link_com.push_back(Vec3<Sym>::Zero());
      m.link_inertia.push_back(Mat3<Sym>::Zero());
    }
  }
  // contacts: the numeric model's, with the file's exact points
  for (int c = 0; c < numeric.ncontact; ++c) {
    const auto spec_contact = std::find_if(spec.contacts.begin(), spec.contacts.end(),
                                           [&](const ContactSpec& s) { return s.name == numeric.contact_name[c]; });
    m.contact_name.push_back(numeric.contact_name[c]);
    m.contact_link.push_back(numeric.contact_link[c]);
    m.contact_type.push_back(numeric.contact_type[c]);
    m.contact_row.push_back(numeric.contact_row[c]);
    m.contact_point.push_back(spec_contact != spec.contacts.end() ? vec3(spec_contact->point, values) : Vec3<Sym>::Zero());
  }
  m.ncontact = numeric.ncontact;
  m.ncontact_row = numeric.ncontact_row;
  m.input_matrix = MatX<Sym>::Zero(m.nv, m.nu);
  for (int j = 0; j < m.nu; ++j) {
    for (int k = 0; k < m.nq; ++k) {
      m.input_matrix(k, j) = Sym(spec.inputs[static_cast<std::size_t>(j)].value.diff(out.q[static_cast<std::size_t>(k)]).subs(values));
    }
  }
  return out;
}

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

void add_inertial_parameters(const SymbolicModel& sm, Equations& eq) {
  const AngleScope scope(*sm.angles);
  VecX<Sym> pi_value;
  inertial_parameters(sm.model, pi_value);
  // pi as named symbols: m_torso, mx_torso, ..., Izz_torso
  ExMatrix pi(static_cast<int>(pi_value.size()), 1);
  for (std::size_t b = 0; b < eq.bodies.size(); ++b) {
    for (int j = 0; j < 10; ++j) pi(static_cast<int>(10 * b) + j, 0) = GiNaC::symbol(std::string(kInertial[j]) + "_" + eq.bodies[b]);
  }
  ExMatrix values(static_cast<int>(pi_value.size()), 1);
  for (int k = 0; k < pi_value.size(); ++k) values(k, 0) = pi_value[k].to_ex();
  add_term(eq, "pi", "inertial parameters of each body (about the link origin, link frame)", pi);
  add_term(eq, "pi_value", "their values in this model", values);
}

Equations derive_regressor(const SymbolicModel& sm) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  VecX<Sym> qdd(model.nv);
  for (int k = 0; k < model.nq; ++k) {
    eq.qdd.push_back(GiNaC::symbol(model.coordinate_name[static_cast<std::size_t>(k)] + "ddot"));
    qdd[k] = Sym(eq.qdd.back());
  }
  MatX<Sym> Y;
  compute_regressor(model, data, q, qd, qdd, Y);
  add_term(eq, "Y", "regressor: tau = Y(q, qd, qdd) pi", to_ex(Y));
  add_inertial_parameters(sm, eq);
  return std::move(eq);
}

namespace {

// A column of the regressor as a sparse vector: (row marker x basis function)
// -> coefficient, the basis functions being products of a sine or cosine of
// the angles and a monomial in the velocities and accelerations.
using SparseColumn = std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>;

bool has_any(const GiNaC::ex& e, const GiNaC::lst& symbols) {
  for (const GiNaC::ex& s : symbols)
    if (e.has(s)) return true;
  return false;
}

SparseColumn sparse_column(const ExMatrix& Y, int column, const std::vector<GiNaC::symbol>& row_markers,
                           const GiNaC::lst& state) {
  SparseColumn out;
  for (int r = 0; r < Y.rows; ++r) {
    const GiNaC::ex e = (Y(r, column) * row_markers[static_cast<std::size_t>(r)]).expand();
    for (const GiNaC::ex& t : terms_of(e)) {
      // split each monomial into what depends on the state and the row (the
      // key) and its coefficient (numbers and kept parameters)
      GiNaC::ex key = 1, coefficient = 1;
      const auto split = [&](const GiNaC::ex& f) {
        if (has_any(f, state) || GiNaC::is_a<GiNaC::function>(f)) key *= f;
        else coefficient *= f;
      };
      if (GiNaC::is_a<GiNaC::mul>(t)) {
        for (std::size_t i = 0; i < t.nops(); ++i) split(t.op(i));
      } else {
        split(t);
      }
      GiNaC::ex& slot = out[key];
      slot = GiNaC::normal(slot + coefficient);
      if (slot.is_zero()) out.erase(key);
    }
  }
  return out;
}

}  // namespace

int numeric_base_parameter_count(const Model& model, int samples) {
  const int p = regressor_columns(model);
  if (samples <= 0) samples = p / std::max(1, model.nv) + 10;
  Data data(model);
  std::mt19937 rng(1990);  // Gautier's year: any fixed seed
  std::uniform_real_distribution<double> u(-3, 3);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(samples) * model.nv, p);
  Eigen::VectorXd q(model.nq), qd(model.nv), qdd(model.nv);
  Eigen::MatrixXd Y;
  for (int s = 0; s < samples; ++s) {
    for (int k = 0; k < model.nq; ++k) q[k] = u(rng);
    for (int k = 0; k < model.nv; ++k) qd[k] = u(rng), qdd[k] = u(rng);
    compute_regressor(model, data, q, qd, qdd, Y);
    W.middleRows(static_cast<Eigen::Index>(s) * model.nv, model.nv) = Y;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
}

Equations derive_base_parameters(const SymbolicModel& sm) {
  if (sm.inexact) {
    throw InputError(sm.inexact_at, "base parameters need exact kinematics, and this rotation is no multiple of pi/4: "
                                    "in floating point, columns that are dependent look independent");
  }
  Equations eq = derive_regressor(sm);
  const AngleScope scope(*sm.angles);
  const ExMatrix& pi = eq.terms.at("pi");
  const ExMatrix& pi_value = eq.terms.at("pi_value");
  const int p = pi.rows, n = sm.model.nv;
  const ExMatrix& Y = eq.terms.at("Y");
  std::vector<GiNaC::symbol> rows;
  for (int r = 0; r < n; ++r) rows.push_back(GiNaC::symbol("row" + std::to_string(r)));
  GiNaC::lst state;
  for (const std::vector<GiNaC::symbol>* list : {&sm.q, &sm.qd, static_cast<const std::vector<GiNaC::symbol>*>(&eq.qdd)})
    for (const GiNaC::symbol& s : *list) state.append(s);
  for (const GiNaC::symbol& s : rows) state.append(s);

  // forward elimination, column by column in pi's order
  struct Basis {
    GiNaC::ex pivot;
    SparseColumn vector;
    std::map<int, GiNaC::ex> combination;  // of original columns
  };
  std::vector<Basis> basis;
  std::vector<int> base_columns;
  std::map<int, std::map<int, GiNaC::ex>> grouped;  // base column -> (column j -> lambda)
  std::vector<int> unidentifiable;
  for (int j = 0; j < p; ++j) {
    SparseColumn v = sparse_column(Y, j, rows, state);
    std::map<int, GiNaC::ex> combination = {{j, 1}};
    for (const Basis& b : basis) {
      const auto at = v.find(b.pivot);
      if (at == v.end()) continue;
      const GiNaC::ex f = GiNaC::normal(at->second / b.vector.at(b.pivot));
      for (const auto& [key, value] : b.vector) {
        GiNaC::ex& slot = v[key];
        slot = GiNaC::normal(slot - f * value);
        if (slot.is_zero()) v.erase(key);
      }
      for (const auto& [column, value] : b.combination) {
        GiNaC::ex& slot = combination[column];
        slot = GiNaC::normal(slot - f * value);
      }
    }
    if (!v.empty()) {
      basis.push_back({v.begin()->first, std::move(v), std::move(combination)});
      base_columns.push_back(j);
      continue;
    }
    // 0 = column j + sum c_i column i: column j = sum -c_i column i
    bool any = false;
    for (const auto& [column, c] : combination) {
      if (column == j || c.is_zero()) continue;
      grouped[column][j] = -c;
      any = true;
    }
    if (!any) unidentifiable.push_back(j);
  }

  const int r = static_cast<int>(base_columns.size());
  const int numeric_rank = numeric_base_parameter_count(sm.numeric);
  if (numeric_rank != r) {
    throw std::logic_error("base parameters: the exact elimination kept " + std::to_string(r) +
                           " columns, the numeric rank is " + std::to_string(numeric_rank));
  }
  ExMatrix Y_base(n, r), beta(r, 1), beta_value(r, 1), lost(static_cast<int>(unidentifiable.size()), 1);
  GiNaC::exmap values;
  for (int k = 0; k < p; ++k) values[pi(k, 0)] = pi_value(k, 0);
  for (int b = 0; b < r; ++b) {
    const int c = base_columns[static_cast<std::size_t>(b)];
    for (int row = 0; row < n; ++row) Y_base(row, b) = eq.terms.at("Y")(row, c);
    GiNaC::ex e = pi(c, 0);
    for (const auto& [j, lambda] : grouped[c]) e += lambda * pi(j, 0);
    beta(b, 0) = e;
    beta_value(b, 0) = GiNaC::normal(e.subs(values));
  }
  for (std::size_t k = 0; k < unidentifiable.size(); ++k) lost(static_cast<int>(k), 0) = pi(unidentifiable[k], 0);

  Equations out = eq;
  out.order.clear();
  out.terms.clear();
  out.descriptions.clear();
  add_term(out, "Y_base", "reduced regressor: tau = Y_base(q, qd, qdd) beta, full column rank", Y_base);
  add_term(out, "beta", fmt::format("the {} base parameters, combinations of the standard ones pi", r), beta);
  add_term(out, "beta_value", "their values in this model", beta_value);
  if (lost.rows > 0) add_term(out, "unidentifiable", "standard parameters that affect no joint torque (in no beta)", lost);
  add_term(out, "pi", "the standard parameters of each body (about the link origin, link frame)", pi);
  add_term(out, "pi_value", "their values in this model", pi_value);
  return out;
}

Equations derive_poses(const SymbolicModel& sm, const std::vector<FrameRequest>& frames) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  compute_forward_kinematics(model, data, q);
  for (const FrameRequest& f : frames) {
    const auto at = std::find(model.link_name.begin(), model.link_name.end(), f.link);
    if (at == model.link_name.end()) {
      throw InputError({"--frame", 0}, "unknown link '" + f.link + "'" + did_you_mean(f.link, model.link_name));
    }
    const auto i = static_cast<std::size_t>(at - model.link_name.begin());
    MatX<Sym> T = MatX<Sym>::Zero(4, 4);
    T.topLeftCorner<3, 3>() = data.link_R_WL[i];
    T.topRightCorner<3, 1>() = f.at_com ? data.link_com_W[i] : data.link_p_WL[i];
    T(3, 3) = 1;
    add_term(eq, f.term(), f.description(), to_ex(T));
  }
  return std::move(eq);
}

namespace {

// The links from the root to each of `links`, as a model of their own with
// the full q and v: a link's pose needs no other branch, and expanding the
// whole tree's kinematics costs what its longest chain does. `index` maps
// the full model's link numbers to the chain's (-1: not in it).
SymModel chain_model(const SymModel& m, const std::vector<int>& links, std::vector<int>& index) {
  std::vector<char> keep(static_cast<std::size_t>(m.nlink), 0);
  for (int l : links)
    for (int i = l; i >= 0; i = m.link_parent[static_cast<std::size_t>(i)]) keep[static_cast<std::size_t>(i)] = 1;
  SymModel c;
  c.name = m.name;
  c.nq = m.nq, c.nv = m.nv, c.nu = 0;
  c.coordinate_name = m.coordinate_name;
  c.velocity_name = m.velocity_name;
  c.gravity = m.gravity;
  c.input_matrix = MatX<Sym>::Zero(m.nv, 0);
  index.assign(static_cast<std::size_t>(m.nlink), -1);
  for (int i = 0; i < m.nlink; ++i) {  // parents come first
    const auto k = static_cast<std::size_t>(i);
    if (!keep[k]) continue;
    index[k] = c.nlink++;
    c.link_name.push_back(m.link_name[k]);
    c.link_parent.push_back(m.link_parent[k] < 0 ? -1 : index[static_cast<std::size_t>(m.link_parent[k])]);
    c.joint_type.push_back(m.joint_type[k]);
    c.joint_name.push_back(m.joint_name[k]);
    c.joint_q_index.push_back(m.joint_q_index[k]);
    c.joint_v_index.push_back(m.joint_v_index[k]);
    c.joint_placement.push_back(m.joint_placement[k]);
    c.joint_axis.push_back(m.joint_axis[k]);
    c.link_mass.push_back(m.link_mass[k]);
    c.link_com.push_back(m.link_com[k]);
    c.link_inertia.push_back(m.link_inertia[k]);
    if (m.link_mass[k] != Sym(0)) c.body_link.push_back(index[k]);
  }
  return c;
}

}  // namespace

Equations derive_jacobian(const SymbolicModel& full, int link, bool at_com, int frame) {
  std::vector<int> index;
  SymbolicModel sm = full;  // symbols, parameters and flags; the model becomes the chain
  {
    const AngleScope scope(*full.angles);
    std::vector<int> links = {link};
    if (frame >= 0) links.push_back(frame);
    sm.model = chain_model(full.model, links, index);
  }
  link = index[static_cast<std::size_t>(link)];
  if (frame >= 0) frame = index[static_cast<std::size_t>(frame)];
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  eq.bodies.clear();
  Mat6X<Sym> J = at_com ? compute_com_jacobian(model, data, q, link) : compute_link_jacobian(model, data, q, link);
  if (frame >= 0) {
    const Mat3<Sym> R = data.link_R_WL[static_cast<std::size_t>(frame)].transpose();
    const Mat3X<Sym> v = R * J.topRows<3>(), w = R * J.bottomRows<3>();
    J.topRows<3>() = v;
    J.bottomRows<3>() = w;
  }
  add_term(eq, "Jv", "linear velocity", to_ex(J.topRows<3>()));
  add_term(eq, "Jw", "angular velocity", to_ex(J.bottomRows<3>()));
  return std::move(eq);
}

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
