// The model route: closed forms from a model file, by running the numeric
// algorithms on the TrigPoly scalar.
#pragma once

#include <set>
#include <string>

#include "eom/symbolic/model_spec.hpp"
#include "eom/model/model.hpp"
#include "eom/symbolic/equations.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {

using SymModel = ModelTpl<TrigPoly>;

/// Which parameters stay symbols: the named ones, or all.
struct KeepSymbolic {
  bool all = false;
  std::set<std::string> names;
};

/// A model whose numbers are exact and whose kept parameters are symbols.
struct SymbolicModel {
  SymModel model;
  std::vector<GiNaC::symbol> q;   // coordinate symbols, in q order
  std::vector<GiNaC::symbol> qd;  // velocity symbols
  std::vector<SymbolicParameter> parameters;  // kept
  std::shared_ptr<AngleSet> angles;  // the revolute coordinates; make current with AngleScope
  /// Some numbers were computed in floating point (a URDF rotation that is no
  /// right angle; ModelSpec::inexact): the results drop coefficients below
  /// kRoundoff times the largest of their matrix, which are round-off.
  bool inexact = false;
  SourceLocation inexact_at;  // the first such number's line
  bool decimal_numbers = false;  // ModelSpec::decimal_numbers
  Model numeric;                 // the same model in numbers (numeric checks)
  static constexpr double kRoundoff = 1e-12;
};

/// Builds the symbolic model. The file is first built numerically, so every
/// check of build_model applies (with its file:line messages). Throws
/// InputError for an unknown name in `keep`.
SymbolicModel build_symbolic_model(const ModelSpec& spec, const KeepSymbolic& keep,
                                   const ParameterValues& overrides = {});

/// An empty result for `model`: its name, symbols, kept parameters, bodies,
/// inputs and number style, which every derivation starts from.
Equations equations_of(const SymbolicModel& model);

/// Derives the closed forms of P, Pdot, T, U, D, C, Cqd, G, B (those listed in
/// `only`, or all when it is empty).
Equations derive_equations(const SymbolicModel& model, const std::set<std::string>& only = {});

/// Craig's form M(q) qdd + C(q) [qd^2] + B(q) [qd qd] + G(q) = tau: M, the
/// centrifugal matrix C (coefficients of qd_j^2), the Coriolis matrix B
/// (coefficients of qd_j qd_k, j < k, in the order of the term
/// "coriolis_pairs"), and G. With `partials`, also dM/dq_k for every k
/// (terms "dM_d<coordinate>": the m_ijk = dM_ij/dq_k of Craig's derivation).
/// Uses the Christoffel symbols: centrifugal_ij = m_ijj - 1/2 m_jji,
/// coriolis_i,(jk) = m_ijk + m_ikj - m_jki.
Equations derive_craig(const SymbolicModel& model, bool partials = false);

/// The regressor: tau = Y(q, qd, qdd) pi, with pi the ten inertial parameters
/// of every body (m, m cx, m cy, m cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz about the
/// link origin, link frame). Adds terms "Y" and "pi" (pi's entries as symbols,
/// and "pi_value" with their values for this model).
Equations derive_regressor(const SymbolicModel& model);

/// Adds the terms "pi" (the regressor's columns' parameters as symbols) and
/// "pi_value" (their values) to `eq`, whose `bodies` name the model's bodies.
void add_inertial_parameters(const SymbolicModel& model, Equations& eq);

/// The base (minimal, identifiable) inertial parameters: tau = Y_base beta
/// with beta = the base columns' parameters plus the linear combinations of
/// the others that their columns of Y equal (Gautier 1990; Khalil & Dombre
/// 2002, ch. 12). Found exactly: the columns of the symbolic regressor,
/// taken in pi's order (each link's parameters before its children's), are
/// kept when independent of the ones kept before, and every other column is
/// written as an exact combination of those; parameters whose column is zero
/// are unidentifiable and drop out. Checked against the rank of stacked
/// numeric regressors at random states (throws std::logic_error if they
/// disagree). Terms: "Y_base", "beta" (expressions of pi's symbols),
/// "beta_value", "pi", "pi_value", and "unidentifiable" (pi's symbols that
/// appear in no beta). Throws InputError for an inexact model (floating-point
/// rotations make dependent columns look independent).
Equations derive_base_parameters(const SymbolicModel& model);

/// The number of base parameters in numbers: the rank of regressors stacked
/// at `samples` random states (seeded, reproducible), by column-pivoting QR.
int numeric_base_parameter_count(const Model& model, int samples = 0);

/// A frame whose pose is asked for: a link's own frame, or the frame at the
/// link's centre of mass with the link's orientation (the {C_i} of textbooks).
struct FrameRequest {
  std::string link;
  bool at_com = false;
  /// "link1" or "link1@com": the name of the term ("T_link1", "T_link1_com").
  std::string term() const { return "T_" + link + (at_com ? "_com" : ""); }
  /// What the term is, for printouts.
  std::string description() const {
    return std::string("pose of ") + (at_com ? "the centre-of-mass frame of '" : "the frame of '") + link +
           "' in the world: [R p; 0 1]";
  }
};

/// The homogeneous transforms 0_T_F = [R p; 0 1] of the frames in the world,
/// in closed form (terms named FrameRequest::term()). Throws InputError for
/// an unknown link.
Equations derive_poses(const SymbolicModel& model, const std::vector<FrameRequest>& frames);

/// The Jacobians Jv (linear velocity of the link's origin, or of its centre
/// of mass with `at_com`) and Jw (angular velocity), each 3 x nv, in the world
/// or, with `frame` >= 0, in that link's frame: terms "Jv" and "Jw".
Equations derive_jacobian(const SymbolicModel& model, int link, bool at_com, int frame = -1);

/// The closed forms of the named contacts: position p_NAME, Jacobian J_NAME
/// and bias Jdqd_NAME (= dJ/dt qd) of each; with `impact_map`, also the
/// plastic impact map Delta (qd+ = Delta(q) qd-) and impulse map Lambda for
/// the contacts striking together, as rational functions of sines and
/// cosines with one denominator. The impact map is derived only where its
/// solve stays small: planar_point contacts of a planar model, nv + rows <= 10,
/// independent rows; otherwise `why_no_impact_map` says why. With
/// `impact_partials` and the map, also dqd_plus_dq = d(Delta(q) qd-)/dq, with
/// qd- the velocity symbols (the numeric compute_impact_derivatives' term).
/// Throws InputError for an unknown contact.
Equations derive_contacts(const SymbolicModel& model, const std::vector<std::string>& contacts, bool impact_map = true,
                          std::string* why_no_impact_map = nullptr, bool impact_partials = false);

}  // namespace eom
