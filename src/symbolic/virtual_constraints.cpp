#include "eom/symbolic/virtual_constraints.hpp"

#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/symbolic/exact_numbers.hpp"
#include "eom/symbolic/compile_program.hpp"

namespace eom {

namespace {

// Bernstein form: sum_k alpha_k C(M, k) s^k (1 - s)^(M - k), in doubles:
// the exact rationals of 53-bit numbers raised to the degree (2^-52 to the
// 21st) leave a double's range once GiNaC combines them (a degree-21 curve
// compiled to constants of 1e-308 and beyond)
GiNaC::ex bezier(const Eigen::VectorXd& alpha, const GiNaC::ex& s) {
  const int m = static_cast<int>(alpha.size()) - 1;
  GiNaC::ex b = 0;
  for (int k = 0; k <= m; ++k) {
    b += GiNaC::numeric(alpha[k]) * GiNaC::binomial(GiNaC::numeric(m), GiNaC::numeric(k)) * GiNaC::pow(s, k) * GiNaC::pow(1 - s, m - k);
  }
  return b;
}

std::vector<GiNaC::symbol> concat(std::vector<GiNaC::symbol> a, const std::vector<GiNaC::symbol>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

std::vector<GiNaC::ex> VirtualConstraints::desired_of_q() const {
  std::vector<GiNaC::ex> hd;
  if (alpha.size() > 0) {
    const GiNaC::ex s = (phase - GiNaC::numeric(theta_plus)) * GiNaC::numeric(1 / (theta_minus - theta_plus));
    for (int i = 0; i < alpha.rows(); ++i) hd.push_back(bezier(alpha.row(i).transpose(), s));
  } else {
    for (const GiNaC::ex& e : desired) hd.push_back(e.subs(theta == phase));
  }
  return hd;
}

ExpressionProgram compile_virtual_constraints(const VirtualConstraints& vc) {
  const int nu = static_cast<int>(vc.actuated.size()), nv = static_cast<int>(vc.q.size());
  const std::vector<GiNaC::ex> hd = vc.desired_of_q();
  if (static_cast<int>(hd.size()) != nu) throw ArgumentError("hzd: the desired values need one row per output");
  std::vector<GiNaC::ex> out(static_cast<std::size_t>(nu * (nv + 2) + 1));
  for (int i = 0; i < nu; ++i) {
    const GiNaC::ex y = vc.actuated[static_cast<std::size_t>(i)] - hd[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(i)] = y;
    GiNaC::ex kappa = 0;  // qd' (d2y/dq2) qd
    for (int j = 0; j < nv; ++j) {
      const GiNaC::ex dy = y.diff(vc.q[static_cast<std::size_t>(j)]);
      out[static_cast<std::size_t>(nu + i * nv + j)] = dy;
      for (int k = 0; k < nv; ++k) {
        kappa += dy.diff(vc.q[static_cast<std::size_t>(k)]) * vc.qd[static_cast<std::size_t>(j)] * vc.qd[static_cast<std::size_t>(k)];
      }
    }
    out[static_cast<std::size_t>(nu + nu * nv + i)] = kappa;
  }
  out.back() = vc.phase;
  return compile_program(out, concat(vc.q, vc.qd));
}

ImpactInvariance make_impact_invariant(VirtualConstraints& vc, const HybridSystem& system, int transition,
                                       const Eigen::VectorXd& q_guess) {
  const Model& model = system.model;
  const int n = model.nv, nu = static_cast<int>(vc.actuated.size()), m = static_cast<int>(vc.alpha.cols()) - 1;
  if (vc.alpha.size() == 0 || m < 3) throw ArgumentError("hzd: impact invariance needs Bezier polynomials of degree 3 or more");
  if (transition < 0 || transition >= static_cast<int>(system.transitions.size())) throw ArgumentError("hzd: no such transition");
  const Transition& tr = system.transitions[static_cast<std::size_t>(transition)];
  const ContactSet held = system.domains[static_cast<std::size_t>(tr.from)].contacts;
  std::vector<int> rows;  // the held contacts' rows in data.contact_J
  for (int c = 0; c < model.ncontact; ++c) {
    if (!held.contains(c)) continue;
    for (int r = 0; r < contact_dim(model.contact_type[static_cast<std::size_t>(c)]); ++r) rows.push_back(model.contact_row[static_cast<std::size_t>(c)] + r);
  }
  const int nrow = static_cast<int>(rows.size());
  if (nu + 1 + nrow != n || model.nq != n) {
    throw ArgumentError(fmt::format("hzd: impact invariance needs one degree of underactuation: {} outputs + the phase + {} held "
                                    "contact rows = {}, not the model's {} velocities",
                                    nu, nrow, nu + 1 + nrow, n));
  }

  // h0, dh0/dq, theta, dtheta/dq at q
  std::vector<GiNaC::ex> shape;
  for (const GiNaC::ex& h : vc.actuated) shape.push_back(h);
  for (const GiNaC::ex& h : vc.actuated) {
    for (const GiNaC::symbol& s : vc.q) shape.push_back(h.diff(s));
  }
  shape.push_back(vc.phase);
  for (const GiNaC::symbol& s : vc.q) shape.push_back(vc.phase.diff(s));
  const ExpressionProgram program = compile_program(shape, vc.q);
  Eigen::VectorXd values(program.num_outputs()), work(program.workspace_size());
  Eigen::VectorXd h0(nu), theta_grad(n);
  Eigen::MatrixXd H0(nu, n);
  double theta = 0;
  const auto evaluate = [&](const Eigen::VectorXd& q) {
    program.evaluate(q.data(), values.data(), work.data());
    h0 = values.head(nu);
    for (int i = 0; i < nu; ++i) H0.row(i) = values.segment(nu + i * n, n).transpose();
    theta = values[nu + nu * n];
    theta_grad = values.tail(n);
  };

  Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  // the stance contacts' held rows: position and Jacobian
  Eigen::VectorXd p_held(nrow);
  Eigen::MatrixXd J_held(nrow, n);
  const auto held_rows = [&](const Eigen::VectorXd& q) {
    compute_contact_kinematics(model, data, q, zero);
    for (int r = 0; r < nrow; ++r) {
      const int row = rows[static_cast<std::size_t>(r)];
      const int c = model.contact_of_row(row);
      const int axis = row - model.contact_row[static_cast<std::size_t>(c)];
      p_held[r] = data.contact_p_W(axis, c) - system.ground.point[axis];
      J_held.row(r) = data.contact_J.row(row);
    }
  };

  // q-: h0(q) = alpha_M, theta(q) = theta-, held contacts at the ground's point (Newton)
  ImpactInvariance out;
  Eigen::VectorXd q = q_guess.size() == n ? q_guess : zero;
  Eigen::VectorXd F(n);
  Eigen::MatrixXd JF(n, n);
  const Eigen::VectorXd alpha_end = vc.alpha.col(m);
  double residual = 0;
  for (int it = 0; it < 50; ++it) {
    evaluate(q);
    held_rows(q);
    F << h0 - alpha_end, theta - vc.theta_minus, p_held;
    JF << H0, theta_grad.transpose(), J_held;
    residual = F.norm();
    if (residual < 1e-13) break;
    q -= Eigen::FullPivLU<Eigen::MatrixXd>(JF).solve(F);
  }
  if (!(residual < 1e-10)) {
    throw ArgumentError(fmt::format("hzd: no configuration ends the step (outputs at the last Bezier coefficients, phase {:.6g}, "
                                    "held contacts on the ground): Newton's residual {:.3g}",
                                    vc.theta_minus, residual));
  }
  out.q_minus = q;
  const int strike = striking_contact(model, tr);
  if (strike >= 0) {
    compute_forward_kinematics(model, data, q);
    out.guard_height = system.ground.height_of(contact_point_W(model, data, strike));
    if (std::abs(out.guard_height) > 1e-6) {
      throw ArgumentError(fmt::format("hzd: at the end of the step (phase {:.6g}) contact '{}' is {:.3g} m {} the ground: the last "
                                      "Bezier coefficients must put the striking point on it",
                                      vc.theta_minus, model.contact_name[static_cast<std::size_t>(strike)], std::abs(out.guard_height),
                                      out.guard_height > 0 ? "above" : "below"));
    }
  }

  // theta+ and alpha_0 from the relabelled configuration
  Eigen::VectorXd q_plus, unused;
  if (tr.relabel) {
    apply_relabel(model, out.q_minus, zero, q_plus, unused);
  } else {
    q_plus = out.q_minus;
  }
  evaluate(q_plus);
  const double theta_plus = theta;
  if (!(std::abs(vc.theta_minus - theta_plus) > 1e-9)) throw ArgumentError("hzd: the phase does not advance over a step (theta+ = theta-)");
  const Eigen::VectorXd alpha0 = h0;

  // qd- on the zero dynamics: ydot = 0, thetadot = 1, held contacts still
  evaluate(out.q_minus);
  held_rows(out.q_minus);
  const Eigen::VectorXd slope = m * (vc.alpha.col(m) - vc.alpha.col(m - 1)) / (vc.theta_minus - theta_plus);  // dh_d/dtheta at theta-
  JF << H0 - slope * theta_grad.transpose(), theta_grad.transpose(), J_held;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  rhs[nu] = 1;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(JF);
  if (lu.rank() < n) throw ArgumentError("hzd: the outputs, the phase and the held contacts do not fix the velocity at the end of the step");
  out.qd_minus = lu.solve(rhs);

  // the impact, the relabelling, and alpha_1 so that ydot+ = 0
  const ContactSet closed = ContactSet::from_bits(held.bits() & ~tr.releasing.bits()) | tr.arriving;
  compute_reset(model, data, out.q_minus, out.qd_minus, closed, {tr.restitution});
  out.q_plus = data.reset_q;
  out.qd_plus = data.reset_qd;
  evaluate(out.q_plus);
  const double theta_rate = theta_grad.dot(out.qd_plus);
  if (!(theta_rate * (vc.theta_minus - theta_plus) > 1e-9)) {
    throw ArgumentError(fmt::format("hzd: after the impact the phase moves backwards (rate {:.3g} per unit rate before): "
                                    "it cannot parametrise the next step",
                                    theta_rate));
  }
  vc.theta_plus = theta_plus;
  vc.alpha.col(0) = alpha0;
  vc.alpha.col(1) = alpha0 + (vc.theta_minus - theta_plus) / m * (H0 * out.qd_plus) / theta_rate;
  return out;
}

}  // namespace eom
