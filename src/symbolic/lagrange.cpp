#include "eom/symbolic/lagrange.hpp"

#include <fstream>
#include <sstream>

#include "eom/symbolic/trig_poly.hpp"
#include "../io/yaml_reader.hpp"

namespace GiNaC {
// dt(e): the time derivative of an expression of the coordinates, written in
// energy files; replaced by sum_i de/dq_i qd_i right after parsing.
DECLARE_FUNCTION_1P(dt)
REGISTER_FUNCTION(dt, dummy())
}  // namespace GiNaC

namespace eom {
namespace {

const std::vector<std::string> kEnergyKeys = {"name", "parameters", "coordinates", "definitions",
                                              "kinetic_energy", "potential_energy", "actuated"};

// Replaces every dt(e) by its total derivative along qd.
struct ExpandTimeDerivatives : GiNaC::map_function {
  const std::vector<GiNaC::symbol>& q;
  const std::vector<GiNaC::symbol>& qd;
  ExpandTimeDerivatives(const std::vector<GiNaC::symbol>& q_, const std::vector<GiNaC::symbol>& qd_) : q(q_), qd(qd_) {}
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    const GiNaC::ex mapped = e.map(*this);
    if (GiNaC::is_exactly_a<GiNaC::function>(mapped) &&
        GiNaC::ex_to<GiNaC::function>(mapped).get_name() == "dt") {
      const GiNaC::ex arg = mapped.op(0);
      GiNaC::ex out = 0;
      for (std::size_t i = 0; i < q.size(); ++i) out += arg.diff(q[i]) * qd[i];
      return out;
    }
    return mapped;
  }
};

bool has_any(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& symbols) {
  for (const GiNaC::symbol& s : symbols) {
    if (e.has(s)) return true;
  }
  return false;
}

}  // namespace

EnergySpec read_energy_yaml_string(const std::string& text, const std::string& file) {
  const YAML::Node root = load_yaml(text, file);
  const Reader r(file, root);
  EnergySpec spec;
  spec.file = file;
  if (!root.IsDefined() || root.IsNull()) throw InputError({file, 1}, "the energy file is empty");
  r.expect_map(root, "the energy file", kEnergyKeys);
  if (root["name"]) spec.name = r.text(root["name"], "name");

  SymbolTable symbols;
  read_parameters(r, root["parameters"], symbols, spec.parameters);
  SymbolTable parameters_only = symbols;

  if (!root["coordinates"] || !root["coordinates"].IsSequence() || root["coordinates"].size() == 0) {
    r.fail(root["coordinates"] ? root["coordinates"] : root, "the energy file needs a list of 'coordinates'");
  }
  for (const auto& node : root["coordinates"]) {
    const std::string name = r.text(node, "coordinate name");
    if (symbols.count(name) != 0) {
      r.fail(node, "coordinate '" + name + "' is named twice (or is also a parameter)");
    }
    spec.q.push_back(GiNaC::symbol(name));
    spec.qd.push_back(GiNaC::symbol(name + "dot"));
    symbols[name] = spec.q.back();
  }
  SymbolTable coordinates_only = parameters_only;
  for (std::size_t i = 0; i < spec.q.size(); ++i) coordinates_only[spec.q[i].get_name()] = spec.q[i];
  for (std::size_t i = 0; i < spec.qd.size(); ++i) {
    if (symbols.count(spec.qd[i].get_name()) != 0) {
      r.fail(root["coordinates"], "velocity name '" + spec.qd[i].get_name() + "' is already taken");
    }
    symbols[spec.qd[i].get_name()] = spec.qd[i];
  }

  // definitions: named expressions, each may use the ones before it and dt()
  ExpandTimeDerivatives expand_dt(spec.q, spec.qd);
  const std::set<std::string> dt = {"dt"};
  if (root["definitions"]) {
    const YAML::Node node = root["definitions"];
    if (!node.IsMap()) r.fail(node, "'definitions' must map names to expressions");
    for (const auto& item : node) {
      const std::string name = item.first.as<std::string>();
      if (symbols.count(name) != 0) r.fail(item.first, "'" + name + "' is already defined");
      symbols[name] = expand_dt(r.expression(item.second, "definition '" + name + "'", symbols, dt));
    }
  }

  for (const char* key : {"kinetic_energy", "potential_energy"}) {
    if (!root[key]) r.fail(root, std::string("the energy file has no '") + key + "'");
  }
  spec.T = expand_dt(r.expression(root["kinetic_energy"], "kinetic_energy", symbols, dt));
  spec.T_where = r.at(root["kinetic_energy"]);
  spec.U = expand_dt(r.expression(root["potential_energy"], "potential_energy", symbols, dt));
  spec.U_where = r.at(root["potential_energy"]);
  if (has_any(spec.U, spec.qd)) {
    r.fail(root["potential_energy"], "potential_energy depends on a velocity; U must be a function of q only");
  }
  // T(q, lambda qd) = lambda^2 T(q, qd): a quadratic form in the velocities
  {
    const GiNaC::symbol lambda("lambda");
    GiNaC::lst scaled;
    for (const GiNaC::symbol& v : spec.qd) scaled.append(v == lambda * v);
    const GiNaC::ex residual = (spec.T.subs(scaled) - lambda * lambda * spec.T).expand();
    if (!residual.is_zero() && !residual.normal().is_zero()) {
      r.fail(root["kinetic_energy"],
             "kinetic_energy is not a quadratic form in the velocities (every term must have exactly two velocity factors)");
    }
  }

  if (root["actuated"]) {
    const YAML::Node node = root["actuated"];
    if (!node.IsSequence()) r.fail(node, "'actuated' must be a list, like [q1, q2]");
    for (const auto& a : node) {
      InputSpec input;
      input.name = r.text(a, "actuated quantity");
      SymbolTable with_velocities = coordinates_only;
      for (const GiNaC::symbol& v : spec.qd) with_velocities[v.get_name()] = v;
      input.value = r.expression(a, "actuated quantity", with_velocities);
      input.where = r.at(a);
      if (has_any(input.value, spec.qd)) {
        r.fail(a, "actuated quantity '" + input.name + "' depends on a velocity; it must be a function of q only");
      }
      spec.inputs.push_back(input);
    }
  }
  return spec;
}

bool is_energy_file(const std::string& path) {
  if (!has_extension(path, ".yaml") && !has_extension(path, ".yml")) return false;
  try {
    // bounded read: a device or a huge file is the model reader's to refuse
    const YAML::Node root = YAML::Load(read_text_file(path));
    return root.IsMap() && (root["kinetic_energy"] || root["potential_energy"]);  // the energy reader says what is missing
  } catch (const std::exception&) {
    return false;  // the model reader will say what is wrong
  }
}

EnergySpec read_energy_yaml(const std::string& path) {
  return read_energy_yaml_string(read_text_file(path, "energy file"), path);
}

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
