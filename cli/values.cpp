#include "values.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include <unistd.h>

#include "eom/core/check.hpp"
#include "eom/core/error.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/exact_numbers.hpp"
#include "eom/symbolic/trig_poly.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/files/yaml.hpp"
#include <iostream>

namespace eom::cli {
namespace {

bool is_operator(char c) { return c == '+' || c == '-' || c == '*' || c == '/' || c == '^'; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
}

}  // namespace

std::function<std::string(std::size_t)> coordinates_hint(const Model& model, const ModelOptions& options,
                                                         bool velocities) {
  const int n = velocities ? model.nv : model.nq;
  const bool can_float = !options.floating_base && model.nlink > 0 && model.joint_type[0] == JointType::kFixed;
  return [=](std::size_t got) -> std::string {
    if (can_float && static_cast<int>(got) == n + (velocities ? 6 : 7)) {
      return velocities ? "; with --floating-base the base's 6 velocities come first"
                        : "; with --floating-base the base's 7 coordinates (x y z qx qy qz qw) come first";
    }
    return "";
  };
}

std::function<std::string(std::size_t)> inputs_hint(const Model& model) {
  const bool none = model.nu == 0;
  return [none](std::size_t) -> std::string {
    return none ? "; the model has no inputs: list the actuated coordinates under 'actuated:' in the model file" : "";
  };
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, const std::string& name) {
  if (!value.allFinite()) {
    throw ArgumentError(name + " is not finite (overflow): the model's or the state's numbers are too large "
                               "for double precision");
  }
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(' ');
    if (b == std::string::npos) continue;
    out.push_back(item.substr(b, item.find_last_not_of(' ') - b + 1));
  }
  return out;
}

std::vector<std::string> split_values(const std::string& text) {
  // words at parenthesis depth 0, split on commas and white space
  std::vector<std::string> words;
  std::vector<bool> comma_before;  // the word follows a comma
  std::string word;
  int depth = 0;
  bool comma = false;
  const auto flush = [&] {
    if (!word.empty()) {
      words.push_back(word);
      comma_before.push_back(comma);
      comma = false;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == ',' || std::isspace(static_cast<unsigned char>(c)))) {
      flush();
      if (c == ',') comma = true;
      continue;
    }
    word += c;
  }
  flush();
  // glue words across a binary operator standing alone or at a word's edge
  std::vector<std::string> values;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    const bool glue_to_previous =
        !values.empty() && !comma_before[i] &&
        (is_operator(values.back().back()) ||
         (w.size() == 1 && is_operator(w[0])) || w[0] == '*' || w[0] == '/' || w[0] == '^');
    if (glue_to_previous) {
      values.back() += w;
    } else {
      values.push_back(w);
    }
  }
  return values;
}

Eigen::VectorXd parse_vector(const std::string& option, const std::string& text,
                             const std::vector<std::string>& names,
                             const std::function<std::string(std::size_t)>& hint) {
  const std::vector<std::string> values = split_values(text);
  if (values.size() != names.size()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : " ") + n;
    if (list.size() > 200) list = list.substr(0, 200) + " ...";
    throw InputError({option, 0}, fmt::format("expected {} values ({}), got {}{}", names.size(), list,
                                              values.size(), hint ? hint(values.size()) : ""));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    try {
      out[static_cast<Eigen::Index>(k)] = expression_value(parse_expression(values[k], {}));
    } catch (const ExpressionError& e) {
      throw InputError({option, 0}, fmt::format("value {} ({}) '{}': {}", k + 1, names[k],
                                                values[k].size() > 60 ? values[k].substr(0, 60) + "..." : values[k], e.what()));
    }
  }
  return out;
}

namespace {

Model read_and_build(const std::string& path, const ModelOptions& options, const ParameterValues& overrides,
                     ModelSpec& spec, std::vector<std::string>* warnings_out, bool exact = false) {
  std::vector<std::string> warnings;
  spec = read_model_spec(path, &warnings, ExactOptions{exact && !options.no_snap, &warnings});
  if (options.strict) spec.degenerate_inertia_is_warning = false;
  if (!options.contacts_file.empty()) read_contacts_yaml(options.contacts_file, spec);
  spec.contacts.insert(spec.contacts.end(), options.contact_definitions.begin(), options.contact_definitions.end());
  if (options.floating_base) add_floating_base(spec);
  const Model model = build_model(spec, overrides, &warnings);  // errors first, then warnings
  if (warnings_out != nullptr) {
    *warnings_out = warnings;
  } else {
    for (const std::string& w : warnings) std::cerr << w << "\n";
  }
  return model;
}

}  // namespace

