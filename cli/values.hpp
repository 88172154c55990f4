// Values typed on the command line: vectors of expressions with units, and
// parameter assignments.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "eom/files/load_model.hpp"
#include "eom/symbolic/model_spec.hpp"
#include "eom/model/model.hpp"
#include "eom/symbolic/derive.hpp"

namespace eom {
struct HybridFile;
}

namespace eom::cli {

/// Validators for numeric options: finite, >= 0 (or > 0). CLI11's own
/// NonNegativeNumber and PositiveNumber print DBL_MAX in 309 digits.
CLI::Validator non_negative_number();
CLI::Validator positive_number();

/// Splits "D, C,G" at commas into trimmed, non-empty items.
std::vector<std::string> split_list(const std::string& text);

/// Splits "0.5 sqrt(3)/2 150deg" into its values. Commas or spaces separate
/// values; a space next to a binary operator does not ("pi / 6" is one value),
/// and a sign that starts a word begins a new one ("1 -2" is two), as in MATLAB.
std::vector<std::string> split_values(const std::string& text);

/// Parses an option's vector: exactly names.size() values, each an expression
/// (numbers, pi, deg/rad units, functions). Errors name the option and the entry;
/// on a wrong count, `hint(count given)` may add what to do.
Eigen::VectorXd parse_vector(const std::string& option, const std::string& text,
                             const std::vector<std::string>& names,
                             const std::function<std::string(std::size_t)>& hint = {});

/// Throws ArgumentError when a result has a NaN or an infinity: the numbers
/// of the model or the state are too large for double precision.
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, const std::string& name);

/// --keep-symbolic: "m_leg,l_leg", "all", "none", or "" for the model file's
/// own `symbolic:` default (spec may be null).
KeepSymbolic parse_keep(const std::string& text, const ModelSpec* spec);

/// How a command reads its model file (--strict, --floating-base, and for
/// commands about contacts --contacts FILE and --contact NAME=LINK@x,y,z).
struct ModelOptions {
  bool strict = false;         // degenerate inertias are errors, not warnings
  bool floating_base = false;  // a free-flyer joint replaces the root's weld to the world
  std::string contacts_file;   // contacts: and relabel: added to the model's
  std::vector<ContactSpec> contact_definitions;  // from --contact NAME=LINK[@x,y,z]
  bool no_snap = false;        // closed forms: URDF rpy angles as written, not snapped to k pi/4
};

/// The contact names of repeated --contact-like options (`option` names it in
/// errors): "foot2" names a contact of the model; "FL=FL_FOOT" or
/// "FL=FL_FOOT@0,0,-0.02" defines one on a link or frame (a point, at its
/// origin unless given) and is added to options.contact_definitions.
std::vector<std::string> contact_names(const std::string& option, const std::vector<std::string>& words,
                                       ModelOptions& options);
/// --contacts FILE, for commands about contacts.
void add_contacts_file_option(CLI::App* sub, ModelOptions& options);
/// The model's contacts by name, errors at `option`.
ContactSet contact_set(const Model& model, const std::string& option, const std::vector<std::string>& names);
/// The hints of parse_vector for a model's --q, --qd and --u.
std::function<std::string(std::size_t)> coordinates_hint(const Model& model, const ModelOptions& options,
                                                         bool velocities);
std::function<std::string(std::size_t)> inputs_hint(const Model& model);

/// The default of --budget: work units of expanding (TrigPoly term products),
/// about 2 to 5 s on one core.
inline constexpr double kDefaultBudget = 1e6;

/// Runs `expand` within a work budget (a progress line on stderr when it is a
/// terminal); past it, an InputError at `where` saying so and `suggestion`.
void within_budget(double budget, const SourceLocation& where, const std::string& what, const std::string& suggestion,
                   const std::function<void()>& expand);

/// Adds --budget to a subcommand that expands closed forms.
void add_budget_option(CLI::App* sub, double& budget);

/// Adds --no-snap to a subcommand that prints closed forms.
void add_exact_options(CLI::App* sub, ModelOptions& options);
/// Adds --strict and --floating-base to a subcommand.
void add_model_options(CLI::App* sub, ModelOptions& options);

/// Reads a model file (YAML or URDF) for a command: reader and builder
/// warnings go to stderr, one line each (or into `warnings` when given).
/// The numeric model is built too, so every check runs. For closed forms: a
/// URDF's rpy right angles are snapped (unless options.no_snap), one note each.
ModelSpec read_spec_for_cli(const std::string& path, const ModelOptions& options,
                            const ParameterValues& overrides = {}, std::vector<std::string>* warnings = nullptr);
Model load_model_for_cli(const std::string& path, const ModelOptions& options,
                         const ParameterValues& overrides = {}, std::vector<std::string>* warnings = nullptr);

/// A hybrid file's starting state: --q0/--qd0 when given, else the file's
/// `initial:` (velocities default to zero). InputError when there is none;
/// `what` says what the state is for ("initial state", "initial guess").
void set_initial_state(HybridFile& file, const std::string& q0, const std::string& qd0, const std::string& what);

/// Every repeated --set option merged: later assignments win.
ParameterValues parse_overrides(const std::vector<std::string>& options);

/// Parses "m_leg=6,l_leg=0.9" (values may be expressions).
ParameterValues parse_assignments(const std::string& text);

}  // namespace eom::cli
