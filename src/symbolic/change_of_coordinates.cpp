#include "eom/symbolic/change_of_coordinates.hpp"

#include <set>

#include <Eigen/LU>
#include <fmt/format.h>

#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/energy.hpp"
#include "eom/algorithm/gravity.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/core/error.hpp"
#include "eom/model/data.hpp"
#include "eom/symbolic/expression_printer.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
namespace {

const SourceLocation kTo{"--to", 0};

// Splits at commas outside parentheses.
std::vector<std::string> entries(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  for (auto& e : out) {
    const auto b = e.find_first_not_of(" \t");
    e = b == std::string::npos ? "" : e.substr(b, e.find_last_not_of(" \t") - b + 1);
  }
  return out;
}

double number(const GiNaC::ex& e, const GiNaC::lst& at) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(at));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw InputError(kTo, "the map has a symbol without a value");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

CoordinateMap parse_coordinate_map(const std::string& text, const std::vector<GiNaC::symbol>& old_q,
                                   const SymbolTable& parameters) {
  CoordinateMap map;
  map.old_q = old_q;
  SymbolTable symbols = parameters;
  std::vector<std::string> old_names;
  for (const GiNaC::symbol& s : old_q) {
    symbols[s.get_name()] = s;
    old_names.push_back(s.get_name());
    map.old_qd.push_back(GiNaC::symbol(s.get_name() + "dot"));
  }
  const std::vector<std::string> items = entries(text);
  if (items.size() != old_q.size()) {
    throw InputError(kTo, fmt::format("expected {} new coordinates (one per old: {}), got {}", old_q.size(),
                                      fmt::join(old_names, ", "), items.size()));
  }
  std::set<std::string> names;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    std::string name = eq == std::string::npos ? item : item.substr(0, eq);
    name.erase(name.find_last_not_of(" \t") + 1);
    std::string expression = eq == std::string::npos ? item : item.substr(eq + 1);
    expression.erase(0, expression.find_first_not_of(" \t"));
    if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos) {
      throw InputError(kTo, "'" + item + "' should be 'name = expression' or an old coordinate's name");
    }
    if (!names.insert(name).second) throw InputError(kTo, "new coordinate '" + name + "' is named twice");
    if (parameters.count(name) != 0) throw InputError(kTo, "new coordinate '" + name + "' has the name of a parameter");
    const bool kept = std::find(old_names.begin(), old_names.end(), name) != old_names.end();
    if (kept && eq != std::string::npos && expression.find_first_not_of(" ") != std::string::npos &&
        GiNaC::ex(parse_expression(expression, symbols) - symbols.at(name)).expand().is_zero() == false) {
      throw InputError(kTo, "'" + name + "' is an old coordinate; give the new one another name");
    }
    try {
      map.h.push_back(parse_expression(expression, symbols));
    } catch (const ExpressionError& e) {
      throw InputError(kTo, "'" + expression + "': " + e.what() + (e.column() > 0 ? fmt::format(" (column {})", e.column()) : ""));
    }
    map.new_q.push_back(kept ? GiNaC::ex_to<GiNaC::symbol>(symbols.at(name)) : GiNaC::symbol(name));
    map.new_qd.push_back(kept ? map.old_qd[std::find(old_names.begin(), old_names.end(), name) - old_names.begin()]
                              : GiNaC::symbol(name + "dot"));
  }
  // Jacobian T = dh/dq; affine when constant
  const std::size_t n = old_q.size();
  map.T = GiNaC::matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
  map.affine = true;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      map.T(i, k) = map.h[i].diff(old_q[k]).expand();
      for (const GiNaC::symbol& s : old_q) map.affine = map.affine && !map.T(i, k).has(s);
    }
  }
  if (map.affine) {
    const GiNaC::ex det = map.T.determinant();
    if (det.is_zero()) {
      throw InputError(kTo, "the map is not invertible: its matrix A = dqt/dq is singular (det A = 0)");
    }
    map.T_inverse = map.T.inverse();
    GiNaC::lst zero;
    for (const GiNaC::symbol& s : old_q) zero.append(s == 0);
    for (std::size_t i = 0; i < n; ++i) map.d.push_back(map.h[i].subs(zero).expand());
    for (std::size_t i = 0; i < n; ++i) {
      GiNaC::ex q = 0;
      for (std::size_t k = 0; k < n; ++k) q += map.T_inverse(i, k) * (map.new_q[k] - map.d[k]);
      map.inverse.push_back(q.expand());
    }
  }
  return map;
}

