// YAML model reader: yaml-cpp parses, this file maps nodes to a ModelSpec and
// turns every problem into one "file:line: ..." message.
#include "eom/files/yaml.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "eom/symbolic/expression.hpp"
#include "eom/io/text_file.hpp"
#include "yaml_reader.hpp"

namespace eom {
namespace {

const std::vector<std::string> kTopKeys = {"name",        "gravity",  "parameters",
                                           "coordinates", "actuated", "links", "dh", "symbolic",
                                           "contacts", "relabel"};
const std::vector<std::string> kContactFileKeys = {"contacts", "relabel"};
const std::vector<std::string> kContactKeys = {"name", "link", "point", "type"};
const std::vector<std::string> kDhKeys = {"convention", "rows"};
const std::vector<std::string> kDhRowKeys = {"name", "joint", "coordinate", "mass", "com", "inertia"};
const std::vector<std::string> kLinkKeys = {"name", "parent", "joint", "mass", "com", "inertia"};
const std::vector<std::string> kJointKeys = {"type", "axis", "origin", "coordinate", "limits"};
const std::vector<std::string> kLimitKeys = {"lower", "upper", "velocity", "effort"};
const std::vector<std::string> kOriginKeys = {"xyz", "rpy"};
const std::vector<std::string> kInertiaKeys = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};

void read_inertial(const Reader& r, const YAML::Node& node, const std::string& what,
                   const SymbolTable& params, LinkSpec& link);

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
                              did_you_mean(type, {"revolute", "prismatic", "fixed", "free"}) +
                              "; the types are revolute, prismatic, fixed and free");
  }
  link.joint_type = *parsed;
  const bool has_axis = link.joint_type == JointType::kRevolute || link.joint_type == JointType::kPrismatic;
  if (joint["axis"]) {
    if (!has_axis) r.fail(joint["axis"], "a " + type + " joint has no axis");
    link.axis = r.vector3(joint["axis"], what + " joint axis", params);
  } else if (has_axis) {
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
  if (joint["limits"]) {
    // as URDF's <limit>: numbers (pi, units and arithmetic allowed; no parameters)
    const YAML::Node limits = joint["limits"];
    if (!has_axis) r.fail(limits, "a " + type + " joint has no limits (revolute and prismatic joints have)");
    r.expect_map(limits, "the joint limits of " + what, kLimitKeys);
    const auto value = [&](const char* key) {
      const YAML::Node n = limits[key];
      double v = 0;
      try {
        v = expression_value(r.expression(n, std::string("joint limit '") + key + "'", {}));
      } catch (const ExpressionError& e) {
        r.fail(n, std::string("joint limit '") + key + "' of " + what + ": " + e.what() + " (limits are numbers, like 90deg)");
      }
      if (!std::isfinite(v)) r.fail(n, std::string("joint limit '") + key + "' of " + what + " is not finite");
      return v;
    };
    if (limits["lower"]) link.lower = value("lower");
    if (limits["upper"]) link.upper = value("upper");
    if (!(link.lower < link.upper)) r.fail(limits, fmt::format("the joint limits of {}: lower {:.6g} is not below upper {:.6g}", what, link.lower, link.upper));
    if (limits["velocity"]) link.velocity_limit = value("velocity");
    if (limits["effort"]) link.effort_limit = value("effort");
    if (!(link.velocity_limit > 0) || !(link.effort_limit > 0)) r.fail(limits, "the velocity and effort limits of " + what + " must be positive");
  }
  if (joint["origin"]) {
    const YAML::Node origin = joint["origin"];
    r.expect_map(origin, "the joint origin of " + what, kOriginKeys);
    if (origin["xyz"]) link.origin_xyz = r.vector3(origin["xyz"], what + " origin xyz", params);
    if (origin["rpy"]) link.origin_rpy = r.vector3(origin["rpy"], what + " origin rpy", params);
  }

  read_inertial(r, node, what, params, link);
  return link;
}

