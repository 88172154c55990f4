// Hybrid system files: YAML nodes to a HybridSystem, every problem at its line.
#include "eom/io/hybrid_file.hpp"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "eom/algorithm/check.hpp"
#include "eom/io/build_model.hpp"
#include "eom/io/expression.hpp"
#include "eom/io/text_file.hpp"
#include "yaml_reader.hpp"

namespace eom {
namespace {

const std::vector<std::string> kTopKeys = {"name", "model", "parameters", "ground", "domains", "transitions", "initial", "integrator", "simulate"};
const std::vector<std::string> kGroundKeys = {"height", "slope"};
const std::vector<std::string> kDomainKeys = {"name", "contacts", "controller"};
const std::vector<std::string> kControllerKeys = {"type", "kp", "kd", "reference"};
const std::vector<std::string> kTransitionKeys = {"from", "to", "guard", "reset"};
const std::vector<std::string> kGuardKeys = {"contact", "after", "min_step"};
const std::vector<std::string> kResetKeys = {"impact", "release", "relabel", "restitution"};
const std::vector<std::string> kInitialKeys = {"domain", "q", "qd"};
const std::vector<std::string> kIntegratorKeys = {"rtol", "atol", "method", "max_step"};
const std::vector<std::string> kSimulateKeys = {"tf", "steps", "dt"};

double number(const Reader& r, const YAML::Node& node, const std::string& what) {
  const double v = expression_value(r.expression(node, what, {}));
  if (!std::isfinite(v)) r.fail(node, what + " is not finite");
  return v;
}

Eigen::VectorXd numbers(const Reader& r, const YAML::Node& node, const std::string& what, int size) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != size) {
    r.fail(node, what + " must be a list of " + std::to_string(size) + " values");
  }
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) v[k] = number(r, node[static_cast<std::size_t>(k)], what);
  return v;
}

ContactSet contacts(const Reader& r, const YAML::Node& node, const Model& model, const std::string& what) {
  std::vector<std::string> names;
  if (node.IsScalar()) {
    names.push_back(node.Scalar());
  } else if (node.IsSequence()) {
    for (const auto& n : node) names.push_back(r.text(n, what));
  } else {
    r.fail(node, what + " must be a contact name or a list of them");
  }
  try {
    return model.contacts(names);
  } catch (const ArgumentError& e) {
    r.fail(node, what + ": " + e.what());
  }
}

int domain_index(const Reader& r, const YAML::Node& node, const std::vector<Domain>& domains) {
  const std::string name = r.text(node, "domain name");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < domains.size(); ++k) {
    if (domains[k].name == name) return static_cast<int>(k);
    names.push_back(domains[k].name);
  }
  r.fail(node, "no domain '" + name + "'" + did_you_mean(name, names));
}

Controller controller(const Reader& r, const YAML::Node& node, const Model& model) {
  Controller c;
  const std::string type = node.IsScalar() ? node.Scalar() : (node.IsMap() && node["type"] ? r.text(node["type"], "controller type") : "");
  if (node.IsMap()) r.expect_map(node, "the controller", kControllerKeys);
  if (type == "passive") return c;
  if (type != "pd") {
    r.fail(node, "unknown controller '" + type + "'" + did_you_mean(type, {"passive", "pd"}) + "; the controllers are passive and pd");
  }
  if (!node.IsMap() || !node["kp"] || !node["kd"]) r.fail(node, "a pd controller needs kp and kd (one per input)");
  c.kind = Controller::Kind::kPd;
  c.kp = numbers(r, node["kp"], "kp", model.nu);
  c.kd = numbers(r, node["kd"], "kd", model.nu);
  c.reference = node["reference"] ? numbers(r, node["reference"], "reference", model.nu) : Eigen::VectorXd::Zero(model.nu);
  return c;
}

}  // namespace

