// What an optimised gait amounts to, in the numbers people compare gaits by:
// duration, step length, speed, peak torque, the held contacts' forces
// against the ground's friction, and the mechanical cost of transport.
#pragma once

#include <string>

#include "eom/optimization/collocation.hpp"
#include "eom/optimization/solve_gait.hpp"

namespace eom {

struct GaitSummary {
  double duration = 0;        // s, the cycle's
  double step = 0;            // m, the striking contacts ahead of the released ones, summed over the cycle
  double speed = 0;           // m/s, step / duration
  double peak_torque = 0;     // the largest |u| at a node
  double peak_normal = 0;     // N, the largest normal force of a held contact
  double min_normal = INFINITY;       // N, the least (negative: the ground pulls)
  double friction_ratio = 0;          // the largest |tangential| / normal force (inf where normal <= 0)
  double friction_limit = INFINITY;   // the least friction coefficient of the held contacts
  /// The mechanical cost of transport (Collins, Ruina, Tedrake & Wisse,
  /// Science 307, 2005: c_mt): the actuators' positive and negative work,
  /// the integral of sum_i |u_i (B^T qd)_i| dt by the trapezoidal rule on the
  /// nodes, over m g times the distance (dimensionless; NaN for no distance).
  double cost_of_transport = 0;
  /// Why the gait breaks physics, or "": a held contact's ground pulls or its
  /// foot would slip on the ground's friction (possible when the problem's
  /// contact rows are off: `contacts: {min_normal_force: none, friction: false}`).
  std::string unphysical;
};

/// Sums up `solution` of `program`'s problem.
GaitSummary summarize_gait(const GaitProgram& program, const GaitSolution& solution);

}  // namespace eom
