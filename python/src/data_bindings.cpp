// eom.Data: the workspace, its results as NumPy views over its own memory.
#include <cmath>

#include <fmt/format.h>

#include "bindings.hpp"

namespace eom::python {

namespace {

// Per-link fixed-size items are stored back to back (no padding): a view
// can step over them.
static_assert(sizeof(Mat3<double>) == 9 * sizeof(double));
static_assert(sizeof(Vec3<double>) == 3 * sizeof(double));
static_assert(sizeof(Vec6<double>) == 6 * sizeof(double));

struct FieldInfo {
  Field field;
  const char* name;
  const char* doc;
};

constexpr FieldInfo kFields[] = {
    {Field::kD, "D", "mass matrix (nv x nv), compute_mass_matrix"},
    {Field::kC, "C", "Coriolis matrix of Christoffel symbols (nv x nv), compute_coriolis_matrix"},
    {Field::kCqd, "Cqd", "C(q, qd) qd (nv), compute_coriolis_vector"},
    {Field::kG, "G", "gravity vector (nv), compute_gravity"},
    {Field::kTau, "tau", "inverse dynamics D qdd + C qd + G (nv), compute_inverse_dynamics"},
    {Field::kQdd, "qdd", "forward dynamics (nv), compute_forward_dynamics[_tau], compute_constrained_dynamics"},
    {Field::kJ, "J", "the last Jacobian, [linear; angular] in the world (6 x nv)"},
    {Field::kJointS, "joint_S_W", "motion axis of each velocity in the world (6 x nv), compute_forward_kinematics"},
    {Field::kJointdS, "joint_dS_W", "its time derivative (6 x nv), compute_velocities"},
    {Field::kP, "P", "centre of mass of each body in the world, columns (3 x nbody)"},
    {Field::kPdot, "Pdot", "their velocities (3 x nbody), compute_velocities"},
    {Field::kContactP, "contact_p_W", "contact points in the world (3 x ncontact), compute_contact_kinematics"},
    {Field::kContactV, "contact_v_W", "their velocities (3 x ncontact)"},
    {Field::kContactJ, "contact_J", "Jacobian of the stacked contact rows (ncontact_row x nv)"},
    {Field::kContactJdqd, "contact_Jdqd", "dJ/dt qd of the rows (ncontact_row)"},
    {Field::kContactForce, "contact_force", "lambda, N, on the held rows (ncontact_row), compute_constrained_dynamics"},
    {Field::kContactImpulse, "contact_impulse", "Lambda, N s, on the closed rows (ncontact_row), compute_impact"},
    {Field::kQddDu, "qdd_du", "dqdd/du with contacts held (nv x nu), compute_constrained_input_response"},
    {Field::kQdPlus, "qd_plus", "velocity just after the impact (nv), compute_impact"},
    {Field::kContactVPlus, "contact_v_plus", "J qd+ for every contact row (ncontact_row)"},
    {Field::kResetQ, "reset_q", "configuration after impact and relabel (nq), compute_reset"},
    {Field::kResetQd, "reset_qd", "velocity after impact and relabel (nv), compute_reset"},
    {Field::kContactAnchor, "contact_anchor_W", "where Baumgarte stabilisation holds each contact (3 x ncontact)"},
    {Field::kLinkR, "link_R_WL", "orientation of each link in the world (nlink x 3 x 3), compute_forward_kinematics"},
    {Field::kLinkP, "link_p_WL", "origin of each link in the world, m (nlink x 3)"},
    {Field::kLinkCom, "link_com_W", "centre of mass of each link in the world, m (nlink x 3)"},
    {Field::kLinkV, "link_v_W", "spatial velocity of each link [linear; angular] about the world origin (nlink x 6), compute_velocities"},
    {Field::kLinkComVel, "link_com_vel_W", "velocity of each link's centre of mass, m/s (nlink x 3)"},
    {Field::kDtauDq, "dtau_dq", "d tau / d q (nv x nv, q along integrate's tangent directions), compute_*_derivatives"},
    {Field::kDtauDv, "dtau_dv", "d tau / d qd (nv x nv), compute_inverse_dynamics_derivatives"},
    {Field::kDqddDq, "dqdd_dq", "d qdd / d q of the forward dynamics (nv x nv), compute_forward_dynamics_derivatives"},
    {Field::kDqddDv, "dqdd_dv", "d qdd / d qd (nv x nv)"},
    {Field::kDqddDtau, "dqdd_dtau", "d qdd / d tau = D^-1 (nv x nv)"},
    {Field::kDqdPlusDq, "dqd_plus_dq", "d qd+ / d q of the impact map (nv x nv), compute_impact_derivatives"},
    {Field::kDqdPlusDqdMinus, "dqd_plus_dqd_minus", "d qd+ / d qd- (nv x nv)"},
    {Field::kDlambdaDq, "dlambda_dq", "d lambda / d q of the contact forces (ncontact_row x nv), compute_constrained_dynamics_derivatives"},
    {Field::kDlambdaDv, "dlambda_dv", "d lambda / d qd (ncontact_row x nv)"},
    {Field::kDlambdaDtau, "dlambda_dtau", "d lambda / d tau (ncontact_row x nv)"},
    {Field::kContactDaDq, "contact_da_dq", "d(J qdd + dJ/dt qd) / d q of the held rows (ncontact_row x nv)"},
    {Field::kContactDaDv, "contact_da_dv", "d(J qdd + dJ/dt qd) / d qd of the held rows (ncontact_row x nv)"},
};
static_assert(std::size(kFields) == static_cast<std::size_t>(Field::kCount));

template <typename M>  // MatrixXd, Mat6X, Mat3X: column-major
py::array matrix_view(const M& x, const py::handle& owner) { return readonly_view(x.data(), x.rows(), x.cols(), owner); }
py::array vector_view(const Eigen::VectorXd& x, const py::handle& owner) { return readonly_view(x.data(), x.size(), -1, owner); }
// (nlink x rows x cols) over a std::vector of column-major fixed-size matrices
template <typename M>
py::array stacked_view(const std::vector<M>& items, const py::handle& owner) {
  constexpr auto s = static_cast<py::ssize_t>(sizeof(double));
  const auto n = static_cast<py::ssize_t>(items.size());
  const double* p = items.empty() ? nullptr : items.front().data();
  py::array a;
  if constexpr (M::ColsAtCompileTime == 1) {
    a = py::array(py::dtype::of<double>(), {n, py::ssize_t{M::RowsAtCompileTime}}, {s * M::SizeAtCompileTime, s}, p, owner);
  } else {
    a = py::array(py::dtype::of<double>(), {n, py::ssize_t{M::RowsAtCompileTime}, py::ssize_t{M::ColsAtCompileTime}},
                  {s * M::SizeAtCompileTime, s, s * M::RowsAtCompileTime}, p, owner);
  }
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

py::array readonly_view(const double* data, Eigen::Index rows, Eigen::Index cols, const py::handle& owner) {
  constexpr auto s = static_cast<py::ssize_t>(sizeof(double));
  py::array a = cols < 0 ? py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(rows)}, {s}, data, owner)
                         : py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)},
                                     {s, s * static_cast<py::ssize_t>(rows)}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