Equations transform_equations(const Equations& eq, const CoordinateMap& map) {
  if (!map.affine) throw InputError(kTo, "closed forms need an affine map qt = A q + d; give --q and --qd for numbers at a state");
  const std::size_t n = map.old_q.size();
  if (eq.q.size() != n || eq.qd.size() != n) throw std::invalid_argument("transform_equations: sizes differ");
  // q = T^-1 (qt - d), qd = T^-1 qtdot (with the equations' own symbols)
  GiNaC::lst back;
  for (std::size_t i = 0; i < n; ++i) {
    GiNaC::ex qd = 0;
    for (std::size_t k = 0; k < n; ++k) qd += map.T_inverse(i, k) * map.new_qd[k];
    back.append(eq.q[i] == map.inverse[i]);
    back.append(eq.qd[i] == qd.expand());
  }
  std::vector<GiNaC::ex> substituted;
  for (const auto& [name, m] : eq.terms) {
    for (const GiNaC::ex& e : m.entries) substituted.push_back(e.subs(back, GiNaC::subs_options::no_pattern));
  }
  const AngleSet angle_set(angles_in(substituted, map.new_q));
  const AngleScope scope(angle_set);
  const auto poly = [&](const ExMatrix& m) {
    std::vector<TrigPoly> out;
    for (const GiNaC::ex& e : m.entries) out.push_back(TrigPoly::from_ex(e.subs(back, GiNaC::subs_options::no_pattern)));
    return out;
  };
  // Jt = T^-1; X -> Jt^T X Jt for matrices, Jt^T x for vectors
  const auto Ti = [&](std::size_t i, std::size_t k) { return TrigPoly(map.T_inverse(i, k)); };
  const auto congruent = [&](const ExMatrix& m) {
    const std::vector<TrigPoly> p = poly(m);
    ExMatrix out(static_cast<int>(n), static_cast<int>(n));
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < n; ++c) {
        TrigPoly sum;
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = 0; j < n; ++j) {
            if (map.T_inverse(i, r).is_zero() || map.T_inverse(j, c).is_zero()) continue;
            sum += Ti(i, r) * p[i * n + j] * Ti(j, c);
          }
        out(static_cast<int>(r), static_cast<int>(c)) = sum.to_ex();
      }
    }
    return out;
  };
  const auto pulled = [&](const ExMatrix& m) {  // Jt^T m, any number of columns
    const std::vector<TrigPoly> p = poly(m);
    ExMatrix out(static_cast<int>(n), m.cols);
    for (std::size_t r = 0; r < n; ++r) {
      for (int c = 0; c < m.cols; ++c) {
        TrigPoly sum;
        for (std::size_t i = 0; i < n; ++i) sum += Ti(i, r) * p[i * static_cast<std::size_t>(m.cols) + static_cast<std::size_t>(c)];
        out(static_cast<int>(r), c) = sum.to_ex();
      }
    }
    return out;
  };
  const auto same = [&](const ExMatrix& m) {
    const std::vector<TrigPoly> p = poly(m);
    ExMatrix out(m.rows, m.cols);
    for (std::size_t k = 0; k < p.size(); ++k) out.entries[k] = p[k].to_ex();
    return out;
  };
  Equations out;
  out.name = eq.name;
  out.q = map.new_q;
  out.qd = map.new_qd;
  out.parameters = eq.parameters;
  out.inputs = eq.inputs;
  out.bodies = eq.bodies;
  const auto add = [&](const std::string& name, ExMatrix m) {
    out.order.push_back(name);
    out.descriptions[name] = eq.descriptions.count(name) ? eq.descriptions.at(name) + ", new coordinates" : name;
    out.terms[name] = std::move(m);
  };
  for (const std::string& name : eq.order) {
    const ExMatrix& m = eq.terms.at(name);
    if (name == "D" || name == "C") add(name, congruent(m));
    else if (name == "G" || name == "B" || name == "Cqd") add(name, pulled(m));
    else add(name, same(m));  // P, Pdot, T, U: functions, just substituted
  }
  return out;
}

