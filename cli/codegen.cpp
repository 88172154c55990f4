// eom codegen: a self-contained C++ header with the robot's D, C qd, G,
// inverse and forward dynamics (and their partials) as straight-line code.
#include <cctype>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/codegen/codegen.hpp"
#include "eom/core/error.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

// "2dof planar-arm" -> "_2dof_planar_arm": a C++ identifier
std::string identifier(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

}  // namespace

Run add_codegen(CLI::App& app) {
  struct Options {
    std::string model, output, name, format = "text";
    std::vector<std::string> set, only, contacts;
    bool derivatives = false;
    double restitution = 0;
    ModelOptions model_options;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "codegen",
      "Write a C++ header (needs only Eigen) evaluating D, C qd, G, inverse and forward dynamics (and their partials) "
      "for one robot");
  sub->add_option("MODEL", o->model, "Model file (.yaml or .urdf)")->required();
  sub->add_option("-o,--output", o->output, "Folder to write NAME.hpp into (created if missing)")->required();
  sub->add_option("--name", o->name, "Namespace and file name (default: the model's name)");
  sub->add_flag("--derivatives", o->derivatives,
                "Also inverse_dynamics_derivatives(q, v, a, dtau_dq, dtau_dv) and forward_dynamics_derivatives(q, v, "
                "tau, qdd, dqdd_dq, dqdd_dv, dqdd_dtau): the analytic partials, unrolled (about 6 and 15 times inverse "
                "dynamics' code)");
  sub->add_option("--only", o->only,
                  "Write only these functions (comma-separated; smaller headers compile faster): mass_matrix, "
                  "coriolis_vector, gravity, inverse_dynamics, forward_dynamics, inverse_dynamics_derivatives, "
                  "forward_dynamics_derivatives, and with --contact constrained_dynamics, impact, "
                  "constrained_dynamics_derivatives, impact_derivatives")
      ->delimiter(',');
  sub->add_option("--contact", o->contacts,
                  "Contacts held: also constrained_dynamics(q, v, tau, qdd, lambda) and impact(q, v_minus, v_plus, "
                  "impulse) with them (their partials with --derivatives); foot1, or NAME=LINK[@x,y,z]");
  sub->add_option("--restitution", o->restitution, "The generated impact's restitution e (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  add_contacts_file_option(sub, o->model_options);
  sub->add_option("--set", o->set, "Override parameters: m_leg=6,l_leg=0.9");
  sub->add_option("--format", o->format, "text (a line on stderr) or json (a report on stdout)")
      ->check(CLI::IsMember({"text", "json"}));
  add_model_options(sub, o->model_options);
  sub->footer(
      "The header defines eom_generated::NAME::{nq, nv, mass_matrix, coriolis_vector, gravity, "
      "inverse_dynamics, forward_dynamics}\n(with --derivatives also inverse_dynamics_derivatives and "
      "forward_dynamics_derivatives; with --only those listed) on raw arrays and on Eigen vectors. Fixed-joint links "
      "are lumped first; constants within 1e-14 of 0 or +-1 are taken as exact. forward_dynamics does not check that "
      "D is positive definite, nor the contacts' functions that their Jacobian keeps full rank.");
  return [o, sub] {
    if (!sub->parsed()) return;
    const std::vector<std::string> contacts = contact_names("--contact", o->contacts, o->model_options);
    const std::string wrong = codegen_selection_error(o->only, !contacts.empty());
    if (!wrong.empty()) throw InputError({"--only", 0}, wrong);
    const ParameterValues overrides = parse_overrides(o->set);
    const Model model = load_model_for_cli(o->model, o->model_options, overrides);
    contact_set(model, "--contact", contacts);  // unknown names: exit 2 with the nearest
    const std::string name = identifier(o->name.empty() ? (model.name.empty() ? "robot" : model.name) : o->name);
    std::error_code error;
    std::filesystem::create_directories(o->output, error);
    if (error) throw InputError({o->output, 0}, "cannot create the output folder: " + error.message());
    GeneratedCodeStats stats;
    CodegenOptions options;
    options.derivatives = o->derivatives;
    options.only = o->only;
    options.contacts = contacts;
    options.restitution = o->restitution;
    const std::string header = generate_dynamics_header(model, name, options, &stats);
    const std::string path = (std::filesystem::path(o->output) / (name + ".hpp")).string();
    write_output(path, header);
    if (o->format == "json") {
      nlohmann::json j;
      j["model"] = model.name;
      j["file"] = path;
      j["namespace"] = "eom_generated::" + name;
      j["nq"] = model.nq;
      j["nv"] = model.nv;
      j["contacts"] = contacts;
      j["ncontact_row"] = stats.contact_rows;
      j["functions"] = stats.functions;
      j["operations"] = nlohmann::json::object();
      for (const std::string& f : stats.functions) j["operations"][f] = stats.operations(f);
      write_output("", j.dump(2) + "\n");
      return;
    }
    std::string operations;
    for (const std::string& f : stats.functions) {
      operations += fmt::format("{}{} {}", operations.empty() ? "" : ", ", f, stats.operations(f));
    }
    report_after_commit(fmt::format("wrote {} (nq {}, nv {}; operations: {})", path, model.nq, model.nv, operations));
  };
}

}  // namespace eom::cli
