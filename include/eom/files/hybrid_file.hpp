// Hybrid system files (YAML, docs/hybrid-format.md): a model file, the
// ground, the domains with their held contacts and controllers, the
// transitions (guards and resets), a default initial state and integrator
// settings. What `eom simulate` runs.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "eom/io/model_description.hpp"
#include "eom/simulation/compiled_system.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/simulation/hybrid_system.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace eom {

/// A hybrid file's `optimize:` section: the periodic gait to design, where
/// the solver starts and how long it may take (docs/optimization.md).
struct GaitDesign {
  GaitProblem problem;
  GaitGuess guess;
  bool has_guess = false;  // else: the straight line from the initial state's mirror image (see eom optimize)
  SolveOptions solver;
};

struct HybridFile {
  std::string file;
  std::string model_file;  // as resolved (relative to the hybrid file)
  // what the file adds to its model (`base:`, `contacts:`, `relabel:`) as
  // YAML text, one key a line; "" when it adds nothing
  std::string robot_yaml;
  ParameterValues model_parameters;  // the model file's parameters this file (or --set) changed
  HybridSystem system;
  int initial_domain = 0;
  Eigen::VectorXd q0, qd0;  // empty when the file gives none
  SimulationOptions options;
  bool has_design = false;  // the file has an `optimize:` section
  GaitDesign design;
  // `optimum: {period, intervals}`: the gait eom optimize found, whose first
  // state is the file's initial state (written with its controller)
  bool has_optimum = false;
  GaitRecord optimum;
};

/// A domain's Bezier polynomials given from outside its file (Python's
/// HybridSystem.with_bezier): they replace the file's coefficients and phase
/// range (impact invariance, where the file asks for it, still recomputes
/// alpha_0, alpha_1 and theta+).
struct BezierOverride {
  Eigen::MatrixXd alpha;  // one row per output, M + 1 columns; empty: the file's
  double theta_plus = NAN, theta_minus = NAN;  // NaN: the file's
};
using BezierOverrides = std::map<std::string, BezierOverride>;  // by domain name

/// Reads a hybrid system file and the model file it names (YAML or URDF).
/// Throws InputError at the offending line: unknown keys, domains or
/// contacts, a controller whose gains do not fit the inputs, a relabelling
/// transition on a model without a relabel map.
/// With `required_model` (a lexically normal path): the file's `model:`
/// must resolve to it, checked before any model file is read (a pickled
/// system carries its model; a tampered one must not read another file).
/// `bezier` replaces domains' Bezier polynomials (ArgumentError for a domain
/// that is not there or has none).
HybridFile read_hybrid_yaml(const std::string& path, const ParameterValues& overrides = {}, const std::string& required_model = "",
                            const BezierOverrides& bezier = {});

/// The file's system, start and settings as a compiled system (eom compile),
/// and back (a compiled system read where a hybrid file is expected).
CompiledSystem compiled_system_of(const HybridFile& file);
HybridFile hybrid_file_of(CompiledSystem compiled, const std::string& path);

}  // namespace eom
