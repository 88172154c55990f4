// `eom codegen`: a robot's D, C qd, G, inverse and forward dynamics (and
// their partials) as straight-line C++ (a header that needs only Eigen), from
// the recursive algorithms traced with constants folded and subexpressions
// shared.
#pragma once

#include <string>
#include <vector>

#include "eom/model/model.hpp"

namespace eom {

/// What a generated header holds: its functions, in order, and the
/// arithmetic operations of each (0 for one it does not hold).
struct GeneratedCodeStats {
  std::vector<std::string> functions;
  int contact_rows = 0;  // the held contacts' rows: lambda's size
  int mass_matrix = 0, coriolis_vector = 0, gravity = 0, inverse_dynamics = 0, forward_dynamics = 0;
  int inverse_dynamics_derivatives = 0, forward_dynamics_derivatives = 0;
  int constrained_dynamics = 0, impact = 0, constrained_dynamics_derivatives = 0, impact_derivatives = 0;
  int operations(const std::string& function) const;
};

/// What a header holds besides D, C qd, G, inverse and forward dynamics.
struct CodegenOptions {
  bool derivatives = false;        // the partials of every function written
  std::vector<std::string> only;   // these functions alone (of generated_function_names())
  /// Held contacts (the model's names): constrained_dynamics(q, v, tau, qdd,
  /// lambda) and impact(q, v_minus, v_plus, impulse) for them, and their
  /// partials with `derivatives`. No Baumgarte terms; the contacts' Jacobian
  /// must keep full rank (the code does not check).
  std::vector<std::string> contacts;
  double restitution = 0;  // the impact's, in [0, 1]
};

/// The names of the functions a header can hold, in the order it holds them.
const std::vector<std::string>& generated_function_names();

/// What is wrong with a selection `only` of generated_function_names() ("" if
/// nothing): a name that is none of them (with the nearest), or a contact
/// function (constrained_dynamics..., impact...) when no contacts are held.
std::string codegen_selection_error(const std::vector<std::string>& only, bool with_contacts);

/// The header for `model` (fixed-joint links lumped first) in namespace
/// `eom_generated::<name>`: nq, nv, mass_matrix(q, D), coriolis_vector(q, v,
/// Cqd), gravity(q, G), inverse_dynamics(q, v, a, tau), forward_dynamics(q, v,
/// tau, qdd) (D's factor along the tree and two sparse solves) and, with
/// `derivatives`, inverse_dynamics_derivatives(q, v, a, dtau_dq, dtau_dv) and
/// forward_dynamics_derivatives(q, v, tau, qdd, dqdd_dq, dqdd_dv, dqdd_dtau)
/// (the library's partials traced: about six times inverse dynamics'
/// operations, and that plus the solves) on raw arrays (matrices column
/// major), and Eigen overloads. Constants within 1e-14 of 0 or +-1 (URDF
/// rotations from rpy, e.g. cos(pi/2)) are taken as exact. A free joint's
/// quaternion must have unit norm. `name` must be a C++ identifier. A
/// non-empty `only` lists the functions to write instead (of
/// generated_function_names(); the partials need no `derivatives` then):
/// smaller headers that compile faster. Throws ArgumentError for a name that
/// is not one of them.
std::string generate_dynamics_header(const Model& model, const std::string& name,
                                     GeneratedCodeStats* stats = nullptr, bool derivatives = false,
                                     const std::vector<std::string>& only = {});
/// The same with contacts (CodegenOptions). Throws ArgumentError for an
/// unknown function or contact, or a contact function without contacts.
std::string generate_dynamics_header(const Model& model, const std::string& name, const CodegenOptions& options,
                                     GeneratedCodeStats* stats = nullptr);

}  // namespace eom
