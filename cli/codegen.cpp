// eom codegen: a self-contained C++ header with the robot's D, C qd, G and
// inverse dynamics as straight-line code.
#include <cctype>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/codegen/codegen.hpp"
#include "eom/io/error.hpp"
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
    std::vector<std::string> set;
    bool derivatives = false;
    ModelOptions model_options;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "codegen", "Write a C++ header (needs only Eigen) evaluating D, C qd, G and inverse dynamics for one robot");
  sub->add_option("MODEL", o->model, "Model file (.yaml or .urdf)")->required();
  sub->add_option("-o,--output", o->output, "Folder to write NAME.hpp into (created if missing)")->required();
  sub->add_option("--name", o->name, "Namespace and file name (default: the model's name)");
  sub->add_flag("--derivatives", o->derivatives,
                "Also inverse_dynamics_derivatives(q, v, a, dtau_dq, dtau_dv): the analytic partials, unrolled "
                "(about six times inverse dynamics' code)");
  sub->add_option("--set", o->set, "Override parameters: m_leg=6,l_leg=0.9");
  sub->add_option("--format", o->format, "text (a line on stderr) or json (a report on stdout)")
      ->check(CLI::IsMember({"text", "json"}));
  add_model_options(sub, o->model_options);
  sub->footer(
      "The header defines eom_generated::NAME::{nq, nv, mass_matrix, coriolis_vector, gravity, "
      "inverse_dynamics}\n(with --derivatives also inverse_dynamics_derivatives) on raw arrays and on Eigen vectors. Fixed-joint links are lumped first; "
      "constants within 1e-14 of 0 or +-1 are taken as exact.");
  return [o, sub] {
    if (!sub->parsed()) return;
    const ParameterValues overrides = parse_overrides(o->set);
    const Model model = load_model_for_cli(o->model, o->model_options, overrides);
    const std::string name = identifier(o->name.empty() ? (model.name.empty() ? "robot" : model.name) : o->name);
    std::error_code error;
    std::filesystem::create_directories(o->output, error);
    if (error) throw InputError({o->output, 0}, "cannot create the output folder: " + error.message());
    GeneratedCodeStats stats;
    const std::string header = generate_dynamics_header(model, name, &stats, o->derivatives);
    const std::string path = (std::filesystem::path(o->output) / (name + ".hpp")).string();
    write_output(path, header);
    if (o->format == "json") {
      nlohmann::json j;
      j["model"] = model.name;
      j["file"] = path;
      j["namespace"] = "eom_generated::" + name;
      j["nq"] = model.nq;
      j["nv"] = model.nv;
      j["functions"] = {"mass_matrix", "coriolis_vector", "gravity", "inverse_dynamics"};
      j["operations"] = {{"mass_matrix", stats.mass_matrix},
                         {"coriolis_vector", stats.coriolis_vector},
                         {"gravity", stats.gravity},
                         {"inverse_dynamics", stats.inverse_dynamics}};
      if (o->derivatives) {
        j["functions"].push_back("inverse_dynamics_derivatives");
        j["operations"]["inverse_dynamics_derivatives"] = stats.inverse_dynamics_derivatives;
      }
      write_output("", j.dump(2) + "\n");
      return;
    }
    report_after_commit(fmt::format("wrote {} (nq {}, nv {}; operations: D {}, C qd {}, G {}, inverse dynamics {}{})", path,
                                    model.nq, model.nv, stats.mass_matrix, stats.coriolis_vector, stats.gravity,
                                    stats.inverse_dynamics,
                                    o->derivatives ? fmt::format(", its partials {}", stats.inverse_dynamics_derivatives)
                                                   : std::string()));
  };
}

}  // namespace eom::cli
