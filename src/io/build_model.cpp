// ModelSpec -> Model: numbers, tree order, coordinates, B, and physical checks.
#include "eom/io/build_model.hpp"

#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include <Eigen/Eigenvalues>

#include "eom/io/expression.hpp"
#include "eom/io/urdf.hpp"
#include "eom/io/yaml.hpp"
#include "eom/model/inertia_check.hpp"

namespace eom {
namespace {

std::string fmt_g(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// Evaluates the file's expressions once the parameters have numbers.
class Evaluator {
 public:
  Evaluator(const ModelSpec& spec, const ParameterValues& overrides) {
    std::vector<std::string> names;
    for (const ParameterSpec& p : spec.parameters) names.push_back(p.name);
    for (const auto& [name, value] : overrides) {
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw InputError({"--set", 0}, "unknown parameter '" + name + "'" +
                                           did_you_mean(name, names) + " in " + spec.file);
      }
      if (!std::isfinite(value)) {
        throw InputError({"--set", 0}, "parameter '" + name + "' must be finite");
      }
    }
    for (const ParameterSpec& p : spec.parameters) {
      const auto o = overrides.find(p.name);
      const double v = o != overrides.end() ? o->second : value(p.value, p.where, p.name);
      values_.append(p.symbol == GiNaC::numeric(v));
    }
  }

  double value(const GiNaC::ex& e, const SourceLocation& where, const std::string& what) const {
    try {
      return expression_value_at(e, values_);
    } catch (const ExpressionError& error) {
      throw InputError(where, what + ": " + error.what());
    }
  }

  Vec3<double> vector(const Expr3& e, const SourceLocation& where, const std::string& what) const {
    return {value(e[0], where, what), value(e[1], where, what), value(e[2], where, what)};
  }

  const GiNaC::lst& substitutions() const { return values_; }
  double parameter(std::size_t i) const {
    return GiNaC::ex_to<GiNaC::numeric>(values_.op(i).rhs()).to_double();
  }

 private:
  GiNaC::lst values_;  // parameter symbol == number, in file order
};

// The tree of a file: links parents first (depth-first from the world,
// children in file order), and each link's parent as a file index (-1: world).
struct Tree {
  std::vector<int> order;
  std::vector<int> parent;
};

Tree read_tree(const ModelSpec& spec) {
  const int n = static_cast<int>(spec.links.size());
  std::map<std::string, int> index;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = spec.links[i];
    if (link.name == "world") throw InputError(link.where, "'world' is reserved for the fixed frame");
    if (!index.emplace(link.name, i).second) {
      throw InputError(link.where, "link name '" + link.name + "' is used twice (first at line " +
                                       std::to_string(spec.links[index[link.name]].where.line) +
                                       ")");
    }
    names.push_back(link.name);
  }
  names.push_back("world");
  Tree tree;
  tree.parent.assign(n, -1);
  std::vector<std::vector<int>> children(n + 1);  // children[n]: the world's
  for (int i = 0; i < n; ++i) {
    const LinkSpec& link = spec.links[i];
    if (link.parent == link.name) throw InputError(link.parent_where, "link '" + link.name + "' is its own parent");
    if (link.parent == "world") {
      children[n].push_back(i);
    } else if (index.count(link.parent) != 0) {
      tree.parent[i] = index[link.parent];
      children[index[link.parent]].push_back(i);
    } else {
      throw InputError(link.parent_where, "parent '" + link.parent + "' of link '" + link.name +
                                              "' is not a link" + did_you_mean(link.parent, names));
    }
  }
  std::vector<int>& order = tree.order;
  // depth first, children in file order; a stack, not recursion: a chain of
  // 100,000 links must not overflow the call stack
  std::vector<int> stack(children[n].rbegin(), children[n].rend());
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    order.push_back(link);
    stack.insert(stack.end(), children[link].rbegin(), children[link].rend());
  }
  if (static_cast<int>(order.size()) != n) {
    std::vector<bool> reached(n, false);
    for (int i : order) reached[i] = true;
    for (int i = 0; i < n; ++i) {
      if (!reached[i]) {
        throw InputError(spec.links[i].parent_where,
                         "link '" + spec.links[i].name +
                             "' is part of a cycle: following its parents never reaches 'world'");
      }
    }
  }
  return tree;
}

}  // namespace