std::vector<std::string> contact_names(const std::string& option, const std::vector<std::string>& words,
                                       ModelOptions& options) {
  std::vector<std::string> names;
  for (const std::string& list : words) {
    // "a=L@0,0,1,b=M": commas separate contacts, except inside a point
    std::vector<std::string> items;
    for (const std::string& item : split_list(list)) {
      const bool coordinate = !item.empty() && (std::isdigit(static_cast<unsigned char>(item[0])) != 0 ||
                                                std::string("+-.(").find(item[0]) != std::string::npos);
      if (coordinate && !items.empty() && items.back().find('@') != std::string::npos) {
        items.back() += "," + item;
      } else {
        items.push_back(item);
      }
    }
    for (const std::string& w : items) {
      const std::size_t eq = w.find('=');
      if (eq == std::string::npos) {
        names.push_back(w);
        continue;
      }
      ContactSpec c;
      c.where = {option, 0};
      c.name = trim(w.substr(0, eq));
      const std::size_t at = w.find('@', eq);
      c.link = trim(w.substr(eq + 1, at == std::string::npos ? std::string::npos : at - eq - 1));
      if (c.name.empty() || c.link.empty()) {
        throw InputError({option, 0}, "'" + w + "' should be NAME=LINK or NAME=LINK@x,y,z, like FL=FL_FOOT@0,0,-0.02");
      }
      if (at != std::string::npos) {
        const Eigen::VectorXd p = parse_vector(option, w.substr(at + 1), {"x", "y", "z"});
        for (int k = 0; k < 3; ++k) c.point[static_cast<std::size_t>(k)] = exact_decimal(p[k]);
      }
      const bool known = std::any_of(options.contact_definitions.begin(), options.contact_definitions.end(),
                                     [&](const ContactSpec& d) { return d.name == c.name; });
      if (!known) options.contact_definitions.push_back(c);
      names.push_back(c.name);
    }
  }
  return names;
}

void add_contacts_file_option(CLI::App* sub, ModelOptions& options) {
  sub->add_option("--contacts", options.contacts_file,
                  "A YAML file with 'contacts:' (and 'relabel:') to add to the model, as in model files");
}

ContactSet contact_set(const Model& model, const std::string& option, const std::vector<std::string>& names) {
  try {
    return model.contacts(names);
  } catch (const ArgumentError& e) {
    throw InputError({option, 0}, std::string(e.what()) +
                                      (model.ncontact == 0 ? "; define one with " + option + " NAME=LINK@x,y,z or --contacts FILE" : ""));
  }
}

void within_budget(double budget, const SourceLocation& where, const std::string& what, const std::string& suggestion,
                   const std::function<void()>& expand) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  bool shown = false;
  const auto progress = [&](double fraction) {
    if (!tty) return;
    shown = true;
    std::cerr << fmt::format("\reom: expanding {}: {:3.0f}% of the work budget", what, 100 * fraction) << std::flush;
  };
  try {
    const WorkBudget cap(budget, progress);
    expand();
  } catch (const WorkBudgetExceeded&) {
    if (shown) std::cerr << "\r\033[K" << std::flush;
    throw InputError(where, fmt::format("expanding {} exceeds the work budget ({:g} term products, a few seconds; "
                                        "its printout would be megabytes): {}, or raise --budget",
                                        what, budget, suggestion));
  }
  if (shown) std::cerr << "\r\033[K" << std::flush;
}

void add_budget_option(CLI::App* sub, double& budget) {
  sub->add_option("--budget", budget,
                  fmt::format("Work budget for expanding closed forms, in term products (default {:g}, a few seconds); "
                              "past it the command stops and says what to do instead", kDefaultBudget))
      ->check(positive_number());
}

