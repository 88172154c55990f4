// ModelDescription -> Model: tree order, coordinates, B, and physical checks.
#include "eom/io/model_description.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "eom/core/check.hpp"
#include "eom/model/inertia_check.hpp"
#include "eom/io/detail/floating_base.hpp"

namespace eom {
namespace {

std::string fmt_g(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// The tree of a file: links parents first (depth-first from the world,
// children in file order), and each link's parent as a file index (-1: world).
struct Tree {
  std::vector<int> order;
  std::vector<int> parent;
};

Tree read_tree(const ModelDescription& spec) {
  const int n = static_cast<int>(spec.links.size());
  std::map<std::string, int> index;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    const LinkDescription& link = spec.links[i];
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
    const LinkDescription& link = spec.links[i];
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

Model build_model(const ModelDescription& spec, std::vector<std::string>* warnings) {
  Model model;
  model.name = spec.name;
  model.gravity = spec.gravity;
  if (!model.gravity.allFinite()) throw InputError(spec.gravity_where, "gravity is not finite");

  // planar (x-y) models: joints rotate about z and slide in the plane, frames
  // turn about z only, gravity lies in the plane
  bool planar = std::abs(spec.gravity.z()) == 0;
  std::string planar_problem = planar ? "" : "gravity has a z component";
  for (const LinkDescription& link : spec.links) {
    if (!planar) break;
    const Mat3<double>& R = link.placement.R;
    const bool turns_about_z = R(2, 2) == 1 && R(0, 2) == 0 && R(1, 2) == 0 && link.placement.p.z() == 0;
    const bool axis_ok = link.joint_type == JointType::kFixed ||
                         (link.joint_type == JointType::kRevolute && link.axis.x() == 0 && link.axis.y() == 0) ||
                         (link.joint_type == JointType::kPrismatic && link.axis.z() == 0);
    if (!turns_about_z || !axis_ok || link.com.z() != 0) {
      planar = false;
      planar_problem = "the joint or centre of mass of link '" + link.name + "'";
    }
  }

  // topology, parents first
  const Tree tree = read_tree(spec);
  const std::vector<int>& order = tree.order;
  std::vector<int> position(order.size());  // file index -> tree index
  for (std::size_t t = 0; t < order.size(); ++t) position[order[t]] = static_cast<int>(t);
  model.nlink = static_cast<int>(order.size());
  std::vector<std::string> tree_coordinates;
  for (int file_index : order) {
    const LinkDescription& link = spec.links[file_index];
    const std::string what = "link '" + link.name + "'";
    model.link_name.push_back(link.name);
    const int parent = tree.parent[file_index];
    model.link_parent.push_back(parent < 0 ? -1 : position[parent]);
    model.joint_type.push_back(link.joint_type);
    if (!link.coordinate.empty() && link.joint_type != JointType::kFree) tree_coordinates.push_back(link.coordinate);

    // joint placement and axis
    model.joint_placement.push_back(link.placement);
    if (!link.placement.R.allFinite() || !link.placement.p.allFinite()) {
      throw InputError(link.joint_where, what + ": the joint origin is not finite");
    }
    model.joint_name.push_back(link.joint_name.empty() ? (link.coordinate.empty() ? link.name : link.coordinate) : link.joint_name);
    Vec3<double> axis = link.axis;
    if (link.joint_type == JointType::kRevolute || link.joint_type == JointType::kPrismatic) {
      if (!axis.allFinite()) throw InputError(link.joint_where, what + ": the joint axis is not finite");
      if (axis.norm() < 1e-12) throw InputError(link.joint_where, what + ": the joint axis is zero");
      axis.normalize();
    }
    model.joint_axis.push_back(axis);

    // inertial parameters
    double mass = 0;
    Vec3<double> com = Vec3<double>::Zero();
    Mat3<double> inertia = Mat3<double>::Zero();
    if (link.has_mass) {
      mass = link.mass;
      if (!std::isfinite(mass) || mass < 0 || !(mass > 0 || spec.degenerate_inertia_is_warning)) {
        throw InputError(link.mass_where, what + ": mass must be positive, got " + fmt_g(mass) +
                                               " kg (leave out 'mass' for a massless frame)");
      }
      com = link.com;
      inertia = link.inertia;
      if (link.izz_only) {
        if (!planar) {
          throw InputError(link.inertia_where, what + ": only izz is given, which is enough for a planar model; this one moves out of "
                                                   "the x-y plane (" + planar_problem + "), so give ixx and iyy too");
        }
        inertia(0, 0) = inertia(1, 1) = inertia(2, 2);  // physical, and no planar motion sees them
      }
      // each value is finite; the spatial inertia about the joint (m c c^T) must be too
      if (!std::isfinite(mass * (1 + com.squaredNorm())) || !std::isfinite(inertia.sum() + mass * com.squaredNorm())) {
        throw InputError(link.mass_where, what + ": mass and centre of mass overflow double precision (m |c|^2 = " +
                                              fmt_g(mass * com.squaredNorm()) + ")");
      }
      // a point mass (textbook walkers): mass without rotational inertia
      const bool point_mass = mass > 0 && inertia.isZero(0) && !spec.degenerate_inertia_is_warning;
      const std::string problem = point_mass ? std::string() : inertia_problem(inertia);
      if (!problem.empty()) {
        if (!spec.degenerate_inertia_is_warning || !inertia_is_degenerate_only(inertia)) {
          throw InputError(link.inertia_where, what + ": " + problem);
        }
        // an all-zero tensor is a point mass, which --strict accepts too: say so rather than promise a refusal
        const char* outcome = inertia.isZero(0) ? "; taken as a point mass" : "; accepted as published (--strict refuses it)";
        if (warnings) warnings->push_back(link.inertia_where.str() + ": warning: " + what + ": " + problem + outcome);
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
    const LinkDescription& link = spec.links[order[t]];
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
    const LinkDescription& link = spec.links[order[t]];
    if (link.joint_type != JointType::kRevolute && link.joint_type != JointType::kPrismatic) continue;
    model.position_lower[model.joint_q_index[t]] = link.lower;
    model.position_upper[model.joint_q_index[t]] = link.upper;
    model.velocity_limit[model.joint_v_index[t]] = link.velocity_limit;
    model.effort_limit[model.joint_v_index[t]] = link.effort_limit;
  }

  // B = (d q_act / d q)^T: each input's coefficients, one column per input
  model.nu = static_cast<int>(spec.inputs.size());
  model.input_matrix = MatX<double>::Zero(model.nv, model.nu);
  std::map<std::string, int> coordinate_column;
  for (std::size_t c = 0; c < coordinates.size(); ++c) coordinate_column[coordinates[c]] = 6 * nfree + static_cast<int>(c);
  for (int j = 0; j < model.nu; ++j) {
    const InputDescription& input = spec.inputs[j];
    model.input_name.push_back(input.name);
    for (const auto& [name, coefficient] : input.coefficients) {
      const auto column = coordinate_column.find(name);
      if (column == coordinate_column.end()) {
        throw InputError(input.where, "input '" + input.name + "' acts on '" + name + "', which is no coordinate" +
                                          did_you_mean(name, coordinates));
      }
      if (!std::isfinite(coefficient)) throw InputError(input.where, "input '" + input.name + "' has a coefficient that is not finite");
      model.input_matrix(column->second, j) = coefficient;
    }
  }

  // contacts and the relabel map, each error at its line
  for (const ContactDescription& c : spec.contacts) {
    try {
      add_contact(model, c.name, c.link, c.point, c.type);
    } catch (const ArgumentError& e) {
      throw InputError(c.where, e.what());
    }
  }
  if (!spec.relabel.empty()) {
    std::vector<RelabelEntry> entries;
    for (const RelabelDescription& r : spec.relabel) entries.push_back(r.entry);
    try {
      set_relabel(model, entries);
    } catch (const ArgumentError& e) {
      // the entry the message is about, else the first
      SourceLocation where = spec.relabel.front().where;
      for (const RelabelDescription& r : spec.relabel) {
        if (std::string(e.what()).find("'" + r.entry.coordinate + "'") != std::string::npos) {
          where = r.where;
          break;
        }
      }
      throw InputError(where, e.what());
    }
  }
  return model;
}

void add_floating_base(ModelDescription& description, const std::string& prefix) {
  detail::add_floating_base(description, prefix);
}

}  // namespace eom
