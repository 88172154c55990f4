#include "eom/simulation/periodic_gait.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <Eigen/QR>
#include <fmt/format.h>

#include "eom/algorithm/eigenvalues.hpp"
#include "eom/core/check.hpp"
#include "eom/simulation/step_metrics.hpp"

namespace eom {
namespace {

// rows of the domain's held contacts in the stacked contact quantities
std::vector<int> held_rows(const Model& model, ContactSet held) {
  std::vector<int> rows;
  for (int c = 0; c < model.ncontact; ++c) {
    if (!held.contains(c)) continue;
    for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) rows.push_back(model.contact_row[c] + r);
  }
  return rows;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& J, const std::vector<int>& cols) {
  Eigen::MatrixXd out(J.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = J.col(cols[k]);
  return out;
}

}  // namespace

PoincareSection poincare_section(const HybridSystem& system, int domain, const Eigen::VectorXd& q) {
  const Model& model = system.model;
  PoincareSection s;
  s.domain = domain;
  Data data(model);
  compute_contact_kinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  const std::vector<int> rows = held_rows(model, system.domains[static_cast<std::size_t>(domain)].contacts);
  Eigen::MatrixXd J(static_cast<Eigen::Index>(rows.size()), model.nv);
  for (std::size_t r = 0; r < rows.size(); ++r) J.row(static_cast<Eigen::Index>(r)) = data.contact_J.row(rows[r]);
  // sliding coordinates first (a floating planar hip's x, y), then the rest:
  // each joins the dependent ones when it adds to their rank
  std::vector<int> order;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < model.nlink; ++i) {
      const bool prismatic = model.joint_type[i] == JointType::kPrismatic;
      if (model.joint_q_index[i] >= 0 && prismatic == (pass == 0)) order.push_back(model.joint_q_index[i]);
    }
  }
  Eigen::Index rank = 0;
  for (const int k : order) {
    std::vector<int> trial = s.dependent;
    trial.push_back(k);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(columns(J, trial));
    lu.setThreshold(1e-9);
    if (static_cast<Eigen::Index>(s.dependent.size()) < J.rows() && lu.rank() > rank) {
      s.dependent = trial;
      rank = lu.rank();
    } else {
      s.independent.push_back(k);
    }
  }
  std::sort(s.independent.begin(), s.independent.end());
  if (rank < J.rows()) throw ArgumentError("poincare_section: the held contacts' rows are dependent at this state");
  return s;
}

