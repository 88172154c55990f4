// eom derive: closed-form equations of motion from a model file.
#include <sstream>

#include "commands.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/files/energy_file.hpp"
#include "eom/symbolic/output.hpp"
#include "eom/symbolic/recursive_form.hpp"
#include <fmt/format.h>

#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {


struct DeriveOptions {
  std::string model;
  std::string format = "text";
  std::string keep;
  std::string only;
  bool regressor = false;
  bool base_parameters = false;
  std::string form = "lagrange";
  bool partials = false;
  std::vector<std::string> set;
  std::string output;
  std::string name;
  std::vector<std::string> contacts;
  ModelOptions model_options;
  double budget = kDefaultBudget;
};

}  // namespace

// the impact map's partial, a term of the contacts' closed forms
const std::string kImpactPartial = "dqd_plus_dq";

std::set<std::string> parse_only(const std::string& text) {
  std::set<std::string> only;
  for (const std::string& t : split_list(text)) {
    std::vector<std::string> known = selectable_terms();
    known.push_back(kImpactPartial);
    if (std::find(known.begin(), known.end(), t) == known.end()) {
      throw InputError({"--only", 0}, "unknown term '" + t + "'" + did_you_mean(t, known) +
                                          "; the terms are P, Pdot, T, U, D, C, Cqd, G, B, tau and the partials dG_dq, dCqd_dq, dCqd_dv, dtau_dq, dtau_dv, "
                                          "dqdd_dq, dqdd_dv, dqdd_dtau, and with --contact the impact map's dqd_plus_dq");
    }
    only.insert(t);
  }
  return only;
}

namespace {

// the forward-dynamics partials' size limit, as an error about --only
void check_fit(const std::set<std::string>& only, int nv) {
  try {
    check_partials_fit(only, nv);
  } catch (const ArgumentError& e) {
    throw InputError({"--only", 0}, e.what());
  }
}

// tau and the partials asked for (the forward dynamics' by cofactors of D, which can grow)
void add_partials_within_budget(const DeriveOptions& o, Equations& eq, const std::set<std::string>& only) {
  within_budget(o.budget, {o.model, 0}, "the partials' closed forms",
                "ask for fewer terms, or evaluate them at a state: eom eval --derivatives",
                [&] { add_requested_terms(eq, only); });
}

void run_derive(DeriveOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  std::set<std::string> only = parse_only(o.only);
  const bool impact_partials = only.erase(kImpactPartial) != 0;
  if (impact_partials && o.contacts.empty()) {
    throw InputError({"--only", 0}, kImpactPartial + " is the impact map's partial: it goes with --contact (the contacts that strike)");
  }
  if (is_energy_file(o.model)) {  // the energy route, as `eom lagrange`
    if (o.regressor || o.form != "lagrange") throw InputError({o.model, 0}, "--regressor, --form craig and --form recursive need a model file, not an energy file");
    Equations eq = lagrange_equations(read_energy_yaml(o.model), parse_keep(o.keep, nullptr), overrides);
    check_fit(only, static_cast<int>(eq.qd.size()));
    add_partials_within_budget(o, eq, only);
    select_terms(eq, only);
    write_output(o.output, write_equations(eq, o.format, o.model, o.name));
    return;
  }
  ModelOptions model_options = o.model_options;
  const std::vector<std::string> contacts = contact_names("--contact", o.contacts, model_options);
  const ModelSpec spec = read_spec_for_cli(o.model, model_options, overrides);
  const SymbolicModel model = build_symbolic_model(spec, parse_keep(o.keep, &spec), overrides);
  check_fit(only, model.model.nv);
  if (!contacts.empty()) {
    if (o.regressor || o.form != "lagrange") throw InputError({"--contact", 0}, "goes with the Lagrange form, not with --regressor, --form craig or --form recursive");
    std::string why_not;
    Equations eq;
    within_budget(o.budget, {o.model, 0}, "the contacts' closed forms", "ask for fewer contacts or terms (--only)",
                  [&] { eq = derive_contacts(model, contacts, true, &why_not, impact_partials); });
    if (!why_not.empty()) {
      report_after_commit("eom derive: note: the impact map Delta" + std::string(impact_partials ? " (and dqd_plus_dq)" : "") +
                          " is not printed: " + why_not +
                          "; eom impact evaluates it at any state");
    }
    if (!only.empty()) {
      Equations body;
      within_budget(o.budget, {o.model, 0}, "the closed forms", "use --form recursive",
                    [&] { body = derive_equations(model, terms_needed(only)); });
      add_partials_within_budget(o, body, only);
      select_terms(body, only);
      for (const std::string& t : eq.order) {
        body.order.push_back(t);
        body.terms[t] = eq.terms.at(t);
        body.descriptions[t] = eq.descriptions.at(t);
      }
      eq = std::move(body);
    }
    const AngleScope scope(*model.angles);
    write_output(o.output, write_equations(eq, o.format, o.model, o.name));
    return;
  }
  if (o.base_parameters && !o.regressor) {
    throw InputError({"--base-parameters", 0}, "goes with --regressor (the base parameters regroup the regressor's columns)");
  }
  if (o.base_parameters && o.form != "lagrange") {
    throw InputError({"--base-parameters", 0}, "is found from the expanded regressor; it does not go with --form " + o.form);
  }
  if (o.form == "recursive") {
    for (const std::string& t : only) {
      if (t != "D" && t != "Cqd" && t != "G" && t != "B" && t != "tau") {
        throw InputError({"--only", 0}, "the recursive form gives D, Cqd, G, B and tau, not '" + t + "'" +
                                            (t[0] == 'd' ? " (the partials are closed forms of the Lagrange form)" : ""));
      }
    }
    if (o.regressor && !only.empty()) throw InputError({"--only", 0}, "goes with the terms of the recursive form, not with --regressor");
    Equations eq = derive_recursive(model, only, o.regressor);
    const AngleScope scope(*model.angles);
    write_output(o.output, write_equations(eq, o.format, o.model, o.name));
    return;
  }
  if (o.partials && o.form != "craig") throw InputError({"--partials", 0}, "goes with --form craig");
  if ((o.regressor || o.form == "craig") && !only.empty()) {
    throw InputError({"--only", 0}, "goes with the Lagrange form, not with --regressor or --form craig");
  }
  const std::set<std::string> needed = terms_needed(only);
  Equations eq;
  const std::string what = o.regressor ? "the regressor" : "the closed forms";
  within_budget(o.budget, {o.model, 0}, what + " of " + model.model.name,
                o.base_parameters ? "the base parameters need the expanded regressor; this robot's is too big"
                : o.regressor     ? "use --form recursive --regressor"
                                  : "use --form recursive (D, C qd, G as intermediate variables, in well under a second)",
                [&] {
                  eq = o.base_parameters   ? derive_base_parameters(model)
                       : o.regressor       ? derive_regressor(model)
                       : o.form == "craig" ? derive_craig(model, o.partials)
                                           : derive_equations(model, needed);
                });
  add_partials_within_budget(o, eq, only);
  select_terms(eq, only);
  const AngleScope scope(*model.angles);
  write_output(o.output, write_equations(eq, o.format, o.model, o.name));
}

}  // namespace

