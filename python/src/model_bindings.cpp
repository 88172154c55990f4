// eom.Model (read-only attributes), loading, contacts; argument conversions.
#include <fmt/format.h>

#include "bindings.hpp"
#include "eom/files/load_model.hpp"

namespace eom::python {

namespace {

std::vector<std::string> joint_type_names(const Model& model) {
  std::vector<std::string> names;
  for (const JointType t : model.joint_type) names.emplace_back(joint_type_name(t));
  return names;
}

template <typename V>
py::array stacked(const std::vector<V>& items, std::vector<py::ssize_t> shape) {
  // a copy: Model is immutable, so Python gets its own array
  std::vector<py::ssize_t> full{static_cast<py::ssize_t>(items.size())};
  full.insert(full.end(), shape.begin(), shape.end());
  py::array_t<double> out(full);
  double* p = out.mutable_data();
  for (const V& v : items) {
    // row-major out of column-major Eigen
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      for (Eigen::Index j = 0; j < v.cols(); ++j) *p++ = v(i, j);
    }
  }
  return out;
}

}  // namespace

int link_argument(const Model& model, const py::handle& link) {
  if (py::isinstance<py::str>(link)) {
    const std::string name = link.cast<std::string>();
    const int k = model.link_index(name);
    if (k < 0) {
      // a link that lump_fixed_links merged away is still a frame: say so
      std::string hint = did_you_mean(name, model.link_name);
      if (model.frame_index(name) >= 0) hint = " (it is a frame: a fixed link merged into its parent; use the frame functions)";
      throw ArgumentError(fmt::format("{} has no link '{}'{}", model.name, name, hint));
    }
    return k;
  }
  const int k = link.cast<int>();
  if (k < 0 || k >= model.nlink) throw ArgumentError(fmt::format("link index {} is out of range (the model has {} links)", k, model.nlink));
  return k;
}

int frame_argument(const Model& model, const py::handle& frame) {
  if (py::isinstance<py::str>(frame)) {
    const std::string name = frame.cast<std::string>();
    const int k = model.frame_index(name);
    if (k < 0) throw ArgumentError(fmt::format("{} has no frame '{}'{}", model.name, name, did_you_mean(name, model.frame_name)));
    return k;
  }
  const int k = frame.cast<int>();
  const int n = static_cast<int>(model.frame_name.size());
  if (k < 0 || k >= n) throw ArgumentError(fmt::format("frame index {} is out of range (the model has {} frames)", k, n));
  return k;
}

ContactSet contact_set_argument(const Model& model, const py::handle& contacts) {
  if (contacts.is_none()) return {};
  if (py::isinstance<py::str>(contacts)) return model.contacts({contacts.cast<std::string>()});
  ContactSet set;
  for (const py::handle item : contacts) {
    if (py::isinstance<py::str>(item)) {
      set = set | model.contacts({item.cast<std::string>()});
    } else {
      const int c = item.cast<int>();
      if (c < 0 || c >= model.ncontact) {
        throw ArgumentError(fmt::format("contact index {} is out of range (the model has {} contacts)", c, model.ncontact));
      }
      set.insert(c);
    }
  }
  return set;
}

std::vector<std::string> contact_set_names(const Model& model, ContactSet set) {
  std::vector<std::string> names;
  for (int c = 0; c < model.ncontact; ++c) {
    if (set.contains(c)) names.push_back(model.contact_name[static_cast<std::size_t>(c)]);
  }
  return names;
}

