// The guess of a gait from the file's own controllers: one simulated cycle.
#include <fmt/format.h>

#include "eom/core/check.hpp"
#include "eom/optimization/gait_problem.hpp"

namespace eom {

GaitGuess simulation_guess(const GaitProblem& problem, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, SimulationOptions options) {
  const HybridSystem& s = problem.system;
  const Model& m = s.model;
  detail::check_size("simulation_guess", "q0", q0.size(), "nq", m.nq);
  detail::check_size("simulation_guess", "qd0", qd0.size(), "nv", m.nv);
  const int phases = static_cast<int>(problem.phases.size());
  options.max_events = phases;
  // at least 40 samples a phase: the duration bounds say how long one may be
  double longest = 0;
  for (const GaitPhase& p : problem.phases) longest = std::max(longest, std::isfinite(p.duration_max) ? p.duration_max : 0.0);
  if (longest > 0) options.sample_dt = std::min(options.sample_dt, longest / 40);
  const int domain0 = problem.phases.front().domain;
  const HybridTrajectory run = simulate(s, domain0, q0, qd0, options);
  if (static_cast<int>(run.events.size()) < phases) {
    throw ArgumentError(fmt::format("optimize: guess simulation: the system run from its initial state had {} of the cycle's {} impacts "
                                    "by t = {:.4g} s ({}): it does not walk from there; give a guess: {{start, end}}",
                                    run.events.size(), phases, run.t_final, run.end_message));
  }
  GaitGuess guess;
  double t_start = 0;
  Eigen::VectorXd q_start = q0, qd_start = qd0;
  for (int p = 0; p < phases; ++p) {
    const HybridEvent& e = run.events[static_cast<std::size_t>(p)];
    const GaitPhase& ph = problem.phases[static_cast<std::size_t>(p)];
    if (e.transition != ph.transition) {
      throw ArgumentError(fmt::format("optimize: guess simulation: impact {} of the run was transition {} ({} to {}), the cycle's phase {} "
                                      "ends with transition {}",
                                      p + 1, e.transition, s.domains[static_cast<std::size_t>(e.from)].name,
                                      s.domains[static_cast<std::size_t>(e.to)].name, p + 1, ph.transition));
    }
    std::vector<std::size_t> inside;  // the samples strictly between the phase's start and its impact
    for (std::size_t k = 0; k < run.t.size(); ++k) {
      if (run.t[k] > t_start + 1e-12 && run.t[k] < e.t - 1e-12 && run.domain[k] == ph.domain) inside.push_back(k);
    }
    const Eigen::Index S = static_cast<Eigen::Index>(inside.size()) + 2;
    PhaseTrajectory t;
    t.duration = e.t - t_start;
    t.t.resize(S);
    t.q.resize(m.nq, S), t.qd.resize(m.nv, S), t.u.resize(m.nu, S);
    t.t[0] = 0, t.q.col(0) = q_start, t.qd.col(0) = qd_start;
    for (Eigen::Index j = 1; j + 1 < S; ++j) {
      const std::size_t k = inside[static_cast<std::size_t>(j - 1)];
      t.t[j] = run.t[k] - t_start, t.q.col(j) = run.q[k], t.qd.col(j) = run.qd[k], t.u.col(j) = run.u[k];
    }
    t.t[S - 1] = t.duration, t.q.col(S - 1) = e.q, t.qd.col(S - 1) = e.qd_minus;
    // the inputs at the ends: the nearest sample's (the controller's value there)
    t.u.col(0) = S > 2 ? Eigen::VectorXd(t.u.col(1)) : Eigen::VectorXd::Zero(m.nu);
    t.u.col(S - 1) = S > 2 ? Eigen::VectorXd(t.u.col(S - 2)) : Eigen::VectorXd::Zero(m.nu);
    guess.phases.push_back(std::move(t));
    t_start = e.t, q_start = e.q_after, qd_start = e.qd_after;
  }
  return guess;
}

}  // namespace eom
