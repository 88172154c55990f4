// YAML model reader: yaml-cpp parses, this file maps nodes to a ModelSpec and
// turns every problem into one "file:line: ..." message.
#include "eom/io/yaml.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "eom/io/expression.hpp"
#include "yaml_reader.hpp"

namespace eom {
namespace {

const std::vector<std::string> kTopKeys = {"name",        "gravity",  "parameters",
                                           "coordinates", "actuated", "links"};
const std::vector<std::string> kLinkKeys = {"name", "parent", "joint", "mass", "com", "inertia"};
const std::vector<std::string> kJointKeys = {"type", "axis", "origin", "coordinate"};
const std::vector<std::string> kOriginKeys = {"xyz", "rpy"};
const std::vector<std::string> kInertiaKeys = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};

LinkSpec read_link(const Reader& r, const YAML::Node& node, const SymbolTable& params) {
  r.expect_map(node, "a link", kLinkKeys);
  LinkSpec link;
  link.where = r.at(node);
  if (!node["name"]) r.fail(node, "link has no 'name'");
  link.name = r.text(node["name"], "link name");
  const std::string what = "link '" + link.name + "'";
  if (!node["parent"]) r.fail(node, what + " has no 'parent' (write 'parent: world' for the root)");
  link.parent = r.text(node["parent"], what + " parent");
  link.parent_where = r.at(node["parent"]);
  if (!node["joint"]) r.fail(node, what + " has no 'joint' (use 'joint: {type: fixed}' to weld it)");

  // joint
  const YAML::Node joint = node["joint"];
  r.expect_map(joint, "the joint of " + what, kJointKeys);
  link.joint_where = r.at(joint);
  if (!joint["type"]) r.fail(joint, "the joint of " + what + " has no 'type'");
  const std::string type = r.text(joint["type"], "joint type");
  const auto parsed = joint_type_from_name(type);
  if (!parsed) {
    r.fail(joint["type"], "unknown joint type '" + type + "'" +
                              did_you_mean(type, {"revolute", "prismatic", "fixed"}) +
                              "; the types are revolute, prismatic and fixed");
  }
  link.joint_type = *parsed;
  if (joint["axis"]) {
    if (link.joint_type == JointType::kFixed) r.fail(joint["axis"], "a fixed joint has no axis");
    link.axis = r.vector3(joint["axis"], what + " joint axis", params);
  } else if (link.joint_type != JointType::kFixed) {
    r.fail(joint, "the " + type + " joint of " + what + " has no 'axis'");
  }
  if (joint["coordinate"]) {
    if (link.joint_type == JointType::kFixed) {
      r.fail(joint["coordinate"], "a fixed joint has no coordinate");
    }
    link.coordinate = r.text(joint["coordinate"], "coordinate name");
  } else if (link.joint_type != JointType::kFixed) {
    link.coordinate = link.name;
  }
  if (joint["origin"]) {
    const YAML::Node origin = joint["origin"];
    r.expect_map(origin, "the joint origin of " + what, kOriginKeys);
    if (origin["xyz"]) link.origin_xyz = r.vector3(origin["xyz"], what + " origin xyz", params);
    if (origin["rpy"]) link.origin_rpy = r.vector3(origin["rpy"], what + " origin rpy", params);
  }

  // inertial parameters
  if (node["mass"]) {
    link.has_mass = true;
    link.mass = r.expression(node["mass"], what + " mass", params);
    link.mass_where = r.at(node["mass"]);
    if (node["com"]) link.com = r.vector3(node["com"], what + " com", params);
    if (!node["inertia"]) r.fail(node["mass"], what + " has a mass but no 'inertia'");
    const YAML::Node inertia = node["inertia"];
    r.expect_map(inertia, "the inertia of " + what, kInertiaKeys);
    link.inertia_where = r.at(inertia);
    for (std::size_t k = 0; k < kInertiaKeys.size(); ++k) {
      if (inertia[kInertiaKeys[k]]) {
        link.inertia[k] =
            r.expression(inertia[kInertiaKeys[k]], what + " " + kInertiaKeys[k], params);
      }
    }
  } else if (node["com"] || node["inertia"]) {
    r.fail(node["com"] ? node["com"] : node["inertia"],
           what + " has a com or inertia but no 'mass'");
  }
  return link;
}

ModelSpec read(const YAML::Node& root, const std::string& file) {
  const Reader r(file);
  ModelSpec spec;
  spec.file = file;
  if (!root.IsDefined() || root.IsNull()) throw InputError({file, 1}, "the model file is empty");
  r.expect_map(root, "the model", kTopKeys);
  if (root["name"]) spec.name = r.text(root["name"], "model name");

  // parameters, each may use the ones before it
  SymbolTable params;
  read_parameters(r, root["parameters"], params, spec.parameters);

  if (root["gravity"]) {
    spec.gravity = r.vector3(root["gravity"], "gravity", params);
    spec.gravity_where = r.at(root["gravity"]);
  }

  if (!root["links"] || !root["links"].IsSequence() || root["links"].size() == 0) {
    r.fail(root["links"] ? root["links"] : root, "the model needs a list of 'links'");
  }
  for (const auto& node : root["links"]) spec.links.push_back(read_link(r, node, params));

  // coordinates: every joint's coordinate becomes a symbol for `actuated`
  SymbolTable coordinates;
  for (const LinkSpec& link : spec.links) {
    if (link.coordinate.empty()) continue;
    if (params.count(link.coordinate) != 0) {
      throw InputError(link.joint_where, "coordinate '" + link.coordinate +
                                             "' has the name of a parameter");
    }
    const auto [it, fresh] = spec.coordinate_symbols.emplace(link.coordinate, GiNaC::symbol(link.coordinate));
    if (!fresh) {
      throw InputError(link.joint_where,
                       "coordinate '" + link.coordinate + "' belongs to two joints");
    }
    coordinates[link.coordinate] = it->second;
  }
  if (root["coordinates"]) {
    const YAML::Node node = root["coordinates"];
    spec.coordinates_where = r.at(node);
    if (!node.IsSequence()) r.fail(node, "'coordinates' must be a list of names, like [x, y, q1]");
    for (const auto& c : node) spec.coordinates.push_back(r.text(c, "coordinate name"));
  }
  if (root["actuated"]) {
    const YAML::Node node = root["actuated"];
    if (!node.IsSequence()) r.fail(node, "'actuated' must be a list, like [q1, q2]");
    SymbolTable symbols = params;
    symbols.insert(coordinates.begin(), coordinates.end());
    for (const auto& a : node) {
      InputSpec input;
      input.name = r.text(a, "actuated coordinate");
      input.value = r.expression(a, "actuated coordinate", symbols);
      input.where = r.at(a);
      spec.inputs.push_back(input);
    }
  }
  return spec;
}

}  // namespace

ModelSpec read_model_yaml_string(const std::string& text, const std::string& file) {
  const YAML::Node root = load_yaml(text, file);
  try {
    return read(root, file);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0}, e.msg);
  }
}

ModelSpec read_model_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0}, "cannot open the model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return read_model_yaml_string(buffer.str(), path);
}

}  // namespace eom
