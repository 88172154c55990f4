// Scalar expressions as users write them in model files and on the command
// line: "l_leg/2", "sqrt(3)/2", "150deg", "pi/6", "th1 - th3 + pi".
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>

#include <ginac/ginac.h>

namespace eom {

/// Names an expression may use, each bound to a GiNaC symbol or value.
using SymbolTable = std::map<std::string, GiNaC::ex>;

/// A malformed expression; column is 1-based within the text.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(int column, const std::string& message)
      : std::runtime_error(message), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

/// Parses `text` into a GiNaC expression.
///
/// Grammar: numbers (decimals become exact rationals, so 9.81 is 981/100),
/// the operators + - * / ^, parentheses, the functions sin cos tan asin acos
/// atan atan2 sinh cosh tanh exp log sqrt abs, the constant pi, and the names
/// in `symbols`. A number may carry a unit, `deg` (times pi/180) or `rad`.
/// `extra_functions` names further GiNaC functions allowed (e.g. "dt").
/// Throws ExpressionError naming the column of the first problem.
GiNaC::ex parse_expression(std::string_view text, const SymbolTable& symbols,
                           const std::set<std::string>& extra_functions = {});

/// The value of an expression with no free symbols. Throws ExpressionError
/// (column 0) if a symbol remains or the value is not a finite real number.
double expression_value(const GiNaC::ex& e);

/// expression_value(e.subs(values)). Exact substitution can make GiNaC compute
/// an enormous exact power (2^(-88022558/100000)); that, like any number
/// beyond the allocation cap, is an ExpressionError, never std::bad_alloc.
double expression_value_at(const GiNaC::ex& e, const GiNaC::ex& values);

}  // namespace eom
