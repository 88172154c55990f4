// eom lagrange: closed forms from kinetic and potential energy (the seed's
// LagrangianDynamics as a command).
#include <sstream>

#include "commands.hpp"
#include "eom/files/energy_file.hpp"
#include "eom/symbolic/output.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {

Run add_lagrange(CLI::App& app) {
  struct Options {
    std::string file, format = "text", keep, output, only, name;
    std::vector<std::string> set;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "lagrange", "Closed forms of D, C, G, B from energies T(q, qd), U(q) and actuated quantities");
  sub->add_option("FILE", o->file, "Energy file (.yaml), see docs/model-format.md")->required();
  add_equation_output_options(sub, o->format, o->output);
  add_function_name_option(sub, o->name);
  sub->add_option("--keep-symbolic", o->keep, "Parameters left as symbols: m_leg,l_leg or all");
  sub->add_option("--set", o->set, "Override parameter values: m_leg=6");
  sub->add_option("--only", o->only, "Terms to print, e.g. D,G, or tau (D qdd + C qd + G) (default: all but tau)");
  sub->footer("D = d2T/dqd2, C by Christoffel symbols, G = dU/dq, B = (dq_act/dq)^T.\nExit status 2 on bad input.");
  return [o, sub] {
    if (!sub->parsed()) return;
    const ParameterValues overrides = parse_overrides(o->set);
    const KeepSymbolic keep = parse_keep(o->keep, nullptr);
    const EnergySpec spec = read_energy_yaml(o->file);
    const std::set<std::string> only = parse_only(o->only);
    Equations eq = lagrange_equations(spec, keep, overrides);
    if (only.count("tau") != 0) add_inverse_dynamics(eq);
    select_terms(eq, only);
    write_output(o->output, write_equations(eq, o->format, o->file, o->name));
  };
}

}  // namespace eom::cli
