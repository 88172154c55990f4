// Hybrid system files: YAML nodes to a HybridSystem, every problem at its line.
#include "eom/files/hybrid_file.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <yaml-cpp/yaml.h>

#include "eom/core/check.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/io/text_file.hpp"
#include "eom/symbolic/virtual_constraints.hpp"
#include "eom/symbolic/compile_program.hpp"
#include "hybrid_reader.hpp"
#include "optimize_section.hpp"
#include "yaml_reader.hpp"

namespace eom {
namespace {

using namespace hybrid_reader;

const std::vector<std::string> kTopKeys = {"name",    "model",      "base",    "contacts", "relabel",  "parameters", "ground", "domains",
                                           "transitions", "initial", "optimum", "integrator", "simulate", "checks", "optimize"};
const std::vector<std::string> kBaseKeys = {"type", "plane", "coordinates"};
const std::vector<std::string> kGroundKeys = {"height", "slope", "friction"};
const std::vector<std::string> kDomainKeys = {"name", "contacts", "controller"};
const std::vector<std::string> kControllerKeys = {"type", "joints", "kp", "kd", "reference", "u", "phase", "outputs", "desired",
                                                  "epsilon", "torque_limit"};
const std::vector<std::string> kBezierKeys = {"phase", "alpha", "impact_invariant"};
const std::vector<std::string> kTransitionKeys = {"from", "to", "guard", "reset"};
const std::vector<std::string> kGuardKeys = {"contact", "expression", "direction", "after", "min_step"};
const std::vector<std::string> kResetKeys = {"impact", "release", "relabel", "restitution"};
const std::vector<std::string> kInitialKeys = {"domain", "q", "qd"};
const std::vector<std::string> kOptimumKeys = {"period", "intervals", "fitted"};
const std::vector<std::string> kIntegratorKeys = {"rtol", "atol", "method", "max_step"};
const std::vector<std::string> kSimulateKeys = {"tf", "steps", "dt"};

CheckPolicy policy(const Reader& r, const YAML::Node& node, const std::string& what) {
  const std::string p = r.text(node, what);
  if (const auto parsed = parse_check_policy(p)) return *parsed;
  r.fail(node, "unknown policy '" + p + "' for " + what + did_you_mean(p, {"error", "warn", "off"}) + "; the policies are error, warn and off");
}

// checks: {lift_off: warn, penetration: {policy: error, tolerance: 0.01}, fall: {link: torso, height: 0.3}, ...}
void read_checks(const Reader& r, const YAML::Node& node, const Model& model, PhysicalChecks& c) {
  std::vector<std::string> keys = PhysicalChecks::names();
  keys.push_back("all");
  r.expect_map(node, "the checks", keys);
  if (node["all"]) c.set_all(policy(r, node["all"], "all checks"));
  // each check: a policy, or {policy: ..., and its settings}
  const auto one = [&](const std::string& key, const std::vector<std::string>& settings, const std::function<void(const YAML::Node&)>& read) {
    CheckPolicy& p = *c.policy(key);
    const YAML::Node n = node[key];
    if (!n) return;
    if (n.IsScalar()) {
      p = policy(r, n, "check '" + key + "'");
      return;
    }
    std::vector<std::string> allowed = settings;
    allowed.push_back("policy");
    r.expect_map(n, "check '" + key + "'", allowed);
    if (n["policy"]) p = policy(r, n["policy"], "check '" + key + "'");
    if (read) read(n);
  };
  for (const char* plain : {"lift_off", "slip", "impact", "joint_limits"}) one(plain, {}, {});
  one("penetration", {"tolerance"}, [&](const YAML::Node& n) {
    if (n["tolerance"]) c.penetration_tolerance = bounded(r, n["tolerance"], "penetration tolerance", 0, false);
  });
  one("start", {"tolerance"}, [&](const YAML::Node& n) {
    if (n["tolerance"]) c.start_tolerance = bounded(r, n["tolerance"], "start tolerance", 0, false);
  });
  one("fall", {"link", "height"}, [&](const YAML::Node& n) {
    if (n["link"]) {
      const std::string link = r.text(n["link"], "fall link");
      c.fall_link = model.link_index(link);
      if (c.fall_link < 0) r.fail(n["link"], "no link '" + link + "'" + did_you_mean(link, model.link_name));
    }
    if (n["height"]) c.fall_height = number(r, n["height"], "fall height");
  });
}

// A list of `size` expressions, or one expression given for all.
std::vector<GiNaC::ex> expressions(const Reader& r, const YAML::Node& node, const std::string& what, const SymbolTable& symbols,
                                   int size) {
  if (node.IsScalar() && size == 1) return {r.expression(node, what, symbols)};
  if (!node.IsSequence() || static_cast<int>(node.size()) != size) {
    r.fail(node, what + " must be a list of " + std::to_string(size) + " expressions (one per input)");
  }
  std::vector<GiNaC::ex> out;
  for (const auto& item : node) out.push_back(r.expression(item, what, symbols));
  return out;
}

// One value for all, or a list of `size`.
Eigen::VectorXd gains(const Reader& r, const YAML::Node& node, const std::string& what, int size) {
  if (node.IsScalar()) return Eigen::VectorXd::Constant(size, number(r, node, what));
  return numbers(r, node, what, size);
}

// What an hzd controller says, before it is compiled (impact invariance
// changes its first coefficients, once the transitions are known).
struct HzdSpec {
  VirtualConstraints vc;
  bool impact_invariant = false;
};

HzdSpec hzd_spec(const Reader& r, const YAML::Node& node, const Model& model, const Names& n, const BezierOverride* bezier) {
  HzdSpec spec;
  VirtualConstraints& vc = spec.vc;
  vc.q = n.q;
  vc.qd = n.qd;
  const int nu = model.nu;
  for (const char* key : {"phase", "outputs", "desired", "kp", "kd"}) {
    if (!node[key]) {
      r.fail(node, std::string("an hzd controller needs '") + key +
                       "' (phase: theta(q); outputs: h0(q), one per input; desired: h_d(theta); kp, kd: output gains)");
    }
  }
  if (nu == 0) r.fail(node, "an hzd controller needs inputs; the model has none ('actuated:')");
  SymbolTable q_only;
  for (const auto& [name, value] : n.table) {
    if (GiNaC::is_a<GiNaC::numeric>(value)) q_only[name] = value;
  }
  for (const GiNaC::symbol& s : n.q) q_only[s.get_name()] = s;
  vc.phase = r.expression(node["phase"], "hzd phase", q_only);
  vc.actuated = expressions(r, node["outputs"], "hzd outputs", q_only, nu);

  // h_d(theta): Bezier polynomials in s = (theta - theta+) / (theta- - theta+), or expressions of theta
  const YAML::Node desired = node["desired"];
  if (desired.IsMap()) {
    if (!desired["bezier"] || desired.size() != 1) {
      r.fail(desired, "'desired' is a list of expressions of theta or {bezier: {phase: [theta+, theta-], alpha: [[...], ...]}}");
    }
    const YAML::Node b = desired["bezier"];
    r.expect_map(b, "the Bezier polynomials", kBezierKeys);
    if (!b["phase"] || !b["alpha"]) r.fail(b, "bezier needs 'phase: [theta+, theta-]' (the phase at the start and end of a step) and 'alpha'");
    if (b["impact_invariant"]) spec.impact_invariant = boolean(r, b["impact_invariant"], "impact_invariant");
    const YAML::Node phase = b["phase"];
    if (spec.impact_invariant && phase.IsScalar()) {
      vc.theta_minus = number(r, phase, "bezier phase");  // theta+ follows from the impact
      vc.theta_plus = vc.theta_minus - 1;
    } else {
      const Eigen::VectorXd range = numbers(r, phase, "bezier phase", 2);
      vc.theta_plus = range[0];
      vc.theta_minus = range[1];
    }
    if (!(std::abs(vc.theta_minus - vc.theta_plus) > 1e-12)) r.fail(phase, "the Bezier phase range is empty: theta+ = theta-");
    const YAML::Node alpha = b["alpha"];
    if (!alpha.IsSequence() || static_cast<int>(alpha.size()) != nu) {
      r.fail(alpha, "alpha needs one row of coefficients per output (" + std::to_string(nu) + ")");
    }
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      const YAML::Node row = alpha[i];
      if (!row.IsSequence() || row.size() < 2) r.fail(row, "a row of alpha needs at least 2 coefficients (degree 1)");
      if (i == 0) vc.alpha.resize(nu, static_cast<Eigen::Index>(row.size()));
      if (static_cast<Eigen::Index>(row.size()) != vc.alpha.cols()) r.fail(row, "every row of alpha needs the same number of coefficients");
      for (std::size_t k = 0; k < row.size(); ++k) vc.alpha(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = number(r, row[k], "alpha");
    }
    if (bezier != nullptr) {  // given from outside the file (Python's with_bezier)
      if (bezier->alpha.size() > 0) {
        if (bezier->alpha.rows() != nu || bezier->alpha.cols() < 2) {
          throw ArgumentError(fmt::format("with_bezier: alpha needs {} rows (one per output) of at least 2 coefficients, not {} x {}", nu,
                                          bezier->alpha.rows(), bezier->alpha.cols()));
        }
        if (!bezier->alpha.allFinite()) throw ArgumentError("with_bezier: alpha is not finite");
        vc.alpha = bezier->alpha;
      }
      if (!std::isnan(bezier->theta_plus)) vc.theta_plus = bezier->theta_plus;
      if (!std::isnan(bezier->theta_minus)) vc.theta_minus = bezier->theta_minus;
      if (!std::isfinite(vc.theta_plus) || !std::isfinite(vc.theta_minus) || !(std::abs(vc.theta_minus - vc.theta_plus) > 1e-12)) {
        throw ArgumentError("with_bezier: the phase range [theta+, theta-] must be finite and not empty");
      }
    }
  } else {
    if (bezier != nullptr) throw ArgumentError("with_bezier: this domain's HZD outputs are expressions of theta, not Bezier polynomials");
    SymbolTable with_theta = q_only;
    with_theta["theta"] = vc.theta;
    vc.desired = expressions(r, desired, "hzd desired", with_theta, nu);
  }
  return spec;
}

// `invariance`: makes an hzd controller's Bezier polynomials impact invariant
// (given the controller's virtual constraints, where they are asked to be).
using Invariance = std::function<void(const YAML::Node&, VirtualConstraints&)>;

Controller controller(const Reader& r, const YAML::Node& node, const Model& model, const Names& n, const Invariance& invariance,
                      const BezierOverride* bezier) {
  Controller c;
  const std::string type = node.IsScalar() ? node.Scalar() : (node.IsMap() && node["type"] ? r.text(node["type"], "controller type") : "");
  if (node.IsMap()) r.expect_map(node, "the controller", kControllerKeys);
  const std::vector<std::string> kinds = {"passive", "pd", "torque", "hzd"};
  if (type == "passive") return c;
  if (std::find(kinds.begin(), kinds.end(), type) == kinds.end()) {
    r.fail(node, "unknown controller '" + type + "'" + did_you_mean(type, kinds) + "; the controllers are passive, pd, torque and hzd");
  }
  if (!node.IsMap()) r.fail(node, "a " + type + " controller needs its settings: {type: " + type + ", ...}");
  const int nu = model.nu;
  if (type == "pd") {
    if (!node["kp"] || !node["kd"]) r.fail(node, "a pd controller needs kp and kd");
    c.kind = Controller::Kind::kPd;
    c.kp.setZero(nu);
    c.kd.setZero(nu);
    c.reference.setZero(nu);
    if (node["joints"]) {
      // PD loops on the named inputs (actuated joints) only
      const YAML::Node joints = node["joints"];
      if (!joints.IsSequence() || joints.size() == 0) r.fail(joints, "'joints' must list actuated joints, like [q1, q2]");
      const int nj = static_cast<int>(joints.size());
      const Eigen::VectorXd kp = gains(r, node["kp"], "kp", nj), kd = gains(r, node["kd"], "kd", nj);
      const Eigen::VectorXd ref = node["reference"] ? gains(r, node["reference"], "reference", nj) : Eigen::VectorXd::Zero(nj);
      for (int j = 0; j < nj; ++j) {
        const std::string name = r.text(joints[static_cast<std::size_t>(j)], "joint name");
        const auto it = std::find(model.input_name.begin(), model.input_name.end(), name);
        if (it == model.input_name.end()) {
          std::string list;
          for (const std::string& i : model.input_name) list += (list.empty() ? "" : ", ") + i;
          r.fail(joints[static_cast<std::size_t>(j)], "the controller names joint '" + name + "', which is not an actuated joint" +
                                                        did_you_mean(name, model.input_name) + " (the inputs: " + (list.empty() ? "none" : list) + ")");
        }
        const auto i = static_cast<int>(it - model.input_name.begin());
        c.kp[i] = kp[j];
        c.kd[i] = kd[j];
        c.reference[i] = ref[j];
      }
    } else {
      c.kp = gains(r, node["kp"], "kp", nu);
      c.kd = gains(r, node["kd"], "kd", nu);
      if (node["reference"]) c.reference = gains(r, node["reference"], "reference", nu);
    }
  } else if (type == "torque") {
    if (!node["u"]) r.fail(node, "a torque controller needs 'u': one expression of t, q and qd (NAMEdot) per input");
    c.kind = Controller::Kind::kTorque;
    SymbolTable symbols = n.table;
    const GiNaC::symbol t("t");
    symbols["t"] = t;
    c.torque = compile(r, node["u"], expressions(r, node["u"], "torque u", symbols, nu), concat(concat({t}, n.q), n.qd));
  } else {
    HzdSpec spec = hzd_spec(r, node, model, n, bezier);
    if (spec.impact_invariant) invariance(node["desired"]["bezier"], spec.vc);
    c.kind = Controller::Kind::kHzd;
    c.bezier_alpha = spec.vc.alpha;
    c.theta_plus = spec.vc.theta_plus;
    c.theta_minus = spec.vc.theta_minus;
    try {
      c.virtual_constraints = compile_virtual_constraints(spec.vc);
    } catch (const ArgumentError& e) {
      r.fail(node, e.what());
    }
    c.hzd_kp = number(r, node["kp"], "hzd kp");
    c.hzd_kd = number(r, node["kd"], "hzd kd");
    if (node["epsilon"]) c.epsilon = number(r, node["epsilon"], "hzd epsilon");
    if (!(c.hzd_kp > 0) || !(c.hzd_kd > 0) || !(c.epsilon > 0)) r.fail(node, "hzd gains kp, kd and epsilon must be positive");
  }
  if (node["torque_limit"]) {
    if (nu == 0) r.fail(node["torque_limit"], "torque_limit: the model has no inputs ('actuated:') to limit");
    c.torque_limit = gains(r, node["torque_limit"], "torque_limit", nu);
    if (!(c.torque_limit.minCoeff() > 0)) r.fail(node["torque_limit"], "torque limits must be positive");
  }
  return c;
}

// What a hybrid file adds to its model for walking (a URDF robot has none
// of it): a floating base, contacts and the relabel map. Their text is kept
// for the files written from this one (eom optimize --write-hybrid).
void add_robot(const Reader& r, const YAML::Node& root, ModelSpec& spec, HybridFile& out) {
  SymbolTable params;
  for (const ParameterSpec& p : spec.parameters) params[p.name] = p.symbol;
  if (const YAML::Node b = root["base"]) {
    std::string type;
    if (b.IsScalar()) {
      type = r.text(b, "base");
    } else {
      r.expect_map(b, "the base", kBaseKeys);
      if (!b["type"]) r.fail(b, "the base needs a 'type': planar or free");
      type = r.text(b["type"], "base type");
    }
    if (type == "planar") {
      PlanarBase base;
      if (b.IsMap() && b["plane"]) base.plane = r.text(b["plane"], "base plane");
      if (base.plane == "xy") base.up = "base_y";
      if (b.IsMap() && b["coordinates"]) {
        const YAML::Node c = b["coordinates"];
        if (!c.IsSequence() || c.size() != 3) r.fail(c, "a planar base's coordinates are three names: forward, up and pitch, like [x, z, pitch]");
        base.forward = r.text(c[0], "base coordinate");
        base.up = r.text(c[1], "base coordinate");
        base.pitch = r.text(c[2], "base coordinate");
      }
      add_planar_base(spec, base, r.at(b));
    } else if (type == "free") {
      if (b.IsMap() && (b["plane"] || b["coordinates"])) r.fail(b, "a free base has no plane or coordinates (they are base_x ... base_qw)");
      try {
        add_floating_base(spec, "base");
      } catch (const InputError& e) {
        r.fail(b, e.message());
      }
    } else {
      r.fail(b.IsMap() ? b["type"] : b, "unknown base type '" + type + "'" + did_you_mean(type, {"planar", "free"}) +
                                             "; a base is planar (x, z and pitch) or free (a 6-dof free joint)");
    }
  }
  if (root["contacts"]) read_contacts(r, root["contacts"], params, spec);
  if (root["relabel"]) read_relabel(r, root["relabel"], params, spec);
  for (const char* key : {"base", "contacts", "relabel"}) {
    if (!root[key]) continue;
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << key << YAML::Value << YAML::Flow << root[key] << YAML::EndMap;
    out.robot_yaml += std::string(e.c_str()) + "\n";
  }
}

struct Parameters {
  ParameterValues model;      // what the model file's parameters become
  ParameterValues all;        // with the hybrid file's own
  SymbolTable constants;      // all as numbers, for the file's expressions
};

// `parameters:` names the model's parameters (new values) or the hybrid
// file's own (Bezier coefficients, gains, states may use them); `overrides`
// (--set, Python's with_parameters) replace either.
Parameters read_parameters(Reader& r, const YAML::Node& root, const ModelSpec& spec, const ParameterValues& overrides) {
  Parameters out;
  std::set<std::string> model_names;
  for (const ParameterSpec& p : spec.parameters) model_names.insert(p.name);
  std::set<std::string> coordinates;
  for (const LinkSpec& l : spec.links) {
    if (!l.coordinate.empty()) coordinates.insert(l.coordinate);
  }
  std::set<std::string> file_names;
  SymbolTable known;  // numbers so far: a file parameter may use the earlier ones
  if (const YAML::Node p = root["parameters"]) {
    if (!p.IsMap()) r.fail(p, "'parameters' must map model parameters to values");
    for (const auto& item : p) {
      const std::string name = r.text(item.first, "parameter name");
      if (model_names.count(name) == 0) {
        if (name == "pi" || name == "t" || name == "theta") r.fail(item.first, "'" + name + "' is a reserved name");
        for (const std::string& c : coordinates) {
          if (name == c || name == c + "dot") r.fail(item.first, "parameter '" + name + "' has the name of a coordinate or its rate");
        }
        if (!file_names.insert(name).second) r.fail(item.first, "parameter '" + name + "' is defined twice");
      }
      double v = 0;
      if (const auto o = overrides.find(name); o != overrides.end()) {
        v = o->second;
      } else {
        v = number(r, item.second, "parameter '" + name + "'");
      }
      if (model_names.count(name) != 0) out.model[name] = v;
      out.all[name] = v;
      known[name] = GiNaC::numeric(v);
      r.set_constants(known);
    }
  }
  for (const auto& [name, value] : overrides) {
    if (model_names.count(name) == 0 && file_names.count(name) == 0) {
      std::vector<std::string> names(model_names.begin(), model_names.end());
      names.insert(names.end(), file_names.begin(), file_names.end());
      r.fail(root["parameters"] ? root["parameters"] : root["model"], "unknown parameter '" + name + "'" + did_you_mean(name, names) +
                                                                          " (the model's and this file's parameters: " +
                                                                          (names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))) + ")");
    }
    if (!std::isfinite(value)) r.fail(root["parameters"] ? root["parameters"] : root["model"], "parameter '" + name + "' must be finite");
    if (model_names.count(name) != 0) out.model[name] = value;
    out.all[name] = value;
  }
  // the model's parameters the file leaves alone keep the model file's values
  const std::vector<double> model_values = parameter_values(spec, out.model);
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) out.all.emplace(spec.parameters[i].name, model_values[i]);
  for (const auto& [name, value] : out.all) out.constants[name] = GiNaC::numeric(value);
  r.set_constants({});
  return out;
}

}  // namespace

