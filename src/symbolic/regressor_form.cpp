// Closed forms linear in the inertial parameters: the regressor Y and the
// base parameters.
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


}  // namespace eom