void section_state(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                   const Eigen::VectorXd& q_guess, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const Model& model = system.model;
  const auto ni = static_cast<Eigen::Index>(section.independent.size());
  q = q_guess;
  qd = Eigen::VectorXd::Zero(model.nv);
  for (Eigen::Index k = 0; k < ni; ++k) {
    q[section.independent[static_cast<std::size_t>(k)]] = z[k];
    qd[section.independent[static_cast<std::size_t>(k)]] = z[ni + k];
  }
  const std::vector<int> rows = held_rows(model, system.domains[static_cast<std::size_t>(section.domain)].contacts);
  const auto m = static_cast<Eigen::Index>(rows.size());
  if (m == 0) return;  // nothing held: every coordinate is free
  Data data(model);
  // targets: where the held contacts are at the guess, moved so that the first sits at the ground's origin
  compute_contact_kinematics(model, data, q_guess, Eigen::VectorXd::Zero(model.nv));
  Eigen::VectorXd target(m);
  const int first = first_contact(model, system.domains[static_cast<std::size_t>(section.domain)].contacts);
  const Vec3<double> shift = system.ground.point - data.contact_p_W.col(first);
  {
    Eigen::Index r = 0;
    for (int c = 0; c < model.ncontact; ++c) {
      if (!system.domains[static_cast<std::size_t>(section.domain)].contacts.contains(c)) continue;
      for (int a = 0; a < contact_dim(model.contact_type[c]); ++a) target[r++] = data.contact_p_W(a, c) + shift[a];
    }
  }
  const auto position_residual = [&](const Eigen::VectorXd& qq, Eigen::VectorXd& res) {
    compute_contact_kinematics(model, data, qq, Eigen::VectorXd::Zero(model.nv));
    Eigen::Index r = 0;
    for (int c = 0; c < model.ncontact; ++c) {
      if (!system.domains[static_cast<std::size_t>(section.domain)].contacts.contains(c)) continue;
      for (int a = 0; a < contact_dim(model.contact_type[c]); ++a, ++r) res[r] = data.contact_p_W(a, c) - target[r];
    }
  };
  Eigen::VectorXd res(m);
  for (int it = 0; it < 30; ++it) {
    position_residual(q, res);
    if (res.norm() < 1e-14) break;
    Eigen::MatrixXd J(m, model.nv);
    for (Eigen::Index r = 0; r < m; ++r) J.row(r) = data.contact_J.row(rows[static_cast<std::size_t>(r)]);
    const Eigen::VectorXd step = columns(J, section.dependent).fullPivLu().solve(-res);
    for (std::size_t k = 0; k < section.dependent.size(); ++k) q[section.dependent[k]] += step[static_cast<Eigen::Index>(k)];
  }
  // rates: the held contacts at rest
  compute_contact_kinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  Eigen::MatrixXd J(m, model.nv);
  for (Eigen::Index r = 0; r < m; ++r) J.row(r) = data.contact_J.row(rows[static_cast<std::size_t>(r)]);
  Eigen::VectorXd qd_ind(ni);
  for (Eigen::Index k = 0; k < ni; ++k) qd_ind[k] = z[ni + k];
  const Eigen::VectorXd rates = columns(J, section.dependent).fullPivLu().solve(-columns(J, section.independent) * qd_ind);
  for (std::size_t k = 0; k < section.dependent.size(); ++k) qd[section.dependent[k]] = rates[static_cast<Eigen::Index>(k)];
}

Eigen::VectorXd poincare_map(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& q_guess, const GaitOptions& options, double* period, double* step_length) {
  Eigen::VectorXd q, qd;
  section_state(system, section, z, q_guess, q, qd);
  SimulationOptions sim;
  sim.t_final = options.max_step_time;
  sim.max_events = 1;
  sim.sample_dt = options.max_step_time;  // no samples needed
  sim.integrator.rtol = 1e-11;
  sim.integrator.atol = 1e-12;
  sim.step_budget = options.max_integrator_steps;
  const HybridTrajectory traj = simulate(system, section.domain, q, qd, sim);
  if (traj.events.empty()) {
    throw GaitError(traj.end == RunEnd::kIntegratorBudget
                        ? fmt::format("the step from this state does not end within {} integrator steps (t = {:.6g} s; GaitOptions::max_integrator_steps)",
                                      options.max_integrator_steps, traj.t_final)
                        : fmt::format("the step from this state never ends: no guard fired within {:.6g} s", options.max_step_time));
  }
  const HybridEvent& e = traj.events.front();
  if (e.to != section.domain) throw GaitError("the step ends in another domain than it started: a multi-domain gait");
  if (period != nullptr) *period = e.t;
  if (step_length != nullptr) *step_length = eom::step_length(system, e);
  const auto ni = static_cast<Eigen::Index>(section.independent.size());
  Eigen::VectorXd out(2 * ni);
  for (Eigen::Index k = 0; k < ni; ++k) {
    out[k] = e.q_after[section.independent[static_cast<std::size_t>(k)]];
    out[ni + k] = e.qd_after[section.independent[static_cast<std::size_t>(k)]];
  }
  return out;
}

Eigen::MatrixXd poincare_jacobian(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                                  const Eigen::VectorXd& q_guess, double h, const GaitOptions& options) {
  Eigen::MatrixXd DP(z.size(), z.size());
  for (Eigen::Index k = 0; k < z.size(); ++k) {
    Eigen::VectorXd a = z, b = z;
    a[k] += h;
    b[k] -= h;
    DP.col(k) = (poincare_map(system, section, a, q_guess, options) - poincare_map(system, section, b, q_guess, options)) / (2 * h);
  }
  return DP;
}