PyData::PyData(const Model& model) : data(std::make_shared<Data>(model)) {}

const py::object& PyData::view(Field f) {
  py::object& v = views[static_cast<std::size_t>(f)];
  if (v) return v;
  // the base: a capsule owning a reference to the Data, not to this wrapper
  auto* keep = new std::shared_ptr<Data>(data);
  const py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<Data>*>(p); });
  Data& d = *data;
  switch (f) {
    case Field::kD: v = matrix_view(d.D, owner); break;
    case Field::kC: v = matrix_view(d.C, owner); break;
    case Field::kCqd: v = vector_view(d.Cqd, owner); break;
    case Field::kG: v = vector_view(d.G, owner); break;
    case Field::kTau: v = vector_view(d.tau, owner); break;
    case Field::kQdd: v = vector_view(d.qdd, owner); break;
    case Field::kJ: v = matrix_view(d.J, owner); break;
    case Field::kJointS: v = matrix_view(d.joint_S_W, owner); break;
    case Field::kJointdS: v = matrix_view(d.joint_dS_W, owner); break;
    case Field::kP: v = matrix_view(d.P, owner); break;
    case Field::kPdot: v = matrix_view(d.Pdot, owner); break;
    case Field::kContactP: v = matrix_view(d.contact_p_W, owner); break;
    case Field::kContactV: v = matrix_view(d.contact_v_W, owner); break;
    case Field::kContactJ: v = matrix_view(d.contact_J, owner); break;
    case Field::kContactJdqd: v = vector_view(d.contact_Jdqd, owner); break;
    case Field::kContactForce: v = vector_view(d.contact_force, owner); break;
    case Field::kContactImpulse: v = vector_view(d.contact_impulse, owner); break;
    case Field::kQddDu: v = matrix_view(d.qdd_du, owner); break;
    case Field::kQdPlus: v = vector_view(d.qd_plus, owner); break;
    case Field::kContactVPlus: v = vector_view(d.contact_v_plus, owner); break;
    case Field::kResetQ: v = vector_view(d.reset_q, owner); break;
    case Field::kResetQd: v = vector_view(d.reset_qd, owner); break;
    case Field::kContactAnchor: v = matrix_view(d.contact_anchor_W, owner); break;
    case Field::kLinkR: v = stacked_view(d.link_R_WL, owner); break;
    case Field::kLinkP: v = stacked_view(d.link_p_WL, owner); break;
    case Field::kLinkCom: v = stacked_view(d.link_com_W, owner); break;
    case Field::kLinkV: v = stacked_view(d.link_v_W, owner); break;
    case Field::kLinkComVel: v = stacked_view(d.link_com_vel_W, owner); break;
    case Field::kDtauDq: v = matrix_view(d.dtau_dq, owner); break;
    case Field::kDtauDv: v = matrix_view(d.dtau_dv, owner); break;
    case Field::kDqddDq: v = matrix_view(d.dqdd_dq, owner); break;
    case Field::kDqddDv: v = matrix_view(d.dqdd_dv, owner); break;
    case Field::kDqddDtau: v = matrix_view(d.dqdd_dtau, owner); break;
    case Field::kDqdPlusDq: v = matrix_view(d.dqd_plus_dq, owner); break;
    case Field::kDqdPlusDqdMinus: v = matrix_view(d.dqd_plus_dqd_minus, owner); break;
    case Field::kDlambdaDq: v = matrix_view(d.dlambda_dq, owner); break;
    case Field::kDlambdaDv: v = matrix_view(d.dlambda_dv, owner); break;
    case Field::kDlambdaDtau: v = matrix_view(d.dlambda_dtau, owner); break;
    case Field::kContactDaDq: v = matrix_view(d.contact_da_dq, owner); break;
    case Field::kContactDaDv: v = matrix_view(d.contact_da_dv, owner); break;
    case Field::kCount: break;
  }
  return v;
}

