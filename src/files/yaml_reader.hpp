// Internal: reading YAML nodes with "file:line: ..." errors, shared by the
// model-file and energy-file readers.
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "eom/core/error.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/symbolic/model_spec.hpp"
#include "eom/io/text_file.hpp"

namespace eom {

class Reader {
 public:
  /// `root` is indexed so that a value is reported at its key's line: for
  /// "joint:" followed by an indented block, yaml-cpp marks the block at its
  /// first entry, one line below what the user sees as the joint.
  Reader(std::string file, const YAML::Node& root) : file_(std::move(file)) { index(root, 0); }

  SourceLocation at(const YAML::Node& node) const {
    // only collections: a block's first key starts where the block does
    const auto key = node.IsScalar() ? key_line_.end() : key_line_.find(node.Mark().pos);
    if (key != key_line_.end()) return {file_, key->second};
    return {file_, node.Mark().line >= 0 ? node.Mark().line + 1 : 0};
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(at(node), message);
  }

  // A mapping whose keys are all in `allowed`, none repeated.
  void expect_map(const YAML::Node& node, const std::string& what,
                  const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(item.first, "unknown key '" + key + "' in " + what + did_you_mean(key, allowed));
      }
      if (!seen.insert(key).second) fail(item.first, "repeated key '" + key + "' in " + what);
    }
  }

  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a single value");
    return node.Scalar();
  }

  /// Named numbers every expression of the file may use besides the symbols
  /// each call passes (a hybrid file's parameters); those win on a clash.
  void set_constants(SymbolTable constants) { constants_ = std::move(constants); }

  GiNaC::ex expression(const YAML::Node& node, const std::string& what,
                       const SymbolTable& symbols,
                       const std::set<std::string>& extra_functions = {}) const {
    const std::string s = text(node, what);
    try {
      if (!constants_.empty()) {
        SymbolTable all = constants_;
        for (const auto& [name, value] : symbols) all[name] = value;
        return parse_expression(s, all, extra_functions);
      }
      return parse_expression(s, symbols, extra_functions);
    } catch (const ExpressionError& e) {
      fail(node, what + " '" + (s.size() > 60 ? s.substr(0, 60) + "..." : s) + "': " + e.what() +
                     (e.column() > 0 ? " (column " + std::to_string(e.column()) + ")" : ""));
    }
  }

  Expr3 vector3(const YAML::Node& node, const std::string& what,
                const SymbolTable& symbols) const {
    if (!node.IsSequence() || node.size() != 3) {
      fail(node, what + " must be a list of 3 values, like [0, 0, 1]");
    }
    return {expression(node[0], what, symbols), expression(node[1], what, symbols),
            expression(node[2], what, symbols)};
  }

 private:
  void index(const YAML::Node& node, int depth) {
    if (depth > 600) return;  // yaml-cpp refuses 500 levels already
    // an alias is the node it names: visit each collection once (a YAML
    // alias bomb nests aliases, 9 levels of 9 are 9^9 visits otherwise)
    // (an alias has its anchor's mark: the position identifies the node)
    if ((node.IsMap() || node.IsSequence()) && !visited_.insert(node.Mark().pos).second) return;
    if (node.IsMap()) {
      for (const auto& item : node) {
        if (item.second.IsMap() || item.second.IsSequence()) {
          key_line_.emplace(item.second.Mark().pos, item.first.Mark().line + 1);
        }
        index(item.second, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) index(item, depth + 1);
    }
  }

  std::string file_;
  SymbolTable constants_;
  std::map<int, int> key_line_;  // position of a collection value -> line of its key
  std::set<int> visited_;        // positions of the collections indexed
};

/// Parses YAML text; a syntax error becomes "file:line: malformed YAML: ...".
inline YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    check_text(text, file);
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0}, "malformed YAML: nested more than 500 levels deep");
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0}, "malformed YAML: " + e.msg);
  }
}

/// Reads `parameters:` (name: value, each value may use the earlier names)
/// into `out`, adding each symbol to `symbols`.
inline void read_parameters(const Reader& r, const YAML::Node& node, SymbolTable& symbols,
                            std::vector<ParameterSpec>& out) {
  if (!node) return;
  if (!node.IsMap()) r.fail(node, "'parameters' must map names to values, like 'm_leg: 5'");
  for (const auto& item : node) {
    ParameterSpec p;
    p.name = item.first.as<std::string>();
    p.where = r.at(item.first);
    if (symbols.count(p.name) != 0) r.fail(item.first, "parameter '" + p.name + "' is defined twice");
    if (p.name == "pi" || p.name == "world") r.fail(item.first, "'" + p.name + "' is a reserved name");
    p.value = r.expression(item.second, "parameter '" + p.name + "'", symbols);
    p.symbol = GiNaC::symbol(p.name);
    symbols[p.name] = p.symbol;
    out.push_back(p);
  }
}

// `contacts:` (a list of {name, link, point, type}) and `relabel:` (each
// coordinate's new value, affine in the old ones) of a model, contact or
// hybrid file, added to `spec`; `params` are the symbols expressions may use.
void read_contacts(const Reader& r, const YAML::Node& node, const SymbolTable& params, ModelSpec& spec);
void read_relabel(const Reader& r, const YAML::Node& node, const SymbolTable& params, ModelSpec& spec);

}  // namespace eom