void bind_model(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>> model_class(m, "Model", R"(A robot: a kinematic tree of rigid links (C++ eom::Model).

Read-only: the algorithms take it with a Data made from it. Load one with
eom.load_model(path). Coordinates q (nq) and velocities v (nv) are numbered
as model.coordinate_name and model.velocity_name say; a floating base adds
x y z qx qy qz qw first (7 coordinates, 6 velocities). Models pickle.)");
  model_class.def_readonly("name", &Model::name)
      .def_readonly("nq", &Model::nq, "number of generalized coordinates")
      .def_readonly("nv", &Model::nv, "number of generalized velocities")
      .def_readonly("nu", &Model::nu, "number of inputs (columns of B)")
      .def_readonly("nlink", &Model::nlink, "number of links, world excluded")
      .def_readonly("ncontact", &Model::ncontact, "number of contact points")
      .def_readonly("ncontact_row", &Model::ncontact_row, "their constraint rows, stacked")
      .def_readonly("link_name", &Model::link_name)
      .def_readonly("link_parent", &Model::link_parent, "parent link of each link, -1 for the world")
      .def_property_readonly("joint_type", &joint_type_names, "revolute, prismatic, fixed or free, per link")
      .def_readonly("joint_name", &Model::joint_name)
      .def_readonly("joint_q_index", &Model::joint_q_index)
      .def_readonly("joint_v_index", &Model::joint_v_index)
      .def_readonly("coordinate_name", &Model::coordinate_name)
      .def_readonly("velocity_name", &Model::velocity_name)
      .def_readonly("input_name", &Model::input_name)
      .def_readonly("frame_name", &Model::frame_name)
      .def_readonly("contact_name", &Model::contact_name)
      .def_readonly("link_mass", &Model::link_mass, "kg, per link")
      .def_property_readonly("link_com", [](const Model& x) { return stacked(x.link_com, {3}); }, "centre of mass of each link in its frame, m (nlink x 3)")
      .def_property_readonly("link_inertia", [](const Model& x) { return stacked(x.link_inertia, {3, 3}); },
                             "rotational inertia of each link about its centre of mass, kg m^2 (nlink x 3 x 3)")
      .def_property_readonly("joint_axis", [](const Model& x) { return stacked(x.joint_axis, {3}); }, "unit axis of each joint in its frame")
      .def_property_readonly("gravity", [](const Model& x) { return Eigen::Vector3d(x.gravity); }, "m/s^2, in the world")
      .def_property_readonly("input_matrix", [](const Model& x) { return Eigen::MatrixXd(x.input_matrix); },
                             "B: generalized forces B u from inputs u (nv x nu)")
      .def_property_readonly("position_lower", [](const Model& x) { return Eigen::VectorXd(x.position_lower); }, "joint limits, -inf where none (nq)")
      .def_property_readonly("position_upper", [](const Model& x) { return Eigen::VectorXd(x.position_upper); }, "joint limits, +inf where none (nq)")
      .def_property_readonly("velocity_limit", [](const Model& x) { return Eigen::VectorXd(x.velocity_limit); }, "(nv), +inf where none")
      .def_property_readonly("effort_limit", [](const Model& x) { return Eigen::VectorXd(x.effort_limit); }, "(nv), +inf where none")
      .def_property_readonly("has_relabel", [](const Model& x) { return !x.relabel.empty(); }, "whether the model has a relabel map (a biped's leg swap)")
      .def("total_mass", &Model::total_mass, "kg")
      .def("free_joint_count", &Model::free_joint_count)
      .def("link_index", &Model::link_index, py::arg("name"), "index of the link called name, or -1")
      .def("frame_index", &Model::frame_index, py::arg("name"))
      .def("contact_index", &Model::contact_index, py::arg("name"))
      .def("coordinate_index", &Model::coordinate_index, py::arg("name"))
      .def("velocity_index", &Model::velocity_index, py::arg("name"))
      .def("neutral", [](const Model& x) { return neutral_configuration(x); },
           "q at rest: one-dof coordinates 0, free joints at their placement with the identity quaternion")
      .def("joint_placement", [](const Model& x, const py::object& link) { return homogeneous(x.joint_placement[static_cast<std::size_t>(link_argument(x, link))]); },
           py::arg("link"), "X_PJ as a 4x4 homogeneous matrix: the joint frame in its parent at q = 0")
      .def("__repr__", [](const Model& x) {
        return fmt::format("<eom.Model '{}': {} links, nq={}, nv={}, nu={}, {} contacts>", x.name, x.nlink, x.nq, x.nv, x.nu, x.ncontact);
      })
      .def(py::pickle([](const Model& x) { return model_state(x); },
                      [](const py::tuple& state) { return std::make_shared<Model>(model_from_state(state)); }));

  m.def(
      "load_model",
      [](const std::string& path, bool floating_base, const ParameterValues& set, bool lump, bool strict) {
        LoadOptions options;
        options.floating_base = floating_base;
        options.lump_fixed_links = lump;
        options.strict = strict;
        options.parameters = set;
        std::vector<std::string> warnings;
        Model model = load_model(path, options, &warnings);
        for (const std::string& w : warnings) {
          if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
        }
        return std::make_shared<Model>(std::move(model));
      },
      py::arg("path"), py::arg("floating_base") = false, py::arg("set") = ParameterValues{}, py::arg("lump_fixed_links") = true,
      py::arg("strict") = false,
      R"(Reads a robot: a URDF file or an eom model file (.yaml).

floating_base: a free joint replaces the root's weld to the world.
set: model-file parameters to change, {"m_torso": 12} (YAML files).
lump_fixed_links: merge links welded by fixed joints (same D, C, G, faster:
  iCub's 55 links become 30); they stay reachable as frames. What it drops:
  links welded to the world never move, so their mass leaves the dynamics
  (total_mass() still counts it, as eom info does) and their constant
  potential energy leaves U; False reads every link, as eom eval does.
strict: refuse degenerate inertias instead of warning.
Warnings become Python UserWarnings; bad input raises eom.InputError whose
message is the command line's 'file:line: error: ...'.)");

  m.def(
      "add_contact",
      [](Model& model, const std::string& name, const std::string& link, const Eigen::Vector3d& point, const std::string& type) {
        ContactType t = ContactType::kPoint;
        if (type == "planar_point") t = ContactType::kPlanarPoint;
        else if (type != "point") throw ArgumentError("contact type '" + type + "' is none of point, planar_point");
        add_contact(model, name, link, point, t);
      },
      py::arg("model"), py::arg("name"), py::arg("link"), py::arg("point") = Eigen::Vector3d::Zero(), py::arg("type") = "point",
      "Adds a contact point fixed on a link (or a frame), point in its frame (m). Make Data again afterwards.");
  m.def("neutral_configuration", &neutral_configuration, py::arg("model"), "The same as model.neutral().");
  m.def("lump_fixed_links", [](const Model& model) { return std::make_shared<Model>(lump_fixed_links(model)); }, py::arg("model"),
        "The same robot with fixed-joint links merged into their moving parent.");
}

}  // namespace eom::python
