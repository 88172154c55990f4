#include "eom/model/add_contact.hpp"

#include <Eigen/LU>

#include "eom/core/check.hpp"
#include "eom/core/error.hpp"

namespace eom {

const char* contact_type_name(ContactType type) {
  return type == ContactType::kPoint ? "point" : "planar_point";
}

std::string planar_problem(const Model& model) {
  // Every link turns about the world's z only when every revolute axis, seen
  // in the world at q = 0, is along +-z and every prismatic one lies in the
  // x-y plane: then R_i(q) = R_z(phi_i) R_i(0) by induction down the tree, and
  // every point's z stays what it is at q = 0. The link frames themselves may
  // be turned (a URDF robot moving in its x-z plane, turned onto x-y).
  constexpr double kTolerance = 1e-12;  // of a unit axis: rpy round-off is 1e-16
  std::vector<Mat3<double>> R(static_cast<std::size_t>(model.nlink));
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[static_cast<std::size_t>(i)];
    const Mat3<double>& X = model.joint_placement[static_cast<std::size_t>(i)].R;
    R[static_cast<std::size_t>(i)] = parent < 0 ? X : Mat3<double>(R[static_cast<std::size_t>(parent)] * X);
    const Vec3<double> a = R[static_cast<std::size_t>(i)] * model.joint_axis[static_cast<std::size_t>(i)];
    const std::string what = "the joint of link '" + model.link_name[static_cast<std::size_t>(i)] + "'";
    const JointType type = model.joint_type[static_cast<std::size_t>(i)];
    if (type == JointType::kFree) return what + " is free";
    if (type == JointType::kRevolute && (std::abs(a.x()) > kTolerance || std::abs(a.y()) > kTolerance)) {
      return what + " turns about an axis other than the world's z";
    }
    if (type == JointType::kPrismatic && std::abs(a.z()) > kTolerance) return what + " slides out of the x-y plane";
  }
  return "";
}

void add_contact(Model& model, const std::string& name, const std::string& link, const Vec3<double>& point,
                 ContactType type) {
  if (name.empty()) throw ArgumentError("a contact needs a name");
  if (model.contact_index(name) >= 0) throw ArgumentError("contact '" + name + "' is defined twice");
  if (model.ncontact >= ContactSet::kMaxContacts) {
    throw ArgumentError("contact '" + name + "': a model has at most " + std::to_string(ContactSet::kMaxContacts) + " contacts");
  }
  if (!point.allFinite()) throw ArgumentError("contact '" + name + "': the point is not finite");
  // a link, or a frame that a merged link left behind
  int carrier = model.link_index(link);
  Vec3<double> p = point;
  if (carrier < 0) {
    const int f = model.frame_index(link);
    if (f < 0) {
      std::vector<std::string> names = model.link_name;
      names.insert(names.end(), model.frame_name.begin(), model.frame_name.end());
      throw ArgumentError("contact '" + name + "': no link '" + link + "'" + did_you_mean(link, names));
    }
    carrier = model.frame_link[f];
    if (carrier < 0) throw ArgumentError("contact '" + name + "': '" + link + "' is welded to the world, so it never moves");
    p = model.frame_placement[f].act(point);
  }
  if (type == ContactType::kPlanarPoint) {
    const std::string problem = planar_problem(model);
    if (!problem.empty()) {
      throw ArgumentError("contact '" + name + "' is a planar_point, but the model does not move in the x-y plane (" +
                          problem + "); use type point");
    }
  }
  model.contact_name.push_back(name);
  model.contact_link.push_back(carrier);
  model.contact_point.push_back(p);
  model.contact_type.push_back(type);
  model.contact_row.push_back(model.ncontact_row);
  ++model.ncontact;
  model.ncontact_row += contact_dim(type);
}

void set_relabel(Model& model, const std::vector<RelabelEntry>& entries) {
  RelabelMap map;
  map.A = Eigen::MatrixXd::Identity(model.nq, model.nq);
  map.b = Eigen::VectorXd::Zero(model.nq);
  std::vector<bool> listed(static_cast<std::size_t>(model.nq), false);
  // the coordinates of free joints (quaternions) have no affine relabelling here
  std::vector<bool> free(static_cast<std::size_t>(model.nq), false);
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_type[i] != JointType::kFree) continue;
    for (int k = 0; k < 7; ++k) free[static_cast<std::size_t>(model.joint_q_index[i] + k)] = true;
  }
  const auto index = [&](const std::string& c, const std::string& what) {
    const int k = model.coordinate_index(c);
    if (k < 0) throw ArgumentError("relabel: " + what + " '" + c + "' is no coordinate" + did_you_mean(c, model.coordinate_name));
    if (free[static_cast<std::size_t>(k)]) throw ArgumentError("relabel: '" + c + "' is a coordinate of a free joint; only one-dof joints can be relabelled");
    return k;
  };
  for (const RelabelEntry& e : entries) {
    const int row = index(e.coordinate, "coordinate");
    if (listed[static_cast<std::size_t>(row)]) throw ArgumentError("relabel: coordinate '" + e.coordinate + "' is given twice");
    listed[static_cast<std::size_t>(row)] = true;
    map.A.row(row).setZero();
    for (const auto& [c, value] : e.coefficients) {
      if (!std::isfinite(value)) throw ArgumentError("relabel: the coefficient of '" + c + "' in '" + e.coordinate + "' is not finite");
      map.A(row, index(c, "the entry of '" + e.coordinate + "' names")) += value;
    }
    if (!std::isfinite(e.offset)) throw ArgumentError("relabel: the constant in '" + e.coordinate + "' is not finite");
    map.b[row] = e.offset;
  }
  // a bijection: A invertible; else name the first new coordinate that the
  // ones before it already determine
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(map.A);
  if (lu.rank() < model.nq) {
    for (int r = 1; r <= model.nq; ++r) {
      if (Eigen::FullPivLU<Eigen::MatrixXd>(map.A.topRows(r)).rank() < r) {
        throw ArgumentError("relabel is not a bijection of the coordinates: the new '" + model.coordinate_name[r - 1] +
                            "' is a combination of the new coordinates before it, so two states would map to one");
      }
    }
  }
  // velocities: free joints keep theirs; one-dof coordinates map as q does
  const int nfree_q = model.nq - model.nv;  // one more coordinate per free joint
  map.A_v = Eigen::MatrixXd::Identity(model.nv, model.nv);
  for (int r = 0; r < model.nq; ++r) {
    if (free[static_cast<std::size_t>(r)]) continue;
    for (int c = 0; c < model.nq; ++c) {
      if (!free[static_cast<std::size_t>(c)]) map.A_v(r - nfree_q, c - nfree_q) = map.A(r, c);
    }
  }
  model.relabel = map;
}

}  // namespace eom
