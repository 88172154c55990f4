// eom compile: a hybrid file and its model as a compiled system (.eomc), for
// programs linked to eom::simulation alone; and reading either kind of file
// for simulate and gait.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/core/error.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/io/text_file.hpp"
#include "eom/simulation/compiled_system.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {

HybridFile read_hybrid_input(const std::string& path, const std::vector<std::string>& set) {
  if (!has_extension(path, ".eomc")) return read_hybrid_yaml(path, parse_overrides(set));
  if (!set.empty()) throw InputError({"--set", 0}, "a compiled system has its parameters fixed: compile it again with --set");
  return hybrid_file_of(read_compiled_system(path), path);
}

Run add_compile(CLI::App& app) {
  struct Options {
    std::string file, output, format = "text";
    std::vector<std::string> set;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "compile", "Compile a hybrid system file and its model into a .eomc file that eom::simulation reads without GiNaC");
  sub->add_option("FILE", o->file, "Hybrid system file (.yaml)")->required();
  sub->add_option("-o,--output", o->output, "The compiled system (.eomc)")->required();
  sub->add_option("--set", o->set, "Parameter value, NAME=VALUE (repeatable)");
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  return [o, sub] {
    if (!sub->parsed()) return;
    if (!has_extension(o->output, ".eomc")) throw InputError({"--output", 0}, "a compiled system goes to an .eomc file");
    CompiledSystem c = compiled_system_of(read_hybrid_yaml(o->file, parse_overrides(o->set)));
    c.source = o->file;  // as given
    const std::string text = compiled_system_text(c);
    write_output(o->output, text);
    int instructions = 0;
    for (const Domain& d : c.system.domains) {
      instructions += d.controller.torque.num_instructions() + d.controller.virtual_constraints.num_instructions();
    }
    for (const Transition& t : c.system.transitions) instructions += t.guard.num_instructions();
    if (o->format == "json") {
      nlohmann::ordered_json j;
      j["source"] = o->file;
      j["output"] = o->output;
      j["format_version"] = kCompiledSystemVersion;
      j["model"] = c.system.model.name;
      j["domains"] = c.system.domains.size();
      j["transitions"] = c.system.transitions.size();
      j["instructions"] = instructions;
      j["bytes"] = text.size();
      write_output("", j.dump(2) + "\n");
    } else {
      write_output("", fmt::format("{}: {} ({} domains, {} transitions, {} compiled instructions) -> {} ({} bytes)\n",
                                   o->file, c.system.model.name, c.system.domains.size(), c.system.transitions.size(),
                                   instructions, o->output, text.size()));
    }
  };
}

}  // namespace eom::cli
