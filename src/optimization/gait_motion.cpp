#include "eom/optimization/gait_motion.hpp"

#include "eom/core/check.hpp"

namespace eom {

GaitMotion repeated_gait(const GaitProgram& program, const GaitSolution& solution, int cycles) {
  const GaitProblem& problem = program.problem();
  const HybridSystem& s = problem.system;
  if (cycles < 1) throw ArgumentError("repeated_gait: cycles must be at least 1");
  if (solution.phases.size() != problem.phases.size() || solution.phases.empty()) {
    throw ArgumentError("repeated_gait: the solution does not fit the problem");
  }
  const std::vector<int> free =
      problem.periodic_except_given ? problem.periodic_except : translation_coordinates(s.model, s.ground);
  // the cycle's advance: where the closing reset puts the free coordinates, less where the cycle began
  const PhaseTrajectory& first = solution.phases.front();
  const PhaseTrajectory& last = solution.phases.back();
  Eigen::VectorXd end = last.q.col(last.q.cols() - 1);
  const Transition& closing = s.transitions[static_cast<std::size_t>(problem.phases.back().transition)];
  if (closing.relabel && !s.model.relabel.empty()) end = s.model.relabel.A * end + s.model.relabel.b;
  Eigen::VectorXd advance = Eigen::VectorXd::Zero(s.model.nq);
  for (int j : free) advance[j] = end[j] - first.q(j, 0);
  GaitMotion out;
  double t0 = 0;
  for (int c = 0; c < cycles; ++c) {
    for (const PhaseTrajectory& p : solution.phases) {
      for (Eigen::Index k = 0; k < p.q.cols(); ++k) {
        out.t.push_back(t0 + p.t[k]);
        out.q.emplace_back(p.q.col(k) + c * advance);
        out.contact_force.emplace_back(p.contact_force.col(k));
      }
      t0 += p.duration;
      out.events.push_back(t0);
    }
  }
  return out;
}

}  // namespace eom