void report_not_finite(const char* function, const char* argument, const VecIn& v) {
  Eigen::Index k = 0;
  while (k < v.size() && std::isfinite(v[k])) ++k;
  throw ArgumentError(fmt::format("{}: {}[{}] is {}; the inputs must be finite numbers", function, argument, k, k < v.size() ? v[k] : 0.0));
}

void check_fits(const char* function, const Model& model, const PyData& data) {
  // the sizes Data was made with, read off its arrays
  const Data& d = *data.data;
  const auto nq = d.reset_q.size(), nv = d.D.rows(), ncontact_row = d.contact_J.rows();
  const auto nlink = static_cast<Eigen::Index>(d.link_R_WL.size());
  if (nq != model.nq || nv != model.nv || nlink != model.nlink || ncontact_row != model.ncontact_row) {
    throw ArgumentError(fmt::format("{}: data was made for another model (nq {}, nv {}, {} links, {} contact rows; {} has {}, {}, {}, "
                                    "{}): make it with eom.Data(model)",
                                    function, nq, nv, nlink, ncontact_row, model.name, model.nq, model.nv, model.nlink,
                                    model.ncontact_row));
  }
}

void bind_data(py::module_& m) {
  py::class_<PyData> data(m, "Data", R"(The workspace the algorithms write into (C++ eom::Data), made once per model.

Its arrays (data.D, data.tau, data.qdd, ...) are read-only NumPy views of
its own memory, and the algorithms return them: no copy is made, and the
next call overwrites them in place. Use .copy() to keep a result. Data made
before eom.add_contact changed the model must be made again.)");
  data.def(py::init<const Model&>(), py::arg("model"))
      .def_property_readonly("T", [](const PyData& d) { return d.data->T; }, "kinetic energy, J (compute_kinetic_energy)")
      .def_property_readonly("U", [](const PyData& d) { return d.data->U; }, "potential energy, J (compute_potential_energy)")
      .def("__repr__", [](const PyData& d) {
        return fmt::format("<eom.Data for nq={}, nv={}, {} links>", d.data->reset_q.size(), d.data->D.rows(), d.data->link_R_WL.size());
      });
  for (const FieldInfo& f : kFields) {
    const Field field = f.field;
    data.def_property_readonly(f.name, [field](PyData& d) { return d.view(field); }, f.doc);
  }
}

}  // namespace eom::python