HybridFile read_hybrid_yaml(const std::string& path, const ParameterValues& overrides, const std::string& required_model,
                            const BezierOverrides& bezier) {
  const std::string text = read_text_file(path, "hybrid system file");
  if (const auto first = text.find_first_not_of(" \t\r\n"); first != std::string::npos && text[first] == '<') {
    throw InputError({path, 1}, "this is an XML file (a URDF model?); simulate and gait take a hybrid system file (YAML) that names a "
                                "model file and adds domains, guards and resets (docs/hybrid-format.md)");
  }
  const YAML::Node root = load_yaml(text, path);
  HybridFile out;
  out.file = path;
  try {
    Reader r(path, root);
    if (!root.IsDefined() || root.IsNull()) throw InputError({path, 1}, "the hybrid system file is empty");
    const auto model_like = [&] {
      if (!root.IsMap() || root["domains"]) return false;
      for (const char* key : {"links", "coordinates", "dh", "kinetic_energy", "potential_energy", "gravity"}) {
        if (root[key]) return true;
      }
      return false;
    };
    if (model_like()) {
      throw InputError({path, 1}, "this is a model file; simulate and gait take a hybrid system file, which names a model file and adds "
                                  "domains, guards and resets (docs/hybrid-format.md)");
    }
    r.expect_map(root, "the hybrid system", kTopKeys);
    if (!root["model"]) r.fail(root, "the hybrid system needs 'model: FILE' (a model file, relative to this one)");
    const std::filesystem::path model_path = std::filesystem::path(path).parent_path() / r.text(root["model"], "model file");
    out.model_file = model_path.lexically_normal().string();
    if (!required_model.empty() && out.model_file != required_model) {
      r.fail(root["model"], "the model file must be the one this system carries, not '" + r.text(root["model"], "model file") + "'");
    }
    HybridSystem& s = out.system;
    {
      std::error_code ec;
      const auto status = std::filesystem::status(model_path, ec);
      if (!std::filesystem::exists(status)) r.fail(root["model"], "the model file '" + r.text(root["model"], "model file") + "' is not there (looked for " + out.model_file + ")");
      if (std::filesystem::is_directory(status)) r.fail(root["model"], "the model file '" + out.model_file + "' is a directory");
    }
    ModelSpec spec = read_model_spec(out.model_file);
    add_robot(r, root, spec, out);
    const Parameters values = read_parameters(r, root, spec, overrides);
    try {
      s.model = build_model(spec, values.model);
    } catch (const InputError& e) {
      if (e.where().file == "--set") r.fail(root["parameters"] ? root["parameters"] : root["model"], e.message());
      throw;
    }
    r.set_constants(values.constants);
    out.model_parameters = values.model;
    const Model& model = s.model;
    const Names symbols = names(model, values.all);

    s.ground = Ground::level(model);
    if (root["ground"]) {
      const YAML::Node g = root["ground"];
      r.expect_map(g, "the ground", kGroundKeys);
      const double slope = g["slope"] ? number(r, g["slope"], "ground slope") : 0.0;
      s.ground = Ground::sloped(model, slope);
      if (g["height"]) s.ground.point = number(r, g["height"], "ground height") * ground_normal(model);
      if (g["friction"]) {
        // one coefficient for every contact, or a map of contacts to theirs
        const YAML::Node f = g["friction"];
        if (f.IsMap()) {
          s.contact_friction.assign(static_cast<std::size_t>(model.ncontact), NAN);
          for (const auto& item : f) {
            const std::string name = r.text(item.first, "contact name");
            const int c = model.contact_index(name);
            if (c < 0) r.fail(item.first, "ground friction: no contact '" + name + "'" + did_you_mean(name, model.contact_name));
            s.contact_friction[static_cast<std::size_t>(c)] = bounded(r, item.second, "friction of '" + name + "'", 0, false);
          }
        } else {
          s.ground.friction = f.IsScalar() && f.Scalar() == "inf" ? INFINITY : bounded(r, f, "ground friction", 0, false);
        }
      }
    }
    if (root["checks"]) read_checks(r, root["checks"], model, s.checks);

    if (!root["domains"] || !root["domains"].IsSequence() || root["domains"].size() == 0) {
      r.fail(root["domains"] ? root["domains"] : root, "the hybrid system needs a list of 'domains'");
    }
    std::vector<YAML::Node> controller_nodes;  // read once the transitions are known
    for (const auto& node : root["domains"]) {
      r.expect_map(node, "a domain", kDomainKeys);
      Domain d;
      if (!node["name"]) r.fail(node, "a domain needs a 'name'");
      d.name = r.text(node["name"], "domain name");
      for (const Domain& other : s.domains) {
        if (other.name == d.name) r.fail(node["name"], "domain '" + d.name + "' is defined twice");
      }
      if (node["contacts"]) d.contacts = contacts(r, node["contacts"], model, "domain '" + d.name + "' contacts");
      controller_nodes.push_back(node["controller"]);
      s.domains.push_back(d);
    }

    if (root["transitions"]) {
      if (!root["transitions"].IsSequence()) r.fail(root["transitions"], "'transitions' must be a list");
      for (const auto& node : root["transitions"]) {
        r.expect_map(node, "a transition", kTransitionKeys);
        Transition t;
        if (!node["from"] || !node["guard"]) r.fail(node, "a transition needs 'from' and 'guard'");
        t.from = domain_index(r, node["from"], s.domains);
        t.to = node["to"] ? domain_index(r, node["to"], s.domains) : t.from;
        const YAML::Node g = node["guard"];
        r.expect_map(g, "the guard", kGuardKeys);
        if (!g["contact"] == !g["expression"]) {
          r.fail(g, "the guard needs either 'contact' (the point whose arrival at the ground ends the domain) or 'expression' "
                    "(g(q, qd) crossing zero)");
        }
        ContactSet guard;
        if (g["contact"]) {
          if (g["direction"]) r.fail(g["direction"], "a contact guard fires as the point comes down; 'direction' is for expressions");
          guard = contacts(r, g["contact"], model, "guard contact");
          if (guard.size() != 1) r.fail(g["contact"], "the guard names one contact");
          for (int c = 0; c < model.ncontact; ++c) {
            if (guard.contains(c)) t.guard_contact = c;
          }
        } else {
          t.guard = compile(r, g["expression"], {r.expression(g["expression"], "guard expression", symbols.table)}, concat(symbols.q, symbols.qd));
          if (g["direction"]) {
            const std::string d = r.text(g["direction"], "guard direction");
            if (d == "falling") t.guard_direction = -1;
            else if (d == "rising") t.guard_direction = 1;
            else if (d == "either") t.guard_direction = 0;
            else r.fail(g["direction"], "unknown guard direction '" + d + "'; the directions are falling, rising and either");
          }
        }
        if (g["after"]) t.ignore_before = bounded(r, g["after"], "guard 'after'", 0, false);
        if (g["min_step"]) t.min_step = number(r, g["min_step"], "guard 'min_step'");
        t.arriving = guard;
        if (node["reset"]) {
          const YAML::Node reset = node["reset"];
          r.expect_map(reset, "the reset", kResetKeys);
          if (reset["impact"]) t.arriving = contacts(r, reset["impact"], model, "reset impact");
          if (reset["release"]) t.releasing = contacts(r, reset["release"], model, "reset release");
          if (reset["relabel"]) t.relabel = boolean(r, reset["relabel"], "relabel");
          if (t.relabel && model.relabel.empty()) {
            r.fail(reset["relabel"], "the model has no relabel map (add 'relabel:' to " + out.model_file + ")");
          }
          if (reset["restitution"]) {
            t.restitution = number(r, reset["restitution"], "restitution");
            if (!(t.restitution >= 0 && t.restitution <= 1)) r.fail(reset["restitution"], "restitution must be in [0, 1]");
          }
        }
        s.transitions.push_back(t);
      }
    }

    if (root["initial"]) {
      const YAML::Node init = root["initial"];
      r.expect_map(init, "the initial state", kInitialKeys);
      if (init["domain"]) out.initial_domain = domain_index(r, init["domain"], s.domains);
      if (init["q"]) out.q0 = numbers(r, init["q"], "initial q", model.nq);
      if (init["qd"]) out.qd0 = numbers(r, init["qd"], "initial qd", model.nv);
    }
    if (root["optimum"]) {
      const YAML::Node o = root["optimum"];
      r.expect_map(o, "the optimum", kOptimumKeys);
      if (!o["period"]) r.fail(o, "the optimum needs its period");
      if (out.q0.size() == 0 || out.qd0.size() == 0) r.fail(o, "the optimum is the initial state's gait: give initial: {q: ..., qd: ...}");
      out.has_optimum = true;
      out.optimum.q = out.q0;
      out.optimum.qd = out.qd0;
      out.optimum.period = bounded(r, o["period"], "the optimum's period", 0, true);
      if (o["intervals"]) out.optimum.intervals = whole_number(r, o["intervals"], "the optimum's intervals", 1, 10000);
      if (o["fitted"]) out.optimum.fitted = boolean(r, o["fitted"], "fitted");
    }
    if (root["integrator"]) {
      const YAML::Node i = root["integrator"];
      r.expect_map(i, "the integrator", kIntegratorKeys);
      if (i["rtol"]) out.options.integrator.rtol = number(r, i["rtol"], "rtol");
      if (i["atol"]) out.options.integrator.atol = number(r, i["atol"], "atol");
      if (i["max_step"]) out.options.integrator.max_step = bounded(r, i["max_step"], "max_step", 0, false);
      if (i["method"]) {
        const std::string m = r.text(i["method"], "integrator method");
        if (m == "adams") out.options.integrator.method = IntegratorOptions::Method::kAdams;
        else if (m == "bdf") out.options.integrator.method = IntegratorOptions::Method::kBdf;
        else r.fail(i["method"], "unknown integrator method '" + m + "'; the methods are adams and bdf");
      }
      if (!(out.options.integrator.rtol > 0) || !(out.options.integrator.atol > 0)) r.fail(i, "tolerances must be positive");
    }
    // the controllers, last: impact invariance needs the transitions and a guess of the state
    for (std::size_t k = 0; k < controller_nodes.size(); ++k) {
      const YAML::Node node = controller_nodes[k];
      if (!node) continue;
      const Invariance invariance = [&](const YAML::Node& where, VirtualConstraints& vc) {
        int transition = -1;
        for (std::size_t t = 0; t < s.transitions.size() && transition < 0; ++t) {
          if (s.transitions[t].from == static_cast<int>(k)) transition = static_cast<int>(t);
        }
        if (transition < 0) r.fail(where, "impact invariance needs a transition out of domain '" + s.domains[k].name + "'");
        try {
          const ImpactInvariance found = make_impact_invariant(vc, s, transition, out.q0);
          if (out.q0.size() == 0 && static_cast<int>(k) == out.initial_domain) {
            out.q0 = found.q_plus;  // a start on the zero dynamics, at unit phase rate before the impact
            out.qd0 = found.qd_plus;
          }
        } catch (const ArgumentError& e) {
          r.fail(where, e.what());
        }
      };
      const auto given = bezier.find(s.domains[k].name);
      const BezierOverride* b = given != bezier.end() ? &given->second : nullptr;
      if (b != nullptr && !node) throw ArgumentError("with_bezier: domain '" + s.domains[k].name + "' has no HZD controller");
      s.domains[k].controller = controller(r, node, model, symbols, invariance, b);
      if (b != nullptr && s.domains[k].controller.kind != Controller::Kind::kHzd) {
        throw ArgumentError("with_bezier: domain '" + s.domains[k].name + "' has no HZD controller");
      }
    }
    for (const auto& given_bezier : bezier) {
      const std::string& name = given_bezier.first;  // (clang 14 captures no structured binding)
      if (std::none_of(s.domains.begin(), s.domains.end(), [&](const Domain& d) { return d.name == name; })) {
        std::vector<std::string> names;
        for (const Domain& d : s.domains) names.push_back(d.name);
        throw ArgumentError("with_bezier: no domain '" + name + "'" + did_you_mean(name, names));
      }
    }
    if (root["simulate"]) {
      const YAML::Node sim = root["simulate"];
      r.expect_map(sim, "the simulation settings", kSimulateKeys);
      if (sim["tf"]) out.options.t_final = bounded(r, sim["tf"], "tf", 0, false);
      if (sim["steps"]) {
        const double steps = bounded(r, sim["steps"], "steps", 0, false);
        if (steps != std::floor(steps) || steps > out.options.event_budget) {
          r.fail(sim["steps"], fmt::format("steps must be a whole number of impacts from 0 to {}, not {:.6g}", out.options.event_budget, steps));
        }
        out.options.max_events = static_cast<int>(steps);
      }
      if (sim["dt"]) out.options.sample_dt = bounded(r, sim["dt"], "dt", 0, true);
      if (out.options.t_final / out.options.sample_dt > static_cast<double>(out.options.sample_budget)) {
        r.fail(sim, fmt::format("tf / dt = {:.3g} samples, beyond the budget of {} (a larger dt or a shorter tf)",
                                out.options.t_final / out.options.sample_dt, out.options.sample_budget));
      }
    }
    if (root["optimize"]) {
      out.design = read_optimize_section(r, root["optimize"], out, symbols.table);
      out.has_design = true;
    }
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line >= 0 ? e.mark.line + 1 : 0}, e.msg);
  }
  return out;
}

CompiledSystem compiled_system_of(const HybridFile& file) {
  CompiledSystem c;
  c.source = file.file;
  c.system = file.system;
  c.initial_domain = file.initial_domain;
  c.q0 = file.q0;
  c.qd0 = file.qd0;
  c.options = file.options;
  c.options.progress = nullptr;
  return c;
}

HybridFile hybrid_file_of(CompiledSystem compiled, const std::string& path) {
  HybridFile h;
  h.file = path;
  h.model_file = compiled.source;
  h.system = std::move(compiled.system);
  h.initial_domain = compiled.initial_domain;
  h.q0 = std::move(compiled.q0);
  h.qd0 = std::move(compiled.qd0);
  h.options = compiled.options;
  return h;
}

}  // namespace eom