namespace {

// One step of the orbit from z, sampled, with the system's checks: its
// contact forces and clearance, and what it breaks.
void check_orbit(const HybridSystem& system, PeriodicGait& g, const GaitOptions& options) {
  SimulationOptions sim;
  sim.t_final = options.max_step_time;
  sim.max_events = 1;
  sim.sample_dt = g.period > 0 ? g.period / 400 : options.max_step_time;
  sim.integrator.rtol = 1e-11;
  sim.integrator.atol = 1e-12;
  sim.step_budget = options.max_integrator_steps;
  // the whole step under `warn`, so that a failure is reported at its worst,
  // then refused if its check's policy is `error`
  HybridSystem watched = system;
  for (const std::string& name : PhysicalChecks::names()) {
    if (*watched.checks.policy(name) == CheckPolicy::kError) *watched.checks.policy(name) = CheckPolicy::kWarn;
  }
  HybridTrajectory traj;
  try {
    traj = simulate(watched, g.section.domain, g.q, g.qd, sim);
  } catch (const PhysicsError& e) {  // not expected: every check warns
    throw GaitError(std::string("the periodic orbit found is not physical: ") + e.what());
  }
  for (const CheckViolation& v : traj.warnings) {
    if (*system.checks.policy(v.check) == CheckPolicy::kError) {
      throw GaitError(fmt::format("the periodic orbit found (period {:.6g} s, spectral radius {:.4g}) is not physical; from the start of its "
                                  "step: {}",
                                  g.period, g.spectral_radius, v.message));
    }
  }
  const std::vector<StepMetrics> m = step_metrics(system, traj);
  if (!m.empty()) {
    g.min_normal_force = m.front().min_normal_force;
    g.max_friction_ratio = m.front().max_friction_ratio;
    g.min_clearance = m.front().min_clearance;
  }
  g.violations = traj.warnings;
}

}  // namespace

PeriodicGait find_periodic_gait(const HybridSystem& checked_system, int domain, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                                const GaitOptions& options) {
  // Newton's iterates need not be physical; the orbit it finds must be
  HybridSystem system = checked_system;
  system.checks.set_all(CheckPolicy::kOff);
  PeriodicGait g;
  g.section = poincare_section(system, domain, q0);
  const auto ni = static_cast<Eigen::Index>(g.section.independent.size());
  Eigen::VectorXd z(2 * ni);
  for (Eigen::Index k = 0; k < ni; ++k) {
    z[k] = q0[g.section.independent[static_cast<std::size_t>(k)]];
    z[ni + k] = qd0[g.section.independent[static_cast<std::size_t>(k)]];
  }
  // Newton's method on r(z) = P(z) - z with a finite-difference Jacobian at
  // the start and Broyden's rank-one updates after (each iteration then costs
  // one step of the map, not 2 dim(z) + 1); a fresh Jacobian whenever the
  // damped step stops reducing the residual.
  const auto n = z.size();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r = poincare_map(system, g.section, z, q0, options) - z;
  double residual = r.norm();
  Eigen::MatrixXd A;
  bool fresh = false;
  for (g.iterations = 0; g.iterations < options.max_iterations; ++g.iterations) {
    g.residuals.push_back(residual);
    if (options.progress) options.progress(g.iterations, residual);
    if (residual < options.tolerance) break;
    if (A.size() == 0) {
      A = poincare_jacobian(system, g.section, z, q0, options.fd_step, options) - I;
      fresh = true;
    }
    Eigen::VectorXd step = A.completeOrthogonalDecomposition().solve(-r);
    // damped: halve the step while it does not reduce the residual (or falls)
    Eigen::VectorXd r_trial;
    bool better = false;
    for (int halving = 0; halving < 12 && !better; ++halving) {
      try {
        const Eigen::VectorXd trial = z + step;
        r_trial = poincare_map(system, g.section, trial, q0, options) - trial;
        better = r_trial.norm() < residual;
      } catch (const GaitError&) {  // the trial step falls or never ends
      } catch (const PhysicsError&) {
      } catch (const IntegrationError&) {
      } catch (const ArgumentError&) {  // a trial that maps off the guard, a singular decoupling matrix
      }
      if (!better) step /= 2;
    }
    if (!better && !fresh) {
      A.resize(0, 0);  // Broyden's Jacobian led astray: difference again, same point
      continue;
    }
    if (!better) break;  // even a fresh Jacobian finds no descent
    // Broyden: A + (dr - A dz) dz^T / dz^T dz
    const Eigen::VectorXd dr = r_trial - r;
    A += (dr - A * step) * step.transpose() / step.squaredNorm();
    fresh = false;
    z += step;
    r = r_trial;
    residual = r.norm();
  }
  if (!(residual < options.tolerance)) {
    throw GaitError(fmt::format("no periodic gait found: Newton's method stopped at |P(z) - z| = {:.3g} after {} iterations "
                                    "(start nearer a gait)",
                                    residual, g.iterations));
  }
  g.z = z;
  section_state(system, g.section, z, q0, g.q, g.qd);
  poincare_map(system, g.section, z, q0, options, &g.period, &g.step_length);
  g.speed = g.period > 0 ? g.step_length / g.period : 0;
  g.jacobian = poincare_jacobian(system, g.section, z, q0, options.fd_step, options);
  g.eigenvalues = eom::eigenvalues(g.jacobian);
  g.spectral_radius = g.eigenvalues.size() > 0 ? g.eigenvalues.cwiseAbs().maxCoeff() : 0.0;
  check_orbit(checked_system, g, options);
  g.stable = g.spectral_radius < 1 && g.violations.empty();
  return g;
}

