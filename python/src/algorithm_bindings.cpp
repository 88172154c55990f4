// The numeric algorithms, named as in C++ (eom/algorithm/*.hpp). Each takes
// (model, data, ...) and returns the view of the Data field it wrote.
#include <fmt/format.h>

#include "bindings.hpp"

namespace eom::python {

namespace {

ConstraintOptions constraint_options(double kp, double kd) {
  ConstraintOptions o;
  o.baumgarte_kp = kp;
  o.baumgarte_kd = kd;
  return o;
}

ImpactOptions impact_options(double restitution) {
  ImpactOptions o;
  o.restitution = restitution;
  return o;
}


// A function of (model, data, q[, qd[, x]]): its Python name (the C++ one),
// argument names, the call, the Data fields it returns (none: None; one: the
// array; more: a tuple) and its docstring. Each row becomes one m.def with
// its own signature, so help() shows the names.
struct StateAlgorithm {
  const char* name;
  std::vector<const char*> args;  // 1 to 3 vectors
  void (*run)(const Model&, Data&, const VecIn& a, const VecIn& b, const VecIn& c);
  std::vector<Field> result;
  const char* doc;
};

py::object fields(PyData& data, const std::vector<Field>& result) {
  if (result.empty()) return py::none();
  if (result.size() == 1) return as_array(data.view(result[0]));
  py::tuple out(result.size());
  for (std::size_t k = 0; k < result.size(); ++k) out[k] = data.view(result[k]);
  return out;
}

const StateAlgorithm kStateAlgorithms[] = {
    {"compute_mass_matrix", {"q"}, [](auto& m, auto& d, auto& q, auto&, auto&) { compute_mass_matrix(m, d, q); }, {Field::kD},
     "Mass matrix D(q) by the composite-rigid-body algorithm: data.D (nv x nv). It leaves the world-frame kinematics in "
     "data as compute_forward_kinematics does (link poses, joint axes, inertias)."},
    {"compute_coriolis_matrix", {"q", "qd"}, [](auto& m, auto& d, auto& q, auto& qd, auto&) { compute_coriolis_matrix(m, d, q, qd); },
     {Field::kC}, "Coriolis matrix C(q, qd) of Christoffel symbols (Ddot - 2C skew): data.C."},
    {"compute_coriolis_vector", {"q", "qd"}, [](auto& m, auto& d, auto& q, auto& qd, auto&) { compute_coriolis_vector(m, d, q, qd); },
     {Field::kCqd}, "C(q, qd) qd by Newton-Euler: data.Cqd (nv)."},
    {"compute_gravity", {"q"}, [](auto& m, auto& d, auto& q, auto&, auto&) { compute_gravity(m, d, q); }, {Field::kG},
     "Gravity vector G(q) = dU/dq: data.G (nv)."},
    {"compute_inverse_dynamics", {"q", "qd", "qdd"},
     [](auto& m, auto& d, auto& q, auto& qd, auto& qdd) { compute_inverse_dynamics(m, d, q, qd, qdd); }, {Field::kTau},
     "Inverse dynamics tau = D qdd + C qd + G by recursive Newton-Euler (RNEA): data.tau."},
    {"compute_forward_dynamics", {"q", "qd", "u"},
     [](auto& m, auto& d, auto& q, auto& qd, auto& u) { compute_forward_dynamics(m, d, q, qd, u); }, {Field::kQdd},
     "Forward dynamics qdd = D^-1 (B u - C qd - G) by the articulated-body algorithm (ABA), inputs u (nu): data.qdd."},
    {"compute_forward_dynamics_tau", {"q", "qd", "tau"},
     [](auto& m, auto& d, auto& q, auto& qd, auto& tau) { compute_forward_dynamics_tau(m, d, q, qd, tau); }, {Field::kQdd},
     "Forward dynamics (ABA) with generalized forces tau (nv): data.qdd."},
    {"compute_inverse_dynamics_derivatives", {"q", "qd", "qdd"},
     [](auto& m, auto& d, auto& q, auto& qd, auto& qdd) { compute_inverse_dynamics_derivatives(m, d, q, qd, qdd); },
     {Field::kDtauDq, Field::kDtauDv}, "Analytic partials of the inverse dynamics: (data.dtau_dq, data.dtau_dv); d tau / d qdd is D."},
    {"compute_forward_dynamics_derivatives", {"q", "qd", "tau"},
     [](auto& m, auto& d, auto& q, auto& qd, auto& tau) { compute_forward_dynamics_derivatives(m, d, q, qd, tau); },
     {Field::kDqddDq, Field::kDqddDv, Field::kDqddDtau},
     "Analytic partials of the forward dynamics with generalized forces tau: (data.dqdd_dq, data.dqdd_dv, data.dqdd_dtau = D^-1)."},
    {"compute_gravity_derivatives", {"q"}, [](auto& m, auto& d, auto& q, auto&, auto&) { compute_gravity_derivatives(m, d, q); },
     {Field::kDtauDq}, "d G / d q into data.dtau_dq."},
    {"compute_coriolis_vector_derivatives", {"q", "qd"},
     [](auto& m, auto& d, auto& q, auto& qd, auto&) { compute_coriolis_vector_derivatives(m, d, q, qd); },
     {Field::kDtauDq, Field::kDtauDv}, "The partials of C(q, qd) qd: (data.dtau_dq, data.dtau_dv)."},
    {"compute_contact_kinematics", {"q", "qd"},
     [](auto& m, auto& d, auto& q, auto& qd, auto&) { compute_contact_kinematics(m, d, q, qd); }, {},
     "Every contact: data.contact_p_W, contact_v_W, contact_J, contact_Jdqd."},
};

void def_state_algorithm(py::module_& m, const StateAlgorithm& a) {
  using py::arg;
  const auto checked = [a](const Model& model, PyData& data, const VecIn& x, const VecIn& y, const VecIn& z) {
    const VecIn* v[3] = {&x, &y, &z};
    for (std::size_t k = 0; k < a.args.size(); ++k) check_finite(a.name, a.args[k], *v[k]);
    check_fits(a.name, model, data);
    a.run(model, *data.data, x, y, z);
    return fields(data, a.result);
  };
  switch (a.args.size()) {
    case 1:
      m.def(a.name, [checked](const Model& model, PyData& data, const VecIn& q) { return checked(model, data, q, q, q); },
            arg("model"), arg("data"), arg(a.args[0]), a.doc);
      break;
    case 2:
      m.def(a.name,
            [checked](const Model& model, PyData& data, const VecIn& q, const VecIn& x) { return checked(model, data, q, x, x); },
            arg("model"), arg("data"), arg(a.args[0]), arg(a.args[1]), a.doc);
      break;
    default:
      m.def(a.name,
            [checked](const Model& model, PyData& data, const VecIn& q, const VecIn& x, const VecIn& y) {
              return checked(model, data, q, x, y);
            },
            arg("model"), arg("data"), arg(a.args[0]), arg(a.args[1]), arg(a.args[2]), a.doc);
  }
}

// Constrained dynamics: (model, data, q, qd, u or tau, active, baumgarte_kp, baumgarte_kd)
struct ContactAlgorithm {
  const char* name;
  const char* input;  // "u" or "tau"
  void (*run)(const Model&, Data&, const VecIn& q, const VecIn& qd, const VecIn& x, ContactSet, const ConstraintOptions&);
  std::vector<Field> result;
  const char* doc;
};

const ContactAlgorithm kContactAlgorithms[] = {
    {"compute_constrained_dynamics", "u",
     [](auto& m, auto& d, auto& q, auto& qd, auto& u, ContactSet c, auto& o) { compute_constrained_dynamics(m, d, q, qd, u, c, o); },
     {Field::kQdd}, "Forward dynamics with the contacts `active` (names or indices) held: data.qdd, and data.contact_force (lambda, N)."},
    {"compute_constrained_dynamics_tau", "tau",
     [](auto& m, auto& d, auto& q, auto& qd, auto& tau, ContactSet c, auto& o) {
       compute_constrained_dynamics_tau(m, d, q, qd, tau, c, o);
     },
     {Field::kQdd}, "The same with generalized forces tau: data.qdd and data.contact_force."},
    {"compute_constrained_dynamics_derivatives", "tau",
     [](auto& m, auto& d, auto& q, auto& qd, auto& tau, ContactSet c, auto& o) {
       compute_constrained_dynamics_derivatives(m, d, q, qd, tau, c, o);
     },
     {Field::kDqddDq, Field::kDqddDv, Field::kDqddDtau, Field::kDlambdaDq, Field::kDlambdaDv, Field::kDlambdaDtau},
     "Analytic partials of compute_constrained_dynamics_tau: (data.dqdd_dq, dqdd_dv, dqdd_dtau, dlambda_dq, dlambda_dv, "
     "dlambda_dtau); q along integrate's tangents, lambda rows as data.contact_force (0 on rows not held)."},
};

void def_contact_algorithm(py::module_& m, const ContactAlgorithm& a) {
  using py::arg;
  m.def(a.name,
        [a](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& x, const py::object& active, double kp,
            double kd) {
          check_finite(a.name, "q", q);
          check_finite(a.name, "qd", qd);
          check_finite(a.name, a.input, x);
          check_fits(a.name, model, data);
          a.run(model, *data.data, q, qd, x, contact_set_argument(model, active), constraint_options(kp, kd));
          return fields(data, a.result);
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg(a.input), arg("active"), arg("baumgarte_kp") = 0.0,
        arg("baumgarte_kd") = 0.0, a.doc);
}

// Impacts: (model, data, q, qd_minus, closed, restitution)
struct ImpactAlgorithm {
  const char* name;
  void (*run)(const Model&, Data&, const VecIn& q, const VecIn& qd_minus, ContactSet, const ImpactOptions&);
  std::vector<Field> result;
  const char* doc;
};

const ImpactAlgorithm kImpactAlgorithms[] = {
    {"compute_impact", [](auto& m, auto& d, auto& q, auto& qd, ContactSet c, auto& o) { compute_impact(m, d, q, qd, c, o); },
     {Field::kQdPlus}, "The impact map with the contacts `closed` held after it: data.qd_plus, data.contact_impulse (Lambda, N s)."},
    {"compute_impact_derivatives",
     [](auto& m, auto& d, auto& q, auto& qd, ContactSet c, auto& o) { compute_impact_derivatives(m, d, q, qd, c, o); },
     {Field::kDqdPlusDq, Field::kDqdPlusDqdMinus},
     "Analytic partials of the impact map: (data.dqd_plus_dq, data.dqd_plus_dqd_minus); q along integrate's tangents."},
    {"compute_reset", [](auto& m, auto& d, auto& q, auto& qd, ContactSet c, auto& o) { compute_reset(m, d, q, qd, c, o); },
     {Field::kResetQ, Field::kResetQd}, "The hybrid reset, impact then relabel: (data.reset_q, data.reset_qd)."},
};

void def_impact_algorithm(py::module_& m, const ImpactAlgorithm& a) {
  using py::arg;
  m.def(a.name,
        [a](const Model& model, PyData& data, const VecIn& q, const VecIn& qd_minus, const py::object& closed, double restitution) {
          check_finite(a.name, "q", q);
          check_finite(a.name, "qd_minus", qd_minus);
          check_fits(a.name, model, data);
          a.run(model, *data.data, q, qd_minus, contact_set_argument(model, closed), impact_options(restitution));
          return fields(data, a.result);
        },
        arg("model"), arg("data"), arg("q"), arg("qd_minus"), arg("closed"), arg("restitution") = 0.0, a.doc);
}

}  // namespace

void bind_algorithms(py::module_& m) {
  using py::arg;
  // configurations
  m.def("normalize_configuration",
        [](const Model& model, const VecIn& q) {
          check_finite("normalize_configuration", "q", q);
          Eigen::VectorXd out = q;
          const double deviation = normalize_configuration(model, out);
          return py::make_tuple(out, deviation);
        },
        arg("model"), arg("q"),
        "q with every free joint's quaternion scaled to unit length, and the largest | |quaternion| - 1 | found: (q, deviation).");
  m.def("integrate", [](const Model& model, const VecIn& q, const VecIn& v, double dt) {
          check_finite("integrate", "q", q);
          check_finite("integrate", "v", v); return integrate(model, q, v, dt); },
        arg("model"), arg("q"), arg("v"), arg("dt") = 1.0,
        "The configuration reached from q moving with velocity v for dt s (free joints: X exp(dt v), v in the moving frame).");
  m.def("difference", [](const Model& model, const VecIn& q0, const VecIn& q1) {
          check_finite("difference", "q0", q0);
          check_finite("difference", "q1", q1); return difference(model, q0, q1); }, arg("model"),
        arg("q0"), arg("q1"), "The velocity that carries q0 to q1 in unit time: integrate(q0, difference(q0, q1)) = q1.");

  // kinematics and frames
  m.def("compute_forward_kinematics",
        [](const Model& model, PyData& data, const VecIn& q) {
          check_finite("compute_forward_kinematics", "q", q);
          check_fits("compute_forward_kinematics", model, data);
          compute_forward_kinematics(model, *data.data, q);
        },
        arg("model"), arg("data"), arg("q"), "Places every link: data.link_R_WL, link_p_WL, link_com_W, joint_S_W, P.");
  m.def("compute_velocities",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_velocities", "q", q);
          check_finite("compute_velocities", "qd", qd);
          check_fits("compute_velocities", model, data);
          compute_velocities(model, *data.data, q, qd);
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "Forward kinematics and every link's velocity: also data.link_v_W, link_com_vel_W, Pdot.");
  m.def("frame_pose",
        [](const Model& model, PyData& data, const py::object& frame) {
          check_fits("frame_pose", model, data);
          return homogeneous(frame_pose(model, *data.data, frame_argument(model, frame)));
        },
        arg("model"), arg("data"), arg("frame"),
        "The pose of a frame (name or index) in the world as a 4x4 homogeneous matrix, after compute_forward_kinematics.");
  m.def("link_pose",
        [](const Model& model, PyData& data, const py::object& link) {
          check_fits("link_pose", model, data);
          const auto k = static_cast<std::size_t>(link_argument(model, link));
          return homogeneous({data.data->link_R_WL[k], data.data->link_p_WL[k]});
        },
        arg("model"), arg("data"), arg("link"), "The pose of a link (name or index) as a 4x4 matrix, after compute_forward_kinematics.");
  m.def("compute_frame_jacobian",
        [](const Model& model, PyData& data, const VecIn& q, const py::object& frame) {
          check_finite("compute_frame_jacobian", "q", q);
          check_fits("compute_frame_jacobian", model, data);
          compute_frame_jacobian(model, *data.data, q, frame_argument(model, frame));
          return as_array(data.view(Field::kJ));
        },
        arg("model"), arg("data"), arg("q"), arg("frame"), "Jacobian of a frame's origin (rows 0-2) and angular velocity (3-5), in the world: data.J.");
  m.def("compute_point_jacobian",
        [](const Model& model, PyData& data, const VecIn& q, const py::object& link, const Eigen::Vector3d& p) {
          check_finite("compute_point_jacobian", "q", q);
          check_fits("compute_point_jacobian", model, data);
          compute_point_jacobian(model, *data.data, q, link_argument(model, link), p);
          return as_array(data.view(Field::kJ));
        },
        arg("model"), arg("data"), arg("q"), arg("link"), arg("point"), "Jacobian of a point fixed on a link (in its frame, m): data.J (6 x nv).");
  m.def("compute_com_jacobian",
        [](const Model& model, PyData& data, const VecIn& q, const py::object& link) {
          check_finite("compute_com_jacobian", "q", q);
          check_fits("compute_com_jacobian", model, data);
          compute_com_jacobian(model, *data.data, q, link_argument(model, link));
          return as_array(data.view(Field::kJ));
        },
        arg("model"), arg("data"), arg("q"), arg("link"), "Jacobian of a link's centre of mass: data.J.");
  m.def("compute_link_jacobian",
        [](const Model& model, PyData& data, const VecIn& q, const py::object& link) {
          check_finite("compute_link_jacobian", "q", q);
          check_fits("compute_link_jacobian", model, data);
          compute_link_jacobian(model, *data.data, q, link_argument(model, link));
          return as_array(data.view(Field::kJ));
        },
        arg("model"), arg("data"), arg("q"), arg("link"), "Jacobian of a link frame's origin: data.J.");

  // energies, the terms of D qdd + C qd + G = B u, partials (q along
  // integrate's tangent directions: nv columns), contacts: one table row each
  m.def("compute_kinetic_energy",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_kinetic_energy", "q", q);
          check_finite("compute_kinetic_energy", "qd", qd);
          check_fits("compute_kinetic_energy", model, data);
          return compute_kinetic_energy(model, *data.data, q, qd);
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "Kinetic energy T, J (also data.T).");
  m.def("compute_potential_energy",
        [](const Model& model, PyData& data, const VecIn& q) {
          check_finite("compute_potential_energy", "q", q);
          check_fits("compute_potential_energy", model, data);
          return compute_potential_energy(model, *data.data, q);
        },
        arg("model"), arg("data"), arg("q"), "Potential energy U, J, zero at the world origin (also data.U).");
  for (const StateAlgorithm& a : kStateAlgorithms) def_state_algorithm(m, a);

  m.def("inertial_parameters",
        [](const Model& model) {
          Eigen::VectorXd pi;
          inertial_parameters(model, pi);
          return pi;
        },
        arg("model"), "pi: 10 per body (m, m c, I about the link origin: Ixx Ixy Ixz Iyy Iyz Izz), with tau = Y pi.");
  m.def("compute_regressor",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& qdd) {
          check_finite("compute_regressor", "q", q);
          check_finite("compute_regressor", "qd", qd);
          check_finite("compute_regressor", "qdd", qdd);
          check_fits("compute_regressor", model, data);
          Eigen::MatrixXd Y;
          compute_regressor(model, *data.data, q, qd, qdd, Y);
          return Y;
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("qdd"), "The regressor Y (nv x 10 nbody) with tau = Y inertial_parameters(model). A new array.");

  // contacts, constrained dynamics, impacts
  m.def("anchor_contacts",
        [](const Model& model, PyData& data) {
          check_fits("anchor_contacts", model, data);
          anchor_contacts(model, *data.data);
        },
        arg("model"), arg("data"), "Holds each contact (Baumgarte) where compute_contact_kinematics last put it.");
  for (const ContactAlgorithm& a : kContactAlgorithms) def_contact_algorithm(m, a);
  m.def("compute_constrained_input_response",
        [](const Model& model, PyData& data, const py::object& active) {
          check_fits("compute_constrained_input_response", model, data);
          compute_constrained_input_response(model, *data.data, contact_set_argument(model, active));
          return as_array(data.view(Field::kQddDu));
        },
        arg("model"), arg("data"), arg("active"), "After compute_constrained_dynamics at the same state: dqdd/du (nv x nu), data.qdd_du.");
  for (const ImpactAlgorithm& a : kImpactAlgorithms) def_impact_algorithm(m, a);
  m.def("apply_relabel",
        [](const Model& model, const VecIn& q, const VecIn& qd) {
          check_finite("apply_relabel", "q", q);
          check_finite("apply_relabel", "qd", qd);
          Eigen::VectorXd q_out(model.nq), qd_out(model.nv);
          apply_relabel(model, q, qd, q_out, qd_out);
          return py::make_tuple(q_out, qd_out);
        },
        arg("model"), arg("q"), arg("qd"), "The model's relabel map (identity when it has none): (A q + b, A_v qd).");
  m.def("check_impact",
        [](const Model& model, PyData& data, const py::object& closed, const py::object& released, double mu) {
          check_fits("check_impact", model, data);
          return check_impact(model, *data.data, contact_set_argument(model, closed), contact_set_argument(model, released), mu);
        },
        arg("model"), arg("data"), arg("closed"), arg("released") = py::none(), arg("mu") = -1.0,
        "After compute_impact: the rigid-impact assumptions that fail, one line each (empty when all hold).");
}

}  // namespace eom::python
