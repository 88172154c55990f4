// `eom codegen`: a robot's D, C qd, G and inverse dynamics as straight-line
// C++ (a header that needs only Eigen), from the local-frame recursive
// algorithms traced with constants folded and subexpressions shared.
#pragma once

#include <string>

#include "eom/model/model.hpp"

namespace eom {

struct GeneratedCodeStats {
  int mass_matrix = 0, coriolis_vector = 0, gravity = 0, inverse_dynamics = 0;  // operations each
  int inverse_dynamics_derivatives = 0;
};

/// The header for `model` (fixed-joint links lumped first) in namespace
/// `eom_generated::<name>`: nq, nv, mass_matrix(q, D), coriolis_vector(q, v,
/// Cqd), gravity(q, G), inverse_dynamics(q, v, a, tau) and, with
/// `derivatives`, inverse_dynamics_derivatives(q, v, a, dtau_dq, dtau_dv) (the
/// library's partials traced: about six times inverse dynamics' operations) on
/// raw arrays (matrices column major), and Eigen overloads. Constants within 1e-14 of 0 or +-1 (URDF
/// rotations from rpy, e.g. cos(pi/2)) are taken as exact. A free joint's
/// quaternion must have unit norm. `name` must be a C++ identifier.
std::string generate_dynamics_header(const Model& model, const std::string& name,
                                     GeneratedCodeStats* stats = nullptr, bool derivatives = false);

}  // namespace eom
