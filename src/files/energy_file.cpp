// Energy files (docs/model-format.md, "Energy files"): T, U and the actuated
// quantities as expressions, read into an EnergySpec.
#include "eom/files/energy_file.hpp"

#include <fstream>
#include <sstream>

#include "eom/symbolic/trig_poly.hpp"
#include "yaml_reader.hpp"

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

}  // namespace eom
