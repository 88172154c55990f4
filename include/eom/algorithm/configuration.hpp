// The configuration space: where q lives when a free-flyer joint makes it a
// manifold (nq = nv + 1 per free joint), and how q and velocities combine.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// q at rest: every one-dof coordinate 0, every free joint at its placement
/// with the identity quaternion (0, 0, 0, 1).
VecX<double> neutral_configuration(const Model& model);

/// Scales every free joint's quaternion to unit length, in place. Throws
/// ArgumentError naming the coordinates when one is zero (or not finite).
/// Returns the largest | |quaternion| - 1 | it found (0 without free joints).
double normalize_configuration(const Model& model, VecX<double>& q);

/// The configuration reached from q by moving with constant velocity v for dt
/// seconds: q_k + v_k dt for one-dof joints, and for a free joint the pose
/// X exp(dt v) (v = linear and angular velocity in the moving frame).
/// `out` must not alias q. Allocates nothing when out has size nq.
void integrate(const Model& model, const VecRef<double>& q, const VecRef<double>& v, double dt,
               VecX<double>& out);
VecX<double> integrate(const Model& model, const VecRef<double>& q, const VecRef<double>& v,
                       double dt = 1.0);

/// The velocity that carries q0 to q1 in unit time: integrate(q0,
/// difference(q0, q1), 1) = q1 (free joints: log(X0^-1 X1)).
void difference(const Model& model, const VecRef<double>& q0, const VecRef<double>& q1,
                VecX<double>& out);
VecX<double> difference(const Model& model, const VecRef<double>& q0, const VecRef<double>& q1);

}  // namespace eom