// mass, com and inertia of a link (or a DH row), in its frame
void read_inertial(const Reader& r, const YAML::Node& node, const std::string& what,
                   const SymbolTable& params, LinkSpec& link) {
  if (node["mass"]) {
    link.has_mass = true;
    link.mass = r.expression(node["mass"], what + " mass", params);
    link.mass_where = r.at(node["mass"]);
    if (node["com"]) link.com = r.vector3(node["com"], what + " com", params);
    link.inertia_where = link.mass_where;
    if (!node["inertia"]) return;  // a point mass: zero rotational inertia
    const YAML::Node inertia = node["inertia"];
    r.expect_map(inertia, "the inertia of " + what, kInertiaKeys);
    link.inertia_where = r.at(inertia);
    // izz alone is all a planar (x-y) model needs; build_model checks that it is one
    link.izz_only = inertia["izz"] && inertia.size() == 1;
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
}

// A Denavit-Hartenberg table as links. Every joint moves along or about its
// frame's z axis. Modified (Craig): joint i sits in frame {i-1} at
// Rx(alpha) Tx(a) Rz(theta) Tz(d) and its link frame is {i}. Standard (Spong):
// {i} = {i-1} Rz(theta) Tz(d) Tx(a) Rx(alpha): the joint moves a massless frame
// at {i-1}, and the body, in frame {i}, hangs from it by a fixed joint.
void read_dh(const Reader& r, const YAML::Node& dh, const SymbolTable& params, ModelSpec& spec) {
  r.expect_map(dh, "the DH table", kDhKeys);
  const std::string convention = dh["convention"] ? r.text(dh["convention"], "DH convention") : "";
  if (convention != "standard" && convention != "modified") {
    r.fail(dh["convention"] ? dh["convention"] : dh,
           "the DH convention must be 'standard' (Spong: columns type, a, alpha, d, theta) or "
           "'modified' (Craig: columns type, alpha, a, d, theta)");
  }
  const bool modified = convention == "modified";
  if (!dh["rows"] || !dh["rows"].IsSequence() || dh["rows"].size() == 0) {
    r.fail(dh["rows"] ? dh["rows"] : dh, "the DH table needs a list of 'rows'");
  }
  std::string parent = "world";
  int index = 0;
  for (const auto& row : dh["rows"]) {
    ++index;
    r.expect_map(row, "a DH row", kDhRowKeys);
    const std::string name = row["name"] ? r.text(row["name"], "DH row name") : "link" + std::to_string(index);
    const std::string what = "DH row '" + name + "'";
    if (!row["joint"]) r.fail(row, what + " has no 'joint' [type, " + (modified ? "alpha, a, d, theta]" : "a, alpha, d, theta]"));
    const YAML::Node j = row["joint"];
    if (!j.IsSequence() || j.size() != 5) {
      r.fail(j, what + ": 'joint' needs 5 columns [type, " + std::string(modified ? "alpha, a, d, theta" : "a, alpha, d, theta") +
                    "], got " + std::to_string(j.IsSequence() ? j.size() : 1));
    }
    const std::string type = r.text(j[0], "DH joint type");
    if (type != "revolute" && type != "prismatic") {
      r.fail(j[0], "unknown DH joint type '" + type + "'" + did_you_mean(type, {"revolute", "prismatic"}) +
                       "; a DH row is revolute or prismatic");
    }
    const GiNaC::ex a = r.expression(j[modified ? 2 : 1], what + " a", params);
    const GiNaC::ex alpha = r.expression(j[modified ? 1 : 2], what + " alpha", params);
    const GiNaC::ex d = r.expression(j[3], what + " d", params);
    const GiNaC::ex theta = r.expression(j[4], what + " theta", params);

    LinkSpec joint_link;
    joint_link.name = modified ? name : name + "_joint";
    joint_link.where = r.at(row);
    joint_link.parent = parent;
    joint_link.parent_where = r.at(row);
    joint_link.joint_type = type == "revolute" ? JointType::kRevolute : JointType::kPrismatic;
    joint_link.joint_where = r.at(j);
    joint_link.coordinate = row["coordinate"] ? r.text(row["coordinate"], "coordinate name") : (type == "revolute" ? "theta" : "d") + std::to_string(index);
    joint_link.axis = {0, 0, 1};
    if (modified) {
      // Rx(alpha) Tx(a), then the joint's constant part Rz(theta) Tz(d), which commutes with its motion
      joint_link.origin_xyz = {a, -d * GiNaC::sin(alpha), d * GiNaC::cos(alpha)};
      const GiNaC::ex ca = GiNaC::cos(alpha), sa = GiNaC::sin(alpha), ct = GiNaC::cos(theta), st = GiNaC::sin(theta);
      joint_link.origin_rotation = std::array<GiNaC::ex, 9>{ct, -st, 0, ca * st, ca * ct, -sa, sa * st, sa * ct, ca};
      read_inertial(r, row, what, params, joint_link);
      spec.links.push_back(joint_link);
      parent = name;
    } else {
      spec.links.push_back(joint_link);  // at frame {i-1}: the previous body's frame
      // the body in frame {i}: Rz(theta) Tz(d) Tx(a) Rx(alpha) after the joint's motion
      LinkSpec body;
      body.name = name;
      body.where = r.at(row);
      body.parent = joint_link.name;
      body.parent_where = r.at(row);
      body.joint_type = JointType::kFixed;
      body.joint_where = r.at(j);
      const GiNaC::ex offset = type == "revolute" ? theta : GiNaC::ex(0);
      const GiNaC::ex lift = type == "prismatic" ? d : GiNaC::ex(0);
      // revolute: theta is the offset of q, d fixed; prismatic: d is the offset, theta fixed
      const GiNaC::ex th = type == "revolute" ? offset : theta;
      const GiNaC::ex dz = type == "revolute" ? d : lift;
      body.origin_xyz = {a * GiNaC::cos(th), a * GiNaC::sin(th), dz};
      body.origin_rpy = {alpha, 0, th};
      read_inertial(r, row, what, params, body);
      spec.links.push_back(body);
      parent = name;
    }
  }
}


ModelSpec read(const YAML::Node& root, const std::string& file) {
  const Reader r(file, root);
  ModelSpec spec;
  spec.file = file;
  if (!root.IsDefined() || root.IsNull()) throw InputError({file, 1}, "the model file is empty");
  if (root.IsMap() && !root["links"] && !root["dh"]) {
    for (const char* key : {"kinetic_energy", "potential_energy"}) {
      if (root[key]) {
        r.fail(root[key], std::string("'") + key + "': this is an energy file; eom eval, derive, lagrange and transform read it (it needs "
                          "kinetic_energy:), this command needs a model file with links (docs/model-format.md)");
      }
    }
  }
  r.expect_map(root, "the model", kTopKeys);
  if (root["name"]) spec.name = r.text(root["name"], "model name");

  // parameters, each may use the ones before it
  SymbolTable params;
  read_parameters(r, root["parameters"], params, spec.parameters);
  if (root["symbolic"]) {  // parameters kept as symbols by default in closed forms
    const YAML::Node node = root["symbolic"];
    if (node.IsScalar() && node.Scalar() == "all") {
      spec.symbolic_all = true;
    } else if (node.IsSequence()) {
      for (const auto& n : node) {
        const std::string name = r.text(n, "symbolic parameter");
        if (params.count(name) == 0) r.fail(n, "'" + name + "' in 'symbolic' is not a parameter");
        spec.symbolic.push_back(name);
      }
    } else {
      r.fail(node, "'symbolic' must be 'all' or a list of parameter names");
    }
  }

  if (root["gravity"]) {
    spec.gravity = r.vector3(root["gravity"], "gravity", params);
    spec.gravity_where = r.at(root["gravity"]);
  }

  if (root["dh"]) {
    if (root["links"]) r.fail(root["links"], "give either 'links' or a 'dh' table, not both");
    read_dh(r, root["dh"], params, spec);
  } else {
    if (!root["links"] || !root["links"].IsSequence() || root["links"].size() == 0) {
      r.fail(root["links"] ? root["links"] : root, "the model needs a list of 'links' (or a 'dh' table)");
    }
    for (const auto& node : root["links"]) spec.links.push_back(read_link(r, node, params));
  }

  // coordinates: every joint's coordinate becomes a symbol for `actuated`
  SymbolTable coordinates;
  for (const LinkSpec& link : spec.links) {
    // a free joint's coordinate is the prefix of its seven (base_x ... base_qw)
    if (link.coordinate.empty() || link.joint_type == JointType::kFree) continue;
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
  if (root["contacts"]) read_contacts(r, root["contacts"], params, spec);
  if (root["relabel"]) read_relabel(r, root["relabel"], params, spec);
  return spec;
}

}  // namespace

// `contacts:` — a list of {name, link, point, type}
void read_contacts(const Reader& r, const YAML::Node& node, const SymbolTable& params, ModelSpec& spec) {
  if (!node.IsSequence()) {
    r.fail(node, "'contacts' must be a list, like [{name: foot, link: leg, point: [0, 0, -0.5], type: point}]");
  }
  for (const auto& item : node) {
    r.expect_map(item, "a contact", kContactKeys);
    ContactSpec c;
    c.where = r.at(item);
    if (!item["name"]) r.fail(item, "contact has no 'name'");
    c.name = r.text(item["name"], "contact name");
    const std::string what = "contact '" + c.name + "'";
    if (!item["link"]) r.fail(item, what + " has no 'link'");
    c.link = r.text(item["link"], what + " link");
    if (item["point"]) c.point = r.vector3(item["point"], what + " point", params);
    if (item["type"]) {
      const std::string type = r.text(item["type"], what + " type");
      if (type == "point") {
        c.type = ContactType::kPoint;
      } else if (type == "planar_point") {
        c.type = ContactType::kPlanarPoint;
      } else {
        r.fail(item["type"], "unknown contact type '" + type + "'" + did_you_mean(type, {"point", "planar_point"}) +
                                 "; the types are point (x, y, z held) and planar_point (x, y held, planar models)");
      }
    }
    spec.contacts.push_back(c);
  }
}

// `relabel:` — new value of each coordinate, an expression of the old ones
void read_relabel(const Reader& r, const YAML::Node& node, const SymbolTable& params, ModelSpec& spec) {
  if (!node.IsMap()) r.fail(node, "'relabel' must map coordinates to their new values, like {q1: q2, q2: q1}");
  SymbolTable symbols = params;
  for (const auto& [name, symbol] : spec.coordinate_symbols) symbols[name] = symbol;
  std::set<std::string> seen;
  for (const auto& item : node) {
    RelabelSpec e;
    e.coordinate = r.text(item.first, "relabelled coordinate");
    e.where = r.at(item.first);
    if (spec.coordinate_symbols.count(e.coordinate) == 0) {
      std::vector<std::string> names;
      for (const auto& [n, s] : spec.coordinate_symbols) names.push_back(n);
      r.fail(item.first, "relabel: '" + e.coordinate + "' is no coordinate" + did_you_mean(e.coordinate, names));
    }
    if (!seen.insert(e.coordinate).second) r.fail(item.first, "relabel: coordinate '" + e.coordinate + "' is given twice");
    e.value = r.expression(item.second, "relabel of '" + e.coordinate + "'", symbols);
    spec.relabel.push_back(e);
  }
}

void read_contacts_yaml(const std::string& path, ModelSpec& spec) {
  const std::string text = read_text_file(path, "contact file");
  const YAML::Node root = load_yaml(text, path);
  try {
    const Reader r(path, root);
    if (!root.IsDefined() || root.IsNull()) throw InputError({path, 1}, "the contact file is empty");
    r.expect_map(root, "the contact file", kContactFileKeys);
    SymbolTable params;
    for (const ParameterSpec& p : spec.parameters) params[p.name] = p.symbol;
    if (root["contacts"]) read_contacts(r, root["contacts"], params, spec);
    if (root["relabel"]) read_relabel(r, root["relabel"], params, spec);
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line >= 0 ? e.mark.line + 1 : 0}, e.msg);
  }
}

ModelSpec read_model_yaml_string(const std::string& text, const std::string& file) {
  const YAML::Node root = load_yaml(text, file);
  try {
    return read(root, file);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0}, e.msg);
  }
}

ModelSpec read_model_yaml(const std::string& path) {
  return read_model_yaml_string(read_text_file(path, "model file"), path);
}

}  // namespace eom
