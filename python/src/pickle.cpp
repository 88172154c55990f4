// Models pickle as their plain fields, so they travel to worker processes
// (Dask, multiprocessing) without the files they were read from.
#include <fmt/format.h>

#include "bindings.hpp"

namespace eom::python {

namespace {

constexpr int kStateVersion = 1;

template <typename T>
T take(const py::dict& d, const char* key) {
  if (!d.contains(key)) throw ArgumentError(fmt::format("a pickled eom.Model lacks '{}' (written by another eom version?)", key));
  return d[key].cast<T>();
}

py::list transforms(const std::vector<Transform<double>>& xs) {
  py::list out;
  for (const Transform<double>& x : xs) out.append(py::make_tuple(Eigen::Matrix3d(x.R), Eigen::Vector3d(x.p)));
  return out;
}

std::vector<Transform<double>> transforms_from(const py::list& items) {
  std::vector<Transform<double>> out;
  for (const py::handle item : items) {
    const auto t = item.cast<std::pair<Eigen::Matrix3d, Eigen::Vector3d>>();
    out.push_back({t.first, t.second});
  }
  return out;
}

}  // namespace

py::tuple model_state(const Model& x) {
  py::dict d;
  d["version"] = kStateVersion;
  d["name"] = x.name;
  d["nq"] = x.nq;
  d["nv"] = x.nv;
  d["nu"] = x.nu;
  d["nlink"] = x.nlink;
  d["link_name"] = x.link_name;
  d["link_parent"] = x.link_parent;
  std::vector<int> joint_type;
  for (const JointType t : x.joint_type) joint_type.push_back(static_cast<int>(t));
  d["joint_type"] = joint_type;
  d["joint_name"] = x.joint_name;
  d["joint_q_index"] = x.joint_q_index;
  d["joint_v_index"] = x.joint_v_index;
  d["body_link"] = x.body_link;
  d["joint_placement"] = transforms(x.joint_placement);
  d["joint_axis"] = x.joint_axis;
  d["link_mass"] = x.link_mass;
  d["world_welded_mass"] = x.world_welded_mass;
  d["link_com"] = x.link_com;
  d["link_inertia"] = x.link_inertia;
  d["gravity"] = Eigen::Vector3d(x.gravity);
  d["frame_name"] = x.frame_name;
  d["frame_link"] = x.frame_link;
  d["frame_placement"] = transforms(x.frame_placement);
  d["ncontact"] = x.ncontact;
  d["ncontact_row"] = x.ncontact_row;
  d["contact_name"] = x.contact_name;
  d["contact_link"] = x.contact_link;
  d["contact_point"] = x.contact_point;
  std::vector<int> contact_type;
  for (const ContactType t : x.contact_type) contact_type.push_back(static_cast<int>(t));
  d["contact_type"] = contact_type;
  d["contact_row"] = x.contact_row;
  d["relabel"] = py::make_tuple(x.relabel.A, x.relabel.b, x.relabel.A_v);
  d["position_lower"] = x.position_lower;
  d["position_upper"] = x.position_upper;
  d["velocity_limit"] = x.velocity_limit;
  d["effort_limit"] = x.effort_limit;
  d["coordinate_name"] = x.coordinate_name;
  d["velocity_name"] = x.velocity_name;
  d["input_name"] = x.input_name;
  d["input_matrix"] = x.input_matrix;
  return py::make_tuple(d);
}

Model model_from_state(const py::tuple& state) {
  if (state.size() != 1 || !py::isinstance<py::dict>(state[0])) throw ArgumentError("not a pickled eom.Model");
  const py::dict d = state[0].cast<py::dict>();
  if (take<int>(d, "version") != kStateVersion) throw ArgumentError("a pickled eom.Model of another format version");
  Model x;
  x.name = take<std::string>(d, "name");
  x.nq = take<int>(d, "nq");
  x.nv = take<int>(d, "nv");
  x.nu = take<int>(d, "nu");
  x.nlink = take<int>(d, "nlink");
  x.link_name = take<std::vector<std::string>>(d, "link_name");
  x.link_parent = take<std::vector<int>>(d, "link_parent");
  for (const int t : take<std::vector<int>>(d, "joint_type")) x.joint_type.push_back(static_cast<JointType>(t));
  x.joint_name = take<std::vector<std::string>>(d, "joint_name");
  x.joint_q_index = take<std::vector<int>>(d, "joint_q_index");
  x.joint_v_index = take<std::vector<int>>(d, "joint_v_index");
  x.body_link = take<std::vector<int>>(d, "body_link");
  x.joint_placement = transforms_from(take<py::list>(d, "joint_placement"));
  x.joint_axis = take<std::vector<Vec3<double>>>(d, "joint_axis");
  x.link_mass = take<std::vector<double>>(d, "link_mass");
  x.world_welded_mass = d.contains("world_welded_mass") ? d["world_welded_mass"].cast<double>() : 0.0;  // older pickles: none
  x.link_com = take<std::vector<Vec3<double>>>(d, "link_com");
  x.link_inertia = take<std::vector<Mat3<double>>>(d, "link_inertia");
  x.gravity = take<Eigen::Vector3d>(d, "gravity");
  x.frame_name = take<std::vector<std::string>>(d, "frame_name");
  x.frame_link = take<std::vector<int>>(d, "frame_link");
  x.frame_placement = transforms_from(take<py::list>(d, "frame_placement"));
  x.ncontact = take<int>(d, "ncontact");
  x.ncontact_row = take<int>(d, "ncontact_row");
  x.contact_name = take<std::vector<std::string>>(d, "contact_name");
  x.contact_link = take<std::vector<int>>(d, "contact_link");
  x.contact_point = take<std::vector<Vec3<double>>>(d, "contact_point");
  for (const int t : take<std::vector<int>>(d, "contact_type")) x.contact_type.push_back(static_cast<ContactType>(t));
  x.contact_row = take<std::vector<int>>(d, "contact_row");
  const auto relabel = take<std::tuple<Eigen::MatrixXd, Eigen::VectorXd, Eigen::MatrixXd>>(d, "relabel");
  x.relabel = {std::get<0>(relabel), std::get<1>(relabel), std::get<2>(relabel)};
  x.position_lower = take<Eigen::VectorXd>(d, "position_lower");
  x.position_upper = take<Eigen::VectorXd>(d, "position_upper");
  x.velocity_limit = take<Eigen::VectorXd>(d, "velocity_limit");
  x.effort_limit = take<Eigen::VectorXd>(d, "effort_limit");
  x.coordinate_name = take<std::vector<std::string>>(d, "coordinate_name");
  x.velocity_name = take<std::vector<std::string>>(d, "velocity_name");
  x.input_name = take<std::vector<std::string>>(d, "input_name");
  x.input_matrix = take<Eigen::MatrixXd>(d, "input_matrix");
  // a tampered state must not index out of bounds in the algorithms
  const auto n = static_cast<std::size_t>(x.nlink);
  const bool sized = x.link_name.size() == n && x.link_parent.size() == n && x.joint_type.size() == n &&
                     x.joint_q_index.size() == n && x.joint_v_index.size() == n && x.joint_placement.size() == n &&
                     x.joint_axis.size() == n && x.link_mass.size() == n && x.link_com.size() == n &&
                     x.link_inertia.size() == n && x.input_matrix.rows() == x.nv && x.input_matrix.cols() == x.nu &&
                     x.coordinate_name.size() == static_cast<std::size_t>(x.nq) &&
                     x.velocity_name.size() == static_cast<std::size_t>(x.nv) &&
                     x.contact_name.size() == static_cast<std::size_t>(x.ncontact);
  if (!sized) throw ArgumentError("a pickled eom.Model whose fields disagree in size");
  for (std::size_t i = 0; i < n; ++i) {
    if (x.link_parent[i] >= static_cast<int>(i)) throw ArgumentError("a pickled eom.Model whose links are not stored parents first");
  }
  return x;
}

}  // namespace eom::python
