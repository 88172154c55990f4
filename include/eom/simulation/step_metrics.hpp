// What each step of a walk did, from a simulated trajectory: the numbers
// gait studies compare (duration, length, speed, peak torque, cost of
// transport, the energy the impact took).
#pragma once

#include <cmath>
#include <vector>

#include "eom/simulation/hybrid_system.hpp"

namespace eom {

/// From the previous impact (or the start) to this impact.
struct StepMetrics {
  double duration = 0;           // s
  double length = 0;             // m, step_length()
  double speed = 0;              // m/s, length / duration
  double peak_torque = 0;        // max |u_i| over the step's samples
  double cost_of_transport = 0;  // positive actuator work (u . B^T qd, trapezoid over the samples) / (weight x length)
  double energy_lost = 0;        // J, kinetic energy before minus after the impact
  /// Over the step's samples (NaN where nothing was held, or nothing free):
  double min_normal_force = NAN;    // N, the held contacts' least normal force
  double max_friction_ratio = NAN;  // the held contacts' largest |tangential| / normal force
  double min_clearance = NAN;       // m, the lowest point not held between the step's ends (< 0: under the ground)
};

/// One entry per impact of `trajectory` (a run of `system`), and with
/// `partial` one more for the samples after the last impact (if any).
std::vector<StepMetrics> step_metrics(const HybridSystem& system, const HybridTrajectory& trajectory, bool partial = false);

}  // namespace eom
