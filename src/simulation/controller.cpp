#include "eom/simulation/controller.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "eom/core/check.hpp"

namespace eom {

namespace {
constexpr std::pair<Controller::Kind, const char*> kKindNames[] = {
    {Controller::Kind::kPassive, "passive"}, {Controller::Kind::kPd, "pd"},
    {Controller::Kind::kTorque, "torque"},   {Controller::Kind::kHzd, "hzd"}};
}  // namespace

const char* controller_kind_name(Controller::Kind kind) {
  for (const auto& [k, name] : kKindNames) {
    if (k == kind) return name;
  }
  return "passive";
}

bool controller_kind_from_name(const std::string& name, Controller::Kind& kind) {
  for (const auto& [k, n] : kKindNames) {
    if (name == n) {
      kind = k;
      return true;
    }
  }
  return false;
}

ControllerWorkspace::ControllerWorkspace(const Model& model, const Controller& c) {
  const int n = model.nv, nu = model.nu;
  const ExpressionProgram& p = c.kind == Controller::Kind::kTorque ? c.torque : c.virtual_constraints;
  inputs.setZero(p.num_inputs());
  outputs.setZero(p.num_outputs());
  work.setZero(p.workspace_size());
  y.setZero(nu);
  ydot.setZero(nu);
  kappa.setZero(nu);
  v.setZero(nu);
  H.setZero(nu, n);
  decoupling.setZero(nu, nu);
  a0.setZero(n);
  zero_input.setZero(nu);
  actuated_rate.setZero(nu);
  qdd.setZero(n);
  force.setZero(model.ncontact_row);
  lu = Eigen::PartialPivLU<Eigen::MatrixXd>(nu);
}

namespace {

void hzd_inputs(const Model& model, Data& data, const Controller& c, const VecRef<double>& q, const VecRef<double>& qd,
                double t, ContactSet contacts, const ConstraintOptions& options, ControllerWorkspace& w, VecX<double>& u) {
  const int n = model.nv, nu = model.nu;
  w.inputs.head(n) = q;
  w.inputs.tail(n) = qd;
  c.virtual_constraints.evaluate(w.inputs.data(), w.outputs.data(), w.work.data());
  w.y = w.outputs.head(nu);
  for (int i = 0; i < nu; ++i) w.H.row(i) = w.outputs.segment(nu + i * n, n).transpose();
  w.kappa = w.outputs.segment(nu + nu * n, nu);
  w.theta = w.outputs[2 * nu + nu * n];
  w.ydot.noalias() = w.H * qd;

  // qdd = a0 + A u: the constrained dynamics are affine in u
  w.a0 = compute_constrained_dynamics(model, data, q, qd, w.zero_input, contacts, options);
  w.decoupling.noalias() = w.H * compute_constrained_input_response(model, data, contacts);  // L_g L_f h
  w.lu.compute(w.decoupling);
  // the pivots' spread: a cheap, allocation-free stand-in for the condition number
  const auto pivots = w.lu.matrixLU().diagonal().cwiseAbs();
  const double rcond = pivots.minCoeff() / std::max(pivots.maxCoeff(), 1e-300);
  if (!(rcond > 1e-12)) {
    throw ArgumentError(fmt::format("hzd: the decoupling matrix L_g L_f h is singular (rcond {:.2g}) at t = {:.9g}, q = [{:.6g}], "
                                    "theta = {:.6g}: the inputs cannot move the virtual constraints there",
                                    rcond, t, fmt::join(q.data(), q.data() + q.size(), ", "), w.theta));
  }
  const double e = c.epsilon;
  w.v = -(c.hzd_kp / (e * e)) * w.y - (c.hzd_kd / e) * w.ydot;
  w.v.noalias() -= w.H * w.a0;  // - L_f^2 h
  w.v -= w.kappa;
  u = w.lu.solve(w.v);
}

}  // namespace

void compute_controller_inputs(const Model& model, Data& data, const Controller& c, double t, const VecRef<double>& q,
                               const VecRef<double>& qd, ContactSet contacts, const ConstraintOptions& options,
                               ControllerWorkspace& w, VecX<double>& u) {
  w.qdd_valid = false;
  switch (c.kind) {
    case Controller::Kind::kPassive:
      u.setZero();
      return;
    case Controller::Kind::kPd:
      // the actuated quantities B^T q (exactly them for affine inputs, up to a constant in the reference)
      u.noalias() = model.input_matrix.transpose() * q;
      u = c.kp.cwiseProduct(c.reference - u);
      w.actuated_rate.noalias() = model.input_matrix.transpose() * qd;
      u -= c.kd.cwiseProduct(w.actuated_rate);
      break;
    case Controller::Kind::kTorque:
      w.inputs[0] = t;
      w.inputs.segment(1, model.nq) = q;
      w.inputs.tail(model.nv) = qd;
      c.torque.evaluate(w.inputs.data(), u.data(), w.work.data());
      break;
    case Controller::Kind::kHzd:
      hzd_inputs(model, data, c, q, qd, t, contacts, options, w, u);
      break;
  }
  for (int i = 0; i < c.torque_limit.size(); ++i) {
    const double limit = c.torque_limit[i];
    if (std::abs(u[i]) > limit) {
      u[i] = std::copysign(limit, u[i]);
    }
  }
  if (c.kind == Controller::Kind::kHzd) {
    w.qdd = w.a0;
    w.qdd.noalias() += data.qdd_du * u;  // dqdd/du from hzd_inputs, still in data
    w.force = data.contact_force;        // lambda at u = 0, from the same solve
    w.force.noalias() += data.contact_force_du * u;
    w.qdd_valid = true;
  }
  for (int i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u[i])) {
      // what overflowed, where a gain can: the gains as the law uses them
      std::string gains;
      if (c.kind == Controller::Kind::kHzd) {
        gains = fmt::format(" (hzd gains kp/epsilon^2 = {:.3g}, kd/epsilon = {:.3g})", c.hzd_kp / (c.epsilon * c.epsilon), c.hzd_kd / c.epsilon);
      } else if (c.kind == Controller::Kind::kPd) {
        gains = fmt::format(" (pd gains kp = {:.3g}, kd = {:.3g})", c.kp[i], c.kd[i]);
      }
      throw ArgumentError(fmt::format("controller: input {} is not finite at t = {:.9g}{}", model.input_name[static_cast<std::size_t>(i)], t, gains));
    }
  }
}

}  // namespace eom
