#include "eom/symbolic/lagrange.hpp"

#include <algorithm>

#include "eom/symbolic/trig_poly.hpp"

namespace eom {

Equations lagrange_equations(const EnergySpec& spec, const KeepSymbolic& keep,
                             const ParameterValues& overrides) {
  // parameters: substitute all but the kept ones
  std::vector<std::string> names;
  for (const ParameterSpec& p : spec.parameters) names.push_back(p.name);
  for (const std::string& k : keep.names) {
    if (std::find(names.begin(), names.end(), k) == names.end()) {
      throw InputError({"--keep-symbolic", 0}, "unknown parameter '" + k + "'" + did_you_mean(k, names));
    }
  }
  for (const auto& [name, value] : overrides) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError({"--set", 0}, "unknown parameter '" + name + "'" + did_you_mean(name, names));
    }
  }
  Equations eq;
  eq.name = spec.name;
  eq.q = spec.q;
  eq.qd = spec.qd;
  GiNaC::lst values, numbers;
  for (const ParameterSpec& p : spec.parameters) {
    const auto o = overrides.find(p.name);
    const GiNaC::ex value = o != overrides.end() ? GiNaC::ex(TrigPoly::exact(o->second)) : p.value.subs(values);
    const GiNaC::ex number = GiNaC::evalf(value.subs(numbers));
    const double v = GiNaC::is_a<GiNaC::numeric>(number) ? GiNaC::ex_to<GiNaC::numeric>(number).to_double() : 0.0;
    numbers.append(p.symbol == value.subs(numbers));
    if (keep.all || keep.names.count(p.name) != 0) {
      eq.parameters.push_back({p.name, p.symbol, v});
    } else {
      values.append(p.symbol == value);
    }
  }
  const GiNaC::ex T = spec.T.subs(values), U = spec.U.subs(values);

  // angles: the coordinates inside sin and cos
  const AngleSet angles(angles_in({T, U}, spec.q));
  const AngleScope scope(angles);
  const auto poly = [&](const GiNaC::ex& e, const SourceLocation& where, const std::string& what) {
    try {
      return TrigPoly::from_ex(e);
    } catch (const NotTrigPolynomial& error) {
      throw InputError(where, what + ": " + error.what() +
                                  "; eom simplifies polynomials in sines and cosines of the coordinates");
    }
  };
  const TrigPoly Tp = poly(T, spec.T_where, "kinetic_energy");
  const TrigPoly Up = poly(U, spec.U_where, "potential_energy");
  const int n = static_cast<int>(spec.q.size());

  // D = Hessian of T in the velocities; dD/dq once per coordinate
  std::vector<std::vector<TrigPoly>> D(n, std::vector<TrigPoly>(n));
  for (int k = 0; k < n; ++k) {
    const TrigPoly dT = Tp.diff(spec.qd[k]);
    for (int j = k; j < n; ++j) D[k][j] = D[j][k] = dT.diff(spec.qd[j]);
  }
  std::vector<std::vector<std::vector<TrigPoly>>> dD(n, std::vector<std::vector<TrigPoly>>(n, std::vector<TrigPoly>(n)));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      for (int j = k; j < n; ++j) dD[i][k][j] = dD[i][j][k] = D[k][j].diff(spec.q[i]);
  ExMatrix Dm(n, n), Cm(n, n), Cqd(n, 1), G(n, 1), B(n, static_cast<int>(spec.inputs.size()));
  std::vector<TrigPoly> Cqd_p(n);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      Dm(k, j) = D[k][j].to_ex();
      TrigPoly c;
      for (int i = 0; i < n; ++i) {
        c += (dD[i][k][j] + dD[j][k][i] - dD[k][i][j]) * TrigPoly(spec.qd[i]);
      }
      c /= TrigPoly(2);
      Cm(k, j) = c.to_ex();
      Cqd_p[k] += c * TrigPoly(spec.qd[j]);
    }
    Cqd(k, 0) = Cqd_p[k].to_ex();
    G(k, 0) = Up.diff(spec.q[k]).to_ex();
    for (std::size_t a = 0; a < spec.inputs.size(); ++a) {
      B(k, static_cast<int>(a)) = poly(spec.inputs[a].value.subs(values), spec.inputs[a].where, "actuated")
                                      .diff(spec.q[k])
                                      .to_ex();
    }
  }
  for (const InputSpec& input : spec.inputs) eq.inputs.push_back(input.name);
  const auto add = [&](const std::string& name, const std::string& description, ExMatrix m) {
    eq.order.push_back(name);
    eq.descriptions[name] = description;
    eq.terms[name] = std::move(m);
  };
  ExMatrix Tm(1, 1), Um(1, 1);
  Tm(0, 0) = Tp.to_ex();
  Um(0, 0) = Up.to_ex();
  add("T", "kinetic energy", Tm);
  add("U", "potential energy", Um);
  add("D", "mass matrix d^2T/dqd^2", Dm);
  add("C", "Coriolis matrix, Christoffel symbols of the first kind", Cm);
  add("Cqd", "C(q, qd) qd", Cqd);
  add("G", "gravity vector dU/dq", G);
  add("B", "input matrix (d q_act / d q)^T", B);
  return eq;
}

}  // namespace eom
