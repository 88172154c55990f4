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

  // energies and the terms of D qdd + C qd + G = B u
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
  m.def("compute_mass_matrix",
        [](const Model& model, PyData& data, const VecIn& q) {
          check_finite("compute_mass_matrix", "q", q);
          check_fits("compute_mass_matrix", model, data);
          compute_mass_matrix(model, *data.data, q);
          return as_array(data.view(Field::kD));
        },
        arg("model"), arg("data"), arg("q"),
        "Mass matrix D(q) by the composite-rigid-body algorithm: data.D (nv x nv). D does not depend on where a root's "
        "subtree is, so the root joints are held at zero and each subtree is computed in its root link's frame: the link "
        "poses left in data are relative to their root link, not the world (call compute_forward_kinematics for the "
        "world's).");
  m.def("compute_coriolis_matrix",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_coriolis_matrix", "q", q);
          check_finite("compute_coriolis_matrix", "qd", qd);
          check_fits("compute_coriolis_matrix", model, data);
          compute_coriolis_matrix(model, *data.data, q, qd);
          return as_array(data.view(Field::kC));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "Coriolis matrix C(q, qd) of Christoffel symbols (Ddot - 2C skew): data.C.");
  m.def("compute_coriolis_vector",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_coriolis_vector", "q", q);
          check_finite("compute_coriolis_vector", "qd", qd);
          check_fits("compute_coriolis_vector", model, data);
          compute_coriolis_vector(model, *data.data, q, qd);
          return as_array(data.view(Field::kCqd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "C(q, qd) qd by Newton-Euler: data.Cqd (nv).");
  m.def("compute_gravity",
        [](const Model& model, PyData& data, const VecIn& q) {
          check_finite("compute_gravity", "q", q);
          check_fits("compute_gravity", model, data);
          compute_gravity(model, *data.data, q);
          return as_array(data.view(Field::kG));
        },
        arg("model"), arg("data"), arg("q"), "Gravity vector G(q) = dU/dq: data.G (nv).");
  m.def("compute_inverse_dynamics",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& qdd) {
          check_finite("compute_inverse_dynamics", "q", q);
          check_finite("compute_inverse_dynamics", "qd", qd);
          check_finite("compute_inverse_dynamics", "qdd", qdd);
          check_fits("compute_inverse_dynamics", model, data);
          compute_inverse_dynamics(model, *data.data, q, qd, qdd);
          return as_array(data.view(Field::kTau));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("qdd"), "Inverse dynamics tau = D qdd + C qd + G by recursive Newton-Euler (RNEA): data.tau.");
  m.def("compute_forward_dynamics",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& u) {
          check_finite("compute_forward_dynamics", "q", q);
          check_finite("compute_forward_dynamics", "qd", qd);
          check_finite("compute_forward_dynamics", "u", u);
          check_fits("compute_forward_dynamics", model, data);
          compute_forward_dynamics(model, *data.data, q, qd, u);
          return as_array(data.view(Field::kQdd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("u"),
        "Forward dynamics qdd = D^-1 (B u - C qd - G) by the articulated-body algorithm (ABA), inputs u (nu): data.qdd.");
  m.def("compute_forward_dynamics_tau",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& tau) {
          check_finite("compute_forward_dynamics_tau", "q", q);
          check_finite("compute_forward_dynamics_tau", "qd", qd);
          check_finite("compute_forward_dynamics_tau", "tau", tau);
          check_fits("compute_forward_dynamics_tau", model, data);
          compute_forward_dynamics_tau(model, *data.data, q, qd, tau);
          return as_array(data.view(Field::kQdd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("tau"), "Forward dynamics (ABA) with generalized forces tau (nv): data.qdd.");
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

  // partial derivatives (q along integrate's tangent directions: nv columns)
  m.def("compute_inverse_dynamics_derivatives",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& qdd) {
          check_finite("compute_inverse_dynamics_derivatives", "q", q);
          check_finite("compute_inverse_dynamics_derivatives", "qd", qd);
          check_finite("compute_inverse_dynamics_derivatives", "qdd", qdd);
          check_fits("compute_inverse_dynamics_derivatives", model, data);
          compute_inverse_dynamics_derivatives(model, *data.data, q, qd, qdd);
          return py::make_tuple(data.view(Field::kDtauDq), data.view(Field::kDtauDv));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("qdd"),
        "Analytic partials of the inverse dynamics: (data.dtau_dq, data.dtau_dv); d tau / d qdd is D.");
  m.def("compute_forward_dynamics_derivatives",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& tau) {
          check_finite("compute_forward_dynamics_derivatives", "q", q);
          check_finite("compute_forward_dynamics_derivatives", "qd", qd);
          check_finite("compute_forward_dynamics_derivatives", "tau", tau);
          check_fits("compute_forward_dynamics_derivatives", model, data);
          compute_forward_dynamics_derivatives(model, *data.data, q, qd, tau);
          return py::make_tuple(data.view(Field::kDqddDq), data.view(Field::kDqddDv), data.view(Field::kDqddDtau));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("tau"),
        "Analytic partials of the forward dynamics with generalized forces tau: (data.dqdd_dq, data.dqdd_dv, data.dqdd_dtau = D^-1).");
  m.def("compute_gravity_derivatives",
        [](const Model& model, PyData& data, const VecIn& q) {
          check_finite("compute_gravity_derivatives", "q", q);
          check_fits("compute_gravity_derivatives", model, data);
          compute_gravity_derivatives(model, *data.data, q);
          return as_array(data.view(Field::kDtauDq));
        },
        arg("model"), arg("data"), arg("q"), "d G / d q into data.dtau_dq.");
  m.def("compute_coriolis_vector_derivatives",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_coriolis_vector_derivatives", "q", q);
          check_finite("compute_coriolis_vector_derivatives", "qd", qd);
          check_fits("compute_coriolis_vector_derivatives", model, data);
          compute_coriolis_vector_derivatives(model, *data.data, q, qd);
          return py::make_tuple(data.view(Field::kDtauDq), data.view(Field::kDtauDv));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "The partials of C(q, qd) qd: (data.dtau_dq, data.dtau_dv).");

  // contacts, constrained dynamics, impacts
  m.def("compute_contact_kinematics",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd) {
          check_finite("compute_contact_kinematics", "q", q);
          check_finite("compute_contact_kinematics", "qd", qd);
          check_fits("compute_contact_kinematics", model, data);
          compute_contact_kinematics(model, *data.data, q, qd);
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), "Every contact: data.contact_p_W, contact_v_W, contact_J, contact_Jdqd.");
  m.def("anchor_contacts",
        [](const Model& model, PyData& data) {
          check_fits("anchor_contacts", model, data);
          anchor_contacts(model, *data.data);
        },
        arg("model"), arg("data"), "Holds each contact (Baumgarte) where compute_contact_kinematics last put it.");
  m.def("compute_constrained_dynamics",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& u, const py::object& active, double kp,
           double kd) {
          check_finite("compute_constrained_dynamics", "q", q);
          check_finite("compute_constrained_dynamics", "qd", qd);
          check_finite("compute_constrained_dynamics", "u", u);
          check_fits("compute_constrained_dynamics", model, data);
          compute_constrained_dynamics(model, *data.data, q, qd, u, contact_set_argument(model, active), constraint_options(kp, kd));
          return as_array(data.view(Field::kQdd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("u"), arg("active"), arg("baumgarte_kp") = 0.0, arg("baumgarte_kd") = 0.0,
        "Forward dynamics with the contacts `active` (names or indices) held: data.qdd, and data.contact_force (lambda, N).");
  m.def("compute_constrained_dynamics_tau",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& tau, const py::object& active, double kp,
           double kd) {
          check_finite("compute_constrained_dynamics_tau", "q", q);
          check_finite("compute_constrained_dynamics_tau", "qd", qd);
          check_finite("compute_constrained_dynamics_tau", "tau", tau);
          check_fits("compute_constrained_dynamics_tau", model, data);
          compute_constrained_dynamics_tau(model, *data.data, q, qd, tau, contact_set_argument(model, active), constraint_options(kp, kd));
          return as_array(data.view(Field::kQdd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("tau"), arg("active"), arg("baumgarte_kp") = 0.0, arg("baumgarte_kd") = 0.0,
        "The same with generalized forces tau: data.qdd and data.contact_force.");
  m.def("compute_constrained_input_response",
        [](const Model& model, PyData& data, const py::object& active) {
          check_fits("compute_constrained_input_response", model, data);
          compute_constrained_input_response(model, *data.data, contact_set_argument(model, active));
          return as_array(data.view(Field::kQddDu));
        },
        arg("model"), arg("data"), arg("active"), "After compute_constrained_dynamics at the same state: dqdd/du (nv x nu), data.qdd_du.");
  m.def("compute_constrained_dynamics_derivatives",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd, const VecIn& tau, const py::object& active, double kp,
           double kd) {
          check_finite("compute_constrained_dynamics_derivatives", "q", q);
          check_finite("compute_constrained_dynamics_derivatives", "qd", qd);
          check_finite("compute_constrained_dynamics_derivatives", "tau", tau);
          check_fits("compute_constrained_dynamics_derivatives", model, data);
          compute_constrained_dynamics_derivatives(model, *data.data, q, qd, tau, contact_set_argument(model, active),
                                                   constraint_options(kp, kd));
          return py::make_tuple(data.view(Field::kDqddDq), data.view(Field::kDqddDv), data.view(Field::kDqddDtau),
                                data.view(Field::kDlambdaDq), data.view(Field::kDlambdaDv), data.view(Field::kDlambdaDtau));
        },
        arg("model"), arg("data"), arg("q"), arg("qd"), arg("tau"), arg("active"), arg("baumgarte_kp") = 0.0, arg("baumgarte_kd") = 0.0,
        "Analytic partials of compute_constrained_dynamics_tau: (data.dqdd_dq, dqdd_dv, dqdd_dtau, dlambda_dq, dlambda_dv, "
        "dlambda_dtau); q along integrate's tangents, lambda rows as data.contact_force (0 on rows not held).");
  m.def("compute_impact",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd_minus, const py::object& closed, double restitution) {
          check_finite("compute_impact", "q", q);
          check_finite("compute_impact", "qd_minus", qd_minus);
          check_fits("compute_impact", model, data);
          compute_impact(model, *data.data, q, qd_minus, contact_set_argument(model, closed), impact_options(restitution));
          return as_array(data.view(Field::kQdPlus));
        },
        arg("model"), arg("data"), arg("q"), arg("qd_minus"), arg("closed"), arg("restitution") = 0.0,
        "The impact map with the contacts `closed` held after it: data.qd_plus, data.contact_impulse (Lambda, N s).");
  m.def("compute_impact_derivatives",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd_minus, const py::object& closed, double restitution) {
          check_finite("compute_impact_derivatives", "q", q);
          check_finite("compute_impact_derivatives", "qd_minus", qd_minus);
          check_fits("compute_impact_derivatives", model, data);
          compute_impact_derivatives(model, *data.data, q, qd_minus, contact_set_argument(model, closed),
                                     impact_options(restitution));
          return py::make_tuple(data.view(Field::kDqdPlusDq), data.view(Field::kDqdPlusDqdMinus));
        },
        arg("model"), arg("data"), arg("q"), arg("qd_minus"), arg("closed"), arg("restitution") = 0.0,
        "Analytic partials of the impact map: (data.dqd_plus_dq, data.dqd_plus_dqd_minus); q along integrate's tangents.");
  m.def("compute_reset",
        [](const Model& model, PyData& data, const VecIn& q, const VecIn& qd_minus, const py::object& closed, double restitution) {
          check_finite("compute_reset", "q", q);
          check_finite("compute_reset", "qd_minus", qd_minus);
          check_fits("compute_reset", model, data);
          compute_reset(model, *data.data, q, qd_minus, contact_set_argument(model, closed), impact_options(restitution));
          return py::make_tuple(data.view(Field::kResetQ), data.view(Field::kResetQd));
        },
        arg("model"), arg("data"), arg("q"), arg("qd_minus"), arg("closed"), arg("restitution") = 0.0,
        "The hybrid reset, impact then relabel: (data.reset_q, data.reset_qd).");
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