std::string write_equations(const Equations& eq, const std::string& format, const std::string& source,
                            const std::string& function_name) {
  if (!function_name.empty() && format != "matlab") {
    throw InputError({"--name", 0}, "names the MATLAB function; it goes with --format matlab");
  }
  if (format == "latex") return write_latex(eq, source);
  if (format == "json") return write_json(eq, source);
  if (format == "matlab") return write_matlab(eq, source, function_name);
  if (format == "python") return write_python(eq, source);
  if (format == "cpp") return write_cpp(eq, source);
  return write_text(eq, source);
}

void add_function_name_option(CLI::App* sub, std::string& name) {
  sub->add_option("--name", name, "With --format matlab: the function's name (default MODEL_dynamics)");
}

void add_equation_output_options(CLI::App* sub, std::string& format, std::string& output) {
  sub->add_option("--format", format, "text, latex (a document), matlab (a function file), cpp (an Eigen header), python (NumPy), json (SymPy-readable strings)")
      ->check(CLI::IsMember({"text", "latex", "matlab", "cpp", "python", "json"}));
  sub->add_option("-o,--output", output, "Write to this file instead of stdout (whole or not at all)");
}

Run add_derive(CLI::App& app) {
  auto o = std::make_shared<DeriveOptions>();
  CLI::App* sub = app.add_subcommand("derive", "Closed forms of P, Pdot, T, U, D, C, C qd, G, B from a model file");
  sub->add_option("MODEL", o->model, "Model file (.yaml, .urdf) or energy file")->required();
  add_equation_output_options(sub, o->format, o->output);
  add_function_name_option(sub, o->name);
  sub->add_option("--keep-symbolic", o->keep, "Parameters left as symbols: m_leg,l_leg, all or none (default: the model file's 'symbolic:', else none)");
  sub->add_option("--only", o->only, "Terms to derive, e.g. D,C,G, or tau (D qdd + C qd + G, with qdd named q1ddot...), or partials dG_dq, dCqd_dq, dCqd_dv, dtau_dq, dtau_dv, and the forward dynamics' dqdd_dq, dqdd_dv (at qdd the forward dynamics' acceleration), dqdd_dtau (D^-1), up to 6 velocities; with --contact, the impact map's dqd_plus_dq (default: all but tau and the partials)");
  sub->add_option("--form", o->form,
                  "lagrange (default: D, C, G, B expanded), craig (M, centrifugal, Coriolis, G), or recursive (D, "
                  "Cqd, G as a sequence of intermediate variables, Newton-Euler style: linear in the links, for big arms)")
      ->check(CLI::IsMember({"lagrange", "craig", "recursive"}));
  sub->add_flag("--partials", o->partials, "With --form craig: also the partial derivatives m_ijk = dM_ij/dq_k");
  sub->add_flag("--regressor", o->regressor, "Instead: the regressor Y(q, qd, qdd) and parameters pi with tau = Y pi");
  sub->add_flag("--base-parameters", o->base_parameters,
                "With --regressor: the base (identifiable) parameters beta, combinations of the standard ones, and the "
                "reduced regressor Y_base with tau = Y_base beta");
  sub->add_option("--set", o->set, "Override parameter values: m_leg=6,l_leg=0.9");
  sub->add_option("--contact", o->contacts,
                  "Contacts: their position p, Jacobian J and dJ/dt qd, and for small models the plastic impact map "
                  "Delta (qd+ = Delta qd-) when they strike; foot2, or NAME=LINK[@x,y,z]");
  add_budget_option(sub, o->budget);
  add_contacts_file_option(sub, o->model_options);
  add_model_options(sub, o->model_options);
  add_exact_options(sub, o->model_options);
  sub->footer("Velocities are named after their coordinates with 'dot' (q1dot, xdot).\nExit status 2 on bad input.");
  return [o, sub] {
    if (sub->parsed()) run_derive(*o);
  };
}

}  // namespace eom::cli