TransformedState transform_at_state(const Model& model, const CoordinateMap& map, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd) {
  const int n = model.nq;
  GiNaC::lst at;
  for (int k = 0; k < n; ++k) at.append(map.old_q[static_cast<std::size_t>(k)] == q[k]);
  TransformedState s;
  s.qt.resize(n);
  s.T.resize(n, n);
  Eigen::MatrixXd Tdot = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    s.qt[i] = number(map.h[static_cast<std::size_t>(i)], at);
    for (int k = 0; k < n; ++k) {
      s.T(i, k) = number(map.T(i, k), at);
      for (int l = 0; l < n; ++l) Tdot(i, k) += number(map.T(i, k).diff(map.old_q[static_cast<std::size_t>(l)]), at) * qd[l];
    }
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(s.T);
  if (!lu.isInvertible() || std::abs(lu.determinant()) < 1e-12 * std::max(1.0, s.T.cwiseAbs().maxCoeff())) {
    throw InputError({"--q", 0}, fmt::format("the map is not invertible at this state: det(dqt/dq) = {:.3g}", lu.determinant()));
  }
  s.J = lu.inverse();
  s.qtd = s.T * qd;
  const Eigen::MatrixXd Jdot = -s.J * Tdot * s.J;
  Data data(model);
  const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
  const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
  const Eigen::VectorXd G = compute_gravity(model, data, q);
  s.D = s.J.transpose() * D * s.J;
  s.C = s.J.transpose() * C * s.J + s.J.transpose() * D * Jdot;
  s.G = s.J.transpose() * G;
  s.B = s.J.transpose() * model.input_matrix;
  s.Cqd = s.C * s.qtd;
  s.T_energy = compute_kinetic_energy(model, data, q, qd);
  return s;
}

void old_state(const CoordinateMap& map, const Eigen::VectorXd& qt, const Eigen::VectorXd& qtd,
               const Eigen::VectorXd& guess, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const int n = static_cast<int>(map.old_q.size());
  const auto evaluate = [&](const Eigen::VectorXd& x, Eigen::VectorXd& h, Eigen::MatrixXd& T) {
    GiNaC::lst at;
    for (int k = 0; k < n; ++k) at.append(map.old_q[static_cast<std::size_t>(k)] == x[k]);
    h.resize(n);
    T.resize(n, n);
    for (int i = 0; i < n; ++i) {
      h[i] = number(map.h[static_cast<std::size_t>(i)], at);
      for (int k = 0; k < n; ++k) T(i, k) = number(map.T(i, k), at);
    }
  };
  q = guess;
  Eigen::VectorXd h;
  Eigen::MatrixXd T;
  // Newton: T(q) dq = qt - h(q); exact in one step when the map is affine
  for (int iteration = 0; iteration < 100; ++iteration) {
    evaluate(q, h, T);
    const Eigen::VectorXd residual = qt - h;
    if (residual.norm() <= 1e-13 * (1 + qt.norm())) break;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(T);
    if (!lu.isInvertible()) throw InputError({"--q", 0}, "the map is singular on the way to this state; no old state found");
    q += lu.solve(residual);
    if (iteration == 99) throw InputError({"--q", 0}, "no old state found for this state (Newton's method did not converge)");
  }
  evaluate(q, h, T);
  qd = T.fullPivLu().solve(qtd);
}

std::string write_energy_file(const Equations& eq, const std::vector<std::string>& actuated, const std::string& source) {
  std::vector<GiNaC::symbol> order = eq.q;
  order.insert(order.end(), eq.qd.begin(), eq.qd.end());
  for (const auto& p : eq.parameters) order.push_back(p.symbol);
  const ExpressionPrinter printer(Syntax::kText, order, eq.q.size() + eq.qd.size());
  std::string out = "# " + eq.name + " in new coordinates, written by `eom transform` from " + source + ".\n";
  out += "# Energy file: `eom lagrange` (and `eom eval`) read it; see docs/model-format.md.\n";
  out += "name: " + eq.name + "\n";
  if (!eq.parameters.empty()) {
    out += "parameters:\n";
    for (const auto& p : eq.parameters) out += fmt::format("  {}: {}\n", p.name, p.value);
  }
  std::vector<std::string> names;
  for (const auto& s : eq.q) names.push_back(s.get_name());
  out += "coordinates: [" + fmt::format("{}", fmt::join(names, ", ")) + "]\n";
  out += "kinetic_energy: " + printer.print(eq.terms.at("T")(0, 0)) + "\n";
  out += "potential_energy: " + printer.print(eq.terms.at("U")(0, 0)) + "\n";
  if (!actuated.empty()) out += "actuated: [" + fmt::format("{}", fmt::join(actuated, ", ")) + "]\n";
  return out;
}

}  // namespace eom