Model build_model(const ModelSpec& spec, const ParameterValues& overrides, std::vector<std::string>* warnings) {
  const Evaluator eval(spec, overrides);
  Model model;
  model.name = spec.name;
  model.gravity = eval.vector(spec.gravity, spec.gravity_where, "gravity");

  // topology, parents first
  const Tree tree = read_tree(spec);
  const std::vector<int>& order = tree.order;
  std::vector<int> position(order.size());  // file index -> tree index
  for (std::size_t t = 0; t < order.size(); ++t) position[order[t]] = static_cast<int>(t);
  model.nlink = static_cast<int>(order.size());
  std::vector<std::string> tree_coordinates;
  for (int file_index : order) {
    const LinkSpec& link = spec.links[file_index];
    const std::string what = "link '" + link.name + "'";
    model.link_name.push_back(link.name);
    const int parent = tree.parent[file_index];
    model.link_parent.push_back(parent < 0 ? -1 : position[parent]);
    model.joint_type.push_back(link.joint_type);
    if (!link.coordinate.empty() && link.joint_type != JointType::kFree) tree_coordinates.push_back(link.coordinate);

    // joint placement and axis
    const Vec3<double> xyz = eval.vector(link.origin_xyz, link.joint_where, what + " origin xyz");
    const Vec3<double> rpy = eval.vector(link.origin_rpy, link.joint_where, what + " origin rpy");
    Mat3<double> R = rpy_rotation(rpy[0], rpy[1], rpy[2]);
    if (link.origin_rotation) {
      for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = eval.value((*link.origin_rotation)[k], link.joint_where, what + " origin");
    }
    model.joint_placement.push_back({R, xyz});
    Vec3<double> axis = eval.vector(link.axis, link.joint_where, what + " joint axis");
    if (link.joint_type == JointType::kRevolute || link.joint_type == JointType::kPrismatic) {
      if (axis.norm() < 1e-12) throw InputError(link.joint_where, what + ": the joint axis is zero");
      axis.normalize();
    }
    model.joint_axis.push_back(axis);

    // inertial parameters
    double mass = 0;
    Vec3<double> com = Vec3<double>::Zero();
    Mat3<double> inertia = Mat3<double>::Zero();
    if (link.has_mass) {
      mass = eval.value(link.mass, link.mass_where, what + " mass");
      if (mass < 0 || !(mass > 0 || spec.degenerate_inertia_is_warning)) {
        throw InputError(link.mass_where, what + ": mass must be positive, got " + std::to_string(mass) +
                                               " kg (leave out 'mass' for a massless frame)");
      }
      com = eval.vector(link.com, link.mass_where, what + " com");
      double v[6];
      for (int k = 0; k < 6; ++k) v[k] = eval.value(link.inertia[k], link.inertia_where, what + " inertia");
      inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      // each value is finite; the spatial inertia about the joint (m c c^T) must be too
      if (!std::isfinite(mass * (1 + com.squaredNorm())) || !std::isfinite(inertia.sum() + mass * com.squaredNorm())) {
        throw InputError(link.mass_where, what + ": mass and centre of mass overflow double precision (m |c|^2 = " +
                                              fmt_g(mass * com.squaredNorm()) + ")");
      }
      const std::string problem = inertia_problem(inertia);
      if (!problem.empty()) {
        if (!spec.degenerate_inertia_is_warning || !inertia_is_degenerate_only(inertia)) {
          throw InputError(link.inertia_where, what + ": " + problem);
        }
        if (warnings) warnings->push_back(link.inertia_where.str() + ": warning: " + what + ": " + problem + "; accepted as published (--strict refuses it)");
      }
    }
    model.link_mass.push_back(mass);
    model.link_com.push_back(com);
    model.link_inertia.push_back(inertia);
  }
  for (std::size_t i = 0; i < spec.links.size(); ++i) {
    if (spec.links[i].has_mass) model.body_link.push_back(position[i]);
  }

  // coordinates: the file's order, or tree order
  std::vector<std::string> coordinates = spec.coordinates.empty() ? tree_coordinates : spec.coordinates;
  {
    std::set<std::string> listed;
    for (const std::string& c : coordinates) {
      if (!listed.insert(c).second) {
        throw InputError(spec.coordinates_where, "coordinate '" + c + "' is listed twice");
      }
      if (std::find(tree_coordinates.begin(), tree_coordinates.end(), c) == tree_coordinates.end()) {
        throw InputError(spec.coordinates_where, "coordinate '" + c + "' belongs to no joint" +
                                                     did_you_mean(c, tree_coordinates));
      }
    }
    for (const std::string& c : tree_coordinates) {
      if (listed.count(c) == 0) {
        throw InputError(spec.coordinates_where, "coordinate '" + c + "' of a joint is missing from 'coordinates'");
      }
    }
  }
  // free joints first (7 coordinates, 6 velocities each, in tree order), then
  // the one-dof joints in the chosen order
  std::vector<int> free_links;
  for (int t = 0; t < model.nlink; ++t) {
    if (model.joint_type[t] == JointType::kFree) free_links.push_back(t);
  }
  const int nfree = static_cast<int>(free_links.size());
  for (int t : free_links) {
    const std::string& prefix = spec.links[order[t]].coordinate;
    for (const char* s : {"_x", "_y", "_z", "_qx", "_qy", "_qz", "_qw"}) model.coordinate_name.push_back(prefix + s);
    for (const char* s : {"_vx", "_vy", "_vz", "_wx", "_wy", "_wz"}) model.velocity_name.push_back(prefix + s);
  }
  for (const std::string& c : coordinates) {
    if (std::find(model.coordinate_name.begin(), model.coordinate_name.end(), c) != model.coordinate_name.end()) {
      throw InputError(spec.coordinates_where, "coordinate '" + c + "' is also a coordinate of a free joint");
    }
    model.coordinate_name.push_back(c);
    model.velocity_name.push_back(c + "dot");
  }
  model.nq = static_cast<int>(model.coordinate_name.size());
  model.nv = static_cast<int>(model.velocity_name.size());
  for (int t = 0; t < model.nlink; ++t) {
    const LinkSpec& link = spec.links[order[t]];
    if (link.joint_type == JointType::kFree) {
      const int f = static_cast<int>(std::find(free_links.begin(), free_links.end(), t) - free_links.begin());
      model.joint_q_index.push_back(7 * f);
      model.joint_v_index.push_back(6 * f);
    } else if (link.coordinate.empty()) {
      model.joint_q_index.push_back(-1);
      model.joint_v_index.push_back(-1);
    } else {
      const int k = static_cast<int>(std::find(coordinates.begin(), coordinates.end(), link.coordinate) - coordinates.begin());
      model.joint_q_index.push_back(7 * nfree + k);
      model.joint_v_index.push_back(6 * nfree + k);
    }
  }

  // limits, per coordinate and velocity
  const double inf = std::numeric_limits<double>::infinity();
  model.position_lower = VecX<double>::Constant(model.nq, -inf);
  model.position_upper = VecX<double>::Constant(model.nq, inf);
  model.velocity_limit = VecX<double>::Constant(model.nv, inf);
  model.effort_limit = VecX<double>::Constant(model.nv, inf);
  for (int t = 0; t < model.nlink; ++t) {
    const LinkSpec& link = spec.links[order[t]];
    if (link.joint_type != JointType::kRevolute && link.joint_type != JointType::kPrismatic) continue;
    model.position_lower[model.joint_q_index[t]] = link.lower;
    model.position_upper[model.joint_q_index[t]] = link.upper;
    model.velocity_limit[model.joint_v_index[t]] = link.velocity_limit;
    model.effort_limit[model.joint_v_index[t]] = link.effort_limit;
  }

  // B = (d q_act / d q)^T, constant because each input is affine in q. Each
  // input is differentiated only by the coordinates it contains (one walk of
  // its expression), so building B is linear in the number of inputs.
  model.nu = static_cast<int>(spec.inputs.size());
  model.input_matrix = MatX<double>::Zero(model.nv, model.nu);
  std::map<std::string, int> coordinate_column;
  for (std::size_t c = 0; c < coordinates.size(); ++c) coordinate_column[coordinates[c]] = 6 * nfree + static_cast<int>(c);
  const auto coordinates_in = [&](const GiNaC::ex& e) {
    std::map<int, GiNaC::symbol> found;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
      const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(*it);
      const auto named = spec.coordinate_symbols.find(s.get_name());
      const auto column = coordinate_column.find(s.get_name());
      if (named != spec.coordinate_symbols.end() && named->second == s && column != coordinate_column.end()) {
        found.emplace(column->second, s);
      }
    }
    return found;
  };
  for (int j = 0; j < model.nu; ++j) {
    const InputSpec& input = spec.inputs[j];
    model.input_name.push_back(input.name);
    for (const auto& [k, qk] : coordinates_in(input.value)) {
      const GiNaC::ex derivative = input.value.diff(qk);
      if (!coordinates_in(derivative).empty()) {
        throw InputError(input.where, "actuated coordinate '" + input.name +
                                          "' is not affine in the coordinates, so B would "
                                          "depend on q; eom needs a constant B");
      }
      model.input_matrix(k, j) = eval.value(derivative, input.where, "actuated coordinate '" + input.name + "'");
    }
  }
  return model;
}