void add_exact_options(CLI::App* sub, ModelOptions& options) {
  sub->add_flag("--no-snap", options.no_snap,
                "Keep URDF rpy angles as written (by default an angle that is a multiple of pi/4 to the precision "
                "it is written with, like 1.5708 or 3.14159265359, is taken exactly, with a note)");
}

void add_model_options(CLI::App* sub, ModelOptions& options) {
  sub->add_flag("--strict", options.strict, "Refuse degenerate inertias (URDF placeholders) instead of warning");
  sub->add_flag("--floating-base", options.floating_base,
                "Let the root link float: a free-flyer joint (q: x y z qx qy qz qw; v: linear and angular "
                "velocity in the base frame) replaces its weld to the world");
}

ModelSpec read_spec_for_cli(const std::string& path, const ModelOptions& options, const ParameterValues& overrides,
                            std::vector<std::string>* warnings) {
  ModelSpec spec;
  read_and_build(path, options, overrides, spec, warnings, true);
  return spec;
}

namespace {
CLI::Validator number_at_least(double low, bool strict, const char* name) {
  return CLI::Validator(
      [low, strict, name](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || (strict ? !(v > low) : !(v >= low))) {
          return fmt::format("must be a finite {} number, not '{}'", name, text.size() > 40 ? text.substr(0, 40) + "..." : text);
        }
        return "";
      },
      strict ? "POSITIVE" : "NONNEGATIVE");
}
}  // namespace

CLI::Validator non_negative_number() { return number_at_least(0, false, "non-negative"); }
CLI::Validator positive_number() { return number_at_least(0, true, "positive"); }

Model load_model_for_cli(const std::string& path, const ModelOptions& options, const ParameterValues& overrides,
                         std::vector<std::string>* warnings) {
  ModelSpec spec;
  return read_and_build(path, options, overrides, spec, warnings);
}

KeepSymbolic parse_keep(const std::string& text, const ModelSpec* spec) {
  KeepSymbolic keep;
  if (text.empty() && spec != nullptr) {
    keep.all = spec->symbolic_all;
    keep.names.insert(spec->symbolic.begin(), spec->symbolic.end());
    return keep;
  }
  for (const std::string& name : split_values(text)) {
    if (name == "all") keep.all = true;
    else if (name != "none") keep.names.insert(name);
  }
  return keep;
}

void set_initial_state(HybridFile& h, const std::string& q0, const std::string& qd0, const std::string& what) {
  const Model& model = h.system.model;
  const ModelOptions none;
  if (!q0.empty()) h.q0 = parse_vector("--q0", q0, model.coordinate_name, coordinates_hint(model, none, false));
  if (!qd0.empty()) h.qd0 = parse_vector("--qd0", qd0, model.velocity_name, coordinates_hint(model, none, true));
  if (h.q0.size() == 0) {
    throw InputError({h.file, 0}, "no " + what + ": give 'initial: {q: [...], qd: [...]}' in the file or --q0 and --qd0");
  }
  if (h.qd0.size() == 0) h.qd0 = Eigen::VectorXd::Zero(model.nv);
}

ParameterValues parse_overrides(const std::vector<std::string>& options) {
  ParameterValues overrides;
  for (const std::string& s : options) {
    for (const auto& [name, value] : parse_assignments(s)) overrides[name] = value;
  }
  return overrides;
}

ParameterValues parse_assignments(const std::string& text) {
  ParameterValues out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = start;
    for (int depth = 0; end < text.size() && (depth > 0 || text[end] != ','); ++end) {
      if (text[end] == '(') ++depth;
      if (text[end] == ')') --depth;
    }
    const std::string item = trim(text.substr(start, end - start));
    start = end + 1;
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      throw InputError({"--set", 0}, "'" + item + "' should be name=value, like m_leg=6");
    }
    const std::string name = trim(item.substr(0, eq));
    const std::string value = trim(item.substr(eq + 1));
    try {
      out[name] = expression_value(parse_expression(value, {}));
    } catch (const ExpressionError& e) {
      throw InputError({"--set", 0}, "value of '" + name + "' '" + value + "': " + e.what());
    }
  }
  return out;
}

}  // namespace eom::cli
