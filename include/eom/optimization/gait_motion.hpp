// An optimised gait as a motion to look at: its cycle repeated, each cycle
// moved on along the ground by the cycle's advance, for animations.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "eom/optimization/collocation.hpp"
#include "eom/optimization/solve_gait.hpp"

namespace eom {

struct GaitMotion {
  std::vector<double> t;                     // s, node times over the cycles
  std::vector<Eigen::VectorXd> q;            // per node
  std::vector<Eigen::VectorXd> contact_force;  // per node: the held contacts' forces (stacked contact rows)
  std::vector<double> events;                // s, the impacts
};

/// `solution`'s cycle `cycles` times over: each later cycle the same nodes
/// with the coordinates the closing reset leaves free (the translations
/// along the ground, GaitProblem::periodic_except) moved on by the cycle's
/// advance, the last node's (relabelled) value minus the first's.
GaitMotion repeated_gait(const GaitProgram& program, const GaitSolution& solution, int cycles);

}  // namespace eom