HybridFile read_hybrid_yaml(const std::string& path, const ParameterValues& overrides) {
  const std::string text = read_text_file(path, "hybrid system file");
  const YAML::Node root = load_yaml(text, path);
  HybridFile out;
  out.file = path;
  try {
    const Reader r(path, root);
    if (!root.IsDefined() || root.IsNull()) throw InputError({path, 1}, "the hybrid system file is empty");
    r.expect_map(root, "the hybrid system", kTopKeys);
    if (!root["model"]) r.fail(root, "the hybrid system needs 'model: FILE' (a model file, relative to this one)");
    const std::filesystem::path model_path = std::filesystem::path(path).parent_path() / r.text(root["model"], "model file");
    out.model_file = model_path.lexically_normal().string();
    ParameterValues values = overrides;
    if (root["parameters"]) {
      const YAML::Node p = root["parameters"];
      if (!p.IsMap()) r.fail(p, "'parameters' must map model parameters to values");
      for (const auto& item : p) {
        const std::string name = r.text(item.first, "parameter name");
        if (overrides.count(name) == 0) values[name] = number(r, item.second, "parameter '" + name + "'");
      }
    }
    HybridSystem& s = out.system;
    try {
      s.model = load_model(out.model_file, values);
    } catch (const InputError& e) {
      if (e.where().file == "--set") r.fail(root["parameters"] ? root["parameters"] : root["model"], e.message());
      throw;
    }
    const Model& model = s.model;

    s.ground = Ground::level(model);
    if (root["ground"]) {
      const YAML::Node g = root["ground"];
      r.expect_map(g, "the ground", kGroundKeys);
      const double slope = g["slope"] ? number(r, g["slope"], "ground slope") : 0.0;
      s.ground = Ground::sloped(model, slope);
      if (g["height"]) s.ground.point = number(r, g["height"], "ground height") * ground_normal(model);
    }

    if (!root["domains"] || !root["domains"].IsSequence() || root["domains"].size() == 0) {
      r.fail(root["domains"] ? root["domains"] : root, "the hybrid system needs a list of 'domains'");
    }
    for (const auto& node : root["domains"]) {
      r.expect_map(node, "a domain", kDomainKeys);
      Domain d;
      if (!node["name"]) r.fail(node, "a domain needs a 'name'");
      d.name = r.text(node["name"], "domain name");
      for (const Domain& other : s.domains) {
        if (other.name == d.name) r.fail(node["name"], "domain '" + d.name + "' is defined twice");
      }
      if (node["contacts"]) d.contacts = contacts(r, node["contacts"], model, "domain '" + d.name + "' contacts");
      if (node["controller"]) d.controller = controller(r, node["controller"], model);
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
        if (!g["contact"]) r.fail(g, "the guard needs 'contact': the point whose arrival at the ground ends the domain");
        const ContactSet guard = contacts(r, g["contact"], model, "guard contact");
        if (guard.size() != 1) r.fail(g["contact"], "the guard names one contact");
        for (int c = 0; c < model.ncontact; ++c) {
          if (guard.contains(c)) t.guard_contact = c;
        }
        if (g["after"]) t.ignore_before = number(r, g["after"], "guard 'after'");
        if (g["min_step"]) t.min_step = number(r, g["min_step"], "guard 'min_step'");
        t.arriving = guard;
        if (node["reset"]) {
          const YAML::Node reset = node["reset"];
          r.expect_map(reset, "the reset", kResetKeys);
          if (reset["impact"]) t.arriving = contacts(r, reset["impact"], model, "reset impact");
          if (reset["release"]) t.releasing = contacts(r, reset["release"], model, "reset release");
          if (reset["relabel"]) t.relabel = reset["relabel"].as<bool>();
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
    if (root["integrator"]) {
      const YAML::Node i = root["integrator"];
      r.expect_map(i, "the integrator", kIntegratorKeys);
      if (i["rtol"]) out.options.integrator.rtol = number(r, i["rtol"], "rtol");
      if (i["atol"]) out.options.integrator.atol = number(r, i["atol"], "atol");
      if (i["max_step"]) out.options.integrator.max_step = number(r, i["max_step"], "max_step");
      if (i["method"]) {
        const std::string m = r.text(i["method"], "integrator method");
        if (m == "adams") out.options.integrator.method = IntegratorOptions::Method::kAdams;
        else if (m == "bdf") out.options.integrator.method = IntegratorOptions::Method::kBdf;
        else r.fail(i["method"], "unknown integrator method '" + m + "'; the methods are adams and bdf");
      }
      if (!(out.options.integrator.rtol > 0) || !(out.options.integrator.atol > 0)) r.fail(i, "tolerances must be positive");
    }
    if (root["simulate"]) {
      const YAML::Node sim = root["simulate"];
      r.expect_map(sim, "the simulation settings", kSimulateKeys);
      if (sim["tf"]) out.options.t_final = number(r, sim["tf"], "tf");
      if (sim["steps"]) out.options.max_events = static_cast<int>(number(r, sim["steps"], "steps"));
      if (sim["dt"]) out.options.sample_dt = number(r, sim["dt"], "dt");
    }
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line >= 0 ? e.mark.line + 1 : 0}, e.msg);
  }
  return out;
}

}  // namespace eom
