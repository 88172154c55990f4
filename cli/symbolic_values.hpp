// Command-line values that may be symbolic: "12", "m1/6*h^2", "40 0 0; 0 20 0; 0 0 52".
// Unknown names become symbols, so the same commands give numbers or closed forms.
#pragma once

#include <string>
#include <vector>

#include "eom/symbolic/expression.hpp"
#include "eom/spatial/types.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom::cli {

/// Parses one value; identifiers that are not functions or pi become symbols
/// (shared through `symbols`). Errors name the option.
TrigPoly parse_value(const std::string& option, const std::string& text, SymbolTable& symbols);

/// Parses exactly `count` values (spaces or commas between them).
std::vector<TrigPoly> parse_values(const std::string& option, const std::string& text, std::size_t count,
                                   SymbolTable& symbols);

/// A 3x3 matrix: "a b c; d e f; g h i" (rows by ';'), or 6 values
/// "ixx iyy izz ixy ixz iyz" for a symmetric tensor, or 3 for a diagonal.
Mat3<TrigPoly> parse_matrix3(const std::string& option, const std::string& text, SymbolTable& symbols);

/// A number for printing: integers and short decimals as numbers, the rest as
/// an expression.
std::string format_value(const TrigPoly& value, int precision = 6);

/// Rows of right-aligned entries.
std::string format_matrix(const std::vector<std::vector<std::string>>& rows, int indent = 4);

}  // namespace eom::cli