void add_floating_base(ModelSpec& spec, const std::string& prefix) {
  std::vector<LinkSpec*> roots;
  for (LinkSpec& link : spec.links) {
    if (link.parent == "world") roots.push_back(&link);
  }
  if (roots.size() != 1) {
    std::string names;
    for (const LinkSpec* r : roots) names += (names.empty() ? "" : ", ") + r->name;
    throw InputError({spec.file, 0}, "a floating base needs exactly one link attached to the world; this model has " +
                                         std::to_string(roots.size()) + (names.empty() ? "" : " (" + names + ")"));
  }
  LinkSpec& root = *roots.front();
  if (root.joint_type != JointType::kFixed) {
    throw InputError(root.joint_where, "link '" + root.name + "' hangs from the world by a " +
                                           std::string(joint_type_name(root.joint_type)) +
                                           " joint; a floating base replaces a fixed one");
  }
  for (const LinkSpec& link : spec.links) {
    if (!link.coordinate.empty() && link.coordinate.rfind(prefix + "_", 0) == 0) {
      throw InputError(link.joint_where, "coordinate '" + link.coordinate + "' clashes with the floating base's '" +
                                             prefix + "_...' coordinates");
    }
  }
  root.joint_type = JointType::kFree;
  root.coordinate = prefix;
}

std::vector<double> parameter_values(const ModelSpec& spec, const ParameterValues& overrides) {
  const Evaluator eval(spec, overrides);
  std::vector<double> out;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) out.push_back(eval.parameter(i));
  return out;
}

ModelSpec read_model_spec(const std::string& path, std::vector<std::string>* warnings) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw InputError({path, 0}, "is a directory, not a model file");
  }
  const auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".yaml") || ends_with(".yml")) return read_model_yaml(path);
  if (ends_with(".urdf")) return read_model_urdf(path, warnings);
  throw InputError({path, 0}, "unknown model file type (expected .yaml, .yml or .urdf)");
}

Model load_model(const std::string& path, const ParameterValues& overrides) {
  return build_model(read_model_spec(path), overrides);
}

}  // namespace eom
