// Reading hybrid files (private to the files room): YAML values as numbers,
// contacts, domains and compiled expressions, every mistake at its line.
// Shared by hybrid_file.cpp and optimize_section.cpp.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include "eom/symbolic/compile_program.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/simulation/hybrid_system.hpp"
#include "yaml_reader.hpp"

namespace eom::hybrid_reader {

inline double number(const Reader& r, const YAML::Node& node, const std::string& what) {
  double v = 0;
  try {
    v = expression_value(r.expression(node, what, {}));
  } catch (const ExpressionError& e) {
    r.fail(node, what + " '" + r.text(node, what) + "': " + e.what());
  }
  if (!std::isfinite(v)) r.fail(node, what + " is not finite");
  return v;
}

inline bool boolean(const Reader& r, const YAML::Node& node, const std::string& what) {
  const std::string v = r.text(node, what);
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  r.fail(node, what + " is true or false, not '" + (v.size() > 40 ? v.substr(0, 40) + "..." : v) + "'");
}

// A number >= `low` (or > low when `strict`).
inline double bounded(const Reader& r, const YAML::Node& node, const std::string& what, double low, bool strict) {
  const double v = number(r, node, what);
  if (strict ? !(v > low) : !(v >= low)) r.fail(node, fmt::format("{} must be {} {}, not {:.6g}", what, strict ? ">" : ">=", low, v));
  return v;
}

// a count: >= low, then whole and at most high
inline int whole_number(const Reader& r, const YAML::Node& node, const std::string& what, int low, int high) {
  const double v = bounded(r, node, what, low, false);
  if (v != std::floor(v) || v > high) r.fail(node, fmt::format("{} must be a whole number from {} to {}, not {:.6g}", what, low, high, v));
  return static_cast<int>(v);
}

inline Eigen::VectorXd numbers(const Reader& r, const YAML::Node& node, const std::string& what, int size) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != size) {
    r.fail(node, what + " must be a list of " + std::to_string(size) + " values");
  }
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) v[k] = number(r, node[static_cast<std::size_t>(k)], what);
  return v;
}

inline ContactSet contacts(const Reader& r, const YAML::Node& node, const Model& model, const std::string& what) {
  std::vector<std::string> names;
  if (node.IsScalar()) {
    names.push_back(node.Scalar());
  } else if (node.IsSequence()) {
    for (const auto& n : node) names.push_back(r.text(n, what));
  } else {
    r.fail(node, what + " must be a contact name or a list of them");
  }
  try {
    return model.contacts(names);
  } catch (const ArgumentError& e) {
    r.fail(node, what + ": " + e.what());
  }
}

inline int domain_index(const Reader& r, const YAML::Node& node, const std::vector<Domain>& domains) {
  const std::string name = r.text(node, "domain name");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < domains.size(); ++k) {
    if (domains[k].name == name) return static_cast<int>(k);
    names.push_back(domains[k].name);
  }
  r.fail(node, "no domain '" + name + "'" + did_you_mean(name, names));
}

// The names user expressions may use: the coordinates, their velocities
// NAMEdot, the hybrid file's parameters, and `extra` (t, theta).
struct Names {
  std::vector<GiNaC::symbol> q, qd;
  SymbolTable table;
};

inline Names names(const Model& model, const ParameterValues& parameters) {
  Names n;
  for (const auto& [name, value] : parameters) n.table[name] = GiNaC::numeric(value);
  for (const std::string& c : model.coordinate_name) {
    n.q.emplace_back(c);
    n.qd.emplace_back(c + "dot");
    n.table[c] = n.q.back();
    n.table[c + "dot"] = n.qd.back();
  }
  return n;
}

inline std::vector<GiNaC::symbol> concat(std::vector<GiNaC::symbol> a, const std::vector<GiNaC::symbol>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline ExpressionProgram compile(const Reader& r, const YAML::Node& node, const std::vector<GiNaC::ex>& outputs,
                          const std::vector<GiNaC::symbol>& inputs) {
  try {
    return compile_program(outputs, inputs);
  } catch (const ArgumentError& e) {
    r.fail(node, e.what());
  }
}

}  // namespace eom::hybrid_reader