GaitAgreement compare_with_record(const PeriodicGait& gait, const GaitRecord& record, double tolerance) {
  GaitAgreement a;
  if (record.q.size() != gait.q.size() || record.qd.size() != gait.qd.size())
    throw ArgumentError(fmt::format("compare_with_record: the record's state has {} + {} coordinates, the gait's {} + {}", record.q.size(),
                                    record.qd.size(), gait.q.size(), gait.qd.size()));
  // the record's fixed point on the gait's section
  Eigen::VectorXd z(gait.z.size());
  const auto& ind = gait.section.independent;
  for (std::size_t k = 0; k < ind.size(); ++k) {
    z[static_cast<Eigen::Index>(k)] = record.q[ind[k]];
    z[static_cast<Eigen::Index>(k + ind.size())] = record.qd[ind[k]];
  }
  a.period_error = std::abs(gait.period - record.period) / record.period;
  a.fixed_point_error = z.size() == 0 ? 0.0 : (gait.z - z).cwiseAbs().maxCoeff() / std::max(z.cwiseAbs().maxCoeff(), 1e-300);
  a.agrees = a.period_error <= tolerance && a.fixed_point_error <= tolerance;
  if (a.agrees) {
    a.explanation = fmt::format("agrees with it to {:.0e}", tolerance);
  } else if (record.fitted) {
    a.explanation = fmt::format(
        "differs by more than {:.0e}: the controller is a Bezier fit of the optimum; hzd: {{as: variables}} makes the optimum a gait of "
        "the controller itself",
        tolerance);
  } else if (record.intervals > 0) {
    // the optimum satisfies the dynamics at its collocation points only; the
    // controller's orbit satisfies them everywhere: the difference is the
    // transcription's error, which falls as the mesh is refined
    a.explanation = fmt::format(
        "differs by more than {:.0e}: the optimum satisfies the dynamics and its virtual constraints only at the collocation points of its {} intervals, "
        "this orbit everywhere; more intervals (optimize: intervals) bring them together",
        tolerance, record.intervals);
  } else {
    a.explanation = fmt::format("differs by more than {:.0e}", tolerance);
  }
  return a;
}

}  // namespace eom
