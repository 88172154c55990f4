// A lexer and grammar check in front of GiNaC's parser. GiNaC builds the
// expression; this layer adds what its parser lacks for users: the column of an
// error, exact decimals, units, `pi`, and a suggestion for a misspelt name.
#include "eom/symbolic/expression.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include <cln/malloc.h>

#include "eom/core/error.hpp"

namespace eom {
namespace {

// GiNaC computes exact powers eagerly (2681^-(0*8407*...)); CLN then asks for
// gigabytes. Refuse any single CLN block over 4 MB (a 30-million-digit number): the parse fails with an
// error instead of exhausting memory (a fuzzer found such inputs).
void* bounded_cln_malloc(std::size_t size) {
  if (size > (std::size_t{1} << 22)) throw std::bad_alloc();
  void* p = std::malloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
const bool kBoundedCln = [] {
  cln::malloc_hook = bounded_cln_malloc;
  return true;
}();

}  // namespace
}  // namespace eom

#if defined(__SANITIZE_ADDRESS__)
// Under LeakSanitizer (make test-sanitize): GiNaC and CLN keep caches that
// they never free; those are not eom's leaks.
extern "C" const char* __lsan_default_suppressions() {
  // urdfdom: a URDF with a closed loop leaves its model in a shared_ptr cycle
  return "leak:libginac.so\nleak:libcln.so\nleak:liburdfdom_model.so\n";
}
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace eom {
namespace {

constexpr std::size_t kMaxDepth = 200;

const std::set<std::string>& function_names() {
  static const std::set<std::string> names = {"sin",  "cos",  "tan",  "asin", "acos",
                                              "atan", "atan2", "sinh", "cosh", "tanh",
                                              "exp",  "log",  "sqrt", "abs"};
  return names;
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// "12.5e-3" -> "(125/10000)": GiNaC reads decimals as floats, users mean exact.
std::string exact_number(std::string_view literal) {
  std::string mantissa;
  long exponent = 0;
  std::size_t i = 0;
  bool after_point = false;
  for (; i < literal.size() && literal[i] != 'e' && literal[i] != 'E'; ++i) {
    if (literal[i] == '.') {
      after_point = true;
    } else {
      mantissa += literal[i];
      if (after_point) --exponent;
    }
  }
  if (i < literal.size()) {
    // the exponent, capped: 1e400 overflows a double anyway, and 1e88888 would
    // spell out 88888 zeros (a fuzzer found it)
    long e = 0;
    bool negative = false;
    std::size_t j = i + 1;
    if (j < literal.size() && (literal[j] == '+' || literal[j] == '-')) negative = literal[j++] == '-';
    for (; j < literal.size(); ++j) {
      e = e * 10 + (literal[j] - '0');
      if (e > 400) throw ExpressionError(0, "number '" + std::string(literal) + "' is out of range");
    }
    exponent += negative ? -e : e;
  }
  if (std::abs(exponent) > 400 + static_cast<long>(mantissa.size())) {
    throw ExpressionError(0, "number '" + std::string(literal) + "' is out of range");
  }
  while (mantissa.size() > 1 && mantissa[0] == '0') mantissa.erase(0, 1);
  if (exponent >= 0) return "(" + mantissa + std::string(exponent, '0') + ")";
  return "(" + mantissa + "/1" + std::string(-exponent, '0') + ")";
}

}  // namespace

GiNaC::ex parse_expression(std::string_view text, const SymbolTable& symbols,
                           const std::set<std::string>& extra_functions) {
  std::string out;  // the same expression in GiNaC's syntax
  std::vector<int> open_parens;  // columns of unclosed '('
  bool expect_operand = true;    // grammar state: operand next, or operator next
  // An exponent binds alone, as in MATLAB and Python: 2^-2*3 = (2^-2)*3,
  // where GiNaC's grammar would read 2^(-(2*3)), and a^b^c = a^(b^c) (as in
  // Python and in print), which GiNaC refuses. Each exponent is wrapped in
  // parentheses, closed at the next operator other than '^' at the same depth
  // (recorded here).
  std::vector<std::size_t> close_exponent_at;
  const auto close_exponents = [&] {
    while (!close_exponent_at.empty() && close_exponent_at.back() == open_parens.size()) {
      out += ')';
      close_exponent_at.pop_back();
    }
  };
  std::size_t i = 0;
  const auto column = [&](std::size_t at) { return static_cast<int>(at) + 1; };
  // GiNaC's parser and evaluator recurse: bound the nesting (parentheses and
  // powers) and runs of unary signs; no model needs more than a few levels
  std::size_t unary_run = 0;
  const auto check_depth = [&](std::size_t at) {
    if (open_parens.size() + close_exponent_at.size() > kMaxDepth) {
      throw ExpressionError(column(at), "nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)");
    }
  };

  std::vector<std::string> known(function_names().begin(), function_names().end());
  known.insert(known.end(), extra_functions.begin(), extra_functions.end());
  known.push_back("pi");
  for (const auto& [name, value] : symbols) known.push_back(name);

  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (c != '+' && c != '-') unary_run = 0;
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      // number, then an optional exponent and an optional unit
      if (!expect_operand) throw ExpressionError(column(start), "expected an operator before number");
      while (i < text.size() && (is_digit(text[i]) || text[i] == '.')) ++i;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && is_digit(text[j])) {
          i = j;
          while (i < text.size() && is_digit(text[i])) ++i;
        }
      }
      const std::string_view literal = text.substr(start, i - start);
      if (literal.find('.') != literal.rfind('.')) {
        throw ExpressionError(column(start), "malformed number '" + std::string(literal) + "'");
      }
      try {
        out += exact_number(literal);
      } catch (const ExpressionError& e) {
        throw ExpressionError(column(start), e.what());
      }
      if (i < text.size() && is_ident_start(text[i])) {
        const std::size_t unit_start = i;
        while (i < text.size() && is_ident_char(text[i])) ++i;
        const std::string unit(text.substr(unit_start, i - unit_start));
        if (unit == "deg") {
          out += "*(Pi/180)";
        } else if (unit != "rad") {
          throw ExpressionError(column(unit_start), "unknown unit '" + unit +
                                                        "' (units are deg and rad; write 2*pi, "
                                                        "not 2pi)");
        }
      }
      expect_operand = false;
    } else if (is_ident_start(c)) {
      while (i < text.size() && is_ident_char(text[i])) ++i;
      const std::string name(text.substr(start, i - start));
      if (!expect_operand) {
        throw ExpressionError(column(start), "expected an operator before '" + name + "'");
      }
      std::size_t next = i;
      while (next < text.size() && std::isspace(static_cast<unsigned char>(text[next]))) ++next;
      const bool call = next < text.size() && text[next] == '(';
      if (call) {
        if (function_names().count(name) == 0 && extra_functions.count(name) == 0) {
          throw ExpressionError(column(start), "unknown function '" + name + "'" +
                                                   did_you_mean(name, known));
        }
        out += name;
        expect_operand = true;  // the '(' follows
        continue;
      }
      if (name == "pi") {
        out += "Pi";
      } else if (symbols.count(name) != 0) {
        out += name;
      } else if (name == "nan" || name == "inf" || name == "NaN" || name == "Inf") {
        throw ExpressionError(column(start), "'" + name + "' is not a finite number");
      } else {
        throw ExpressionError(column(start), "unknown symbol '" + name + "'" +
                                                 did_you_mean(name, known));
      }
      expect_operand = false;
    } else if (c == '(') {
      if (!expect_operand) throw ExpressionError(column(start), "expected an operator before '('");
      open_parens.push_back(column(start));
      check_depth(start);
      out += c;
      ++i;
    } else if (c == ')' || c == ',') {
      if (expect_operand) throw ExpressionError(column(start), std::string("expected a value before '") + c + "'");
      if (open_parens.empty()) throw ExpressionError(column(start), std::string("unmatched '") + c + "'");
      close_exponents();
      if (c == ')') open_parens.pop_back();
      out += c;
      expect_operand = c == ',';
      ++i;
    } else if (c == '+' || c == '-') {
      if (!expect_operand) {
        close_exponents();
        unary_run = 0;
      } else if (++unary_run > kMaxDepth) {
        throw ExpressionError(column(start), "too many signs in a row");
      }
      out += c;  // binary, or unary where an operand is expected
      expect_operand = true;
      ++i;
    } else if (c == '*' || c == '/' || c == '^') {
      if (expect_operand) throw ExpressionError(column(start), std::string("expected a value before '") + c + "'");
      if (c != '^') close_exponents();
      if (c == '^') {
        // GiNaC raises exact numbers to integer powers eagerly: x^94734369833440 would
        // exhaust memory (a fuzzer found it); no model needs a literal power above 1000
        std::size_t j = i + 1;
        while (j < text.size() && (std::isspace(static_cast<unsigned char>(text[j])) || text[j] == '+' || text[j] == '-')) ++j;
        std::size_t digits = 0;
        double magnitude = 0;
        while (j + digits < text.size() && is_digit(text[j + digits])) {
          magnitude = magnitude * 10 + (text[j + digits] - '0');
          ++digits;
        }
        if (magnitude > 1000) throw ExpressionError(column(j), "exponent too large (at most 1000)");
      }
      out += c;
      if (c == '^') {
        // every exponent is wrapped, closed at the next operator other than '^'
        // at the same depth: a^b^c = a^(b^c), 2^-2*3 = (2^-2)*3
        out += '(';
        close_exponent_at.push_back(open_parens.size());
        check_depth(start);
      }
      expect_operand = true;
      ++i;
    } else {
      throw ExpressionError(column(start), std::string("unexpected character '") + c + "'");
    }
  }
  close_exponents();
  if (out.empty()) throw ExpressionError(1, "empty expression");
  if (expect_operand) throw ExpressionError(column(text.size()), "expression ends too early");
  if (!open_parens.empty()) throw ExpressionError(open_parens.back(), "unclosed '('");

  GiNaC::symtab table;
  for (const auto& [name, value] : symbols) table[name] = value;
  GiNaC::parser reader(table);
  reader.strict = true;
  try {
    return reader(out);
  } catch (const std::bad_alloc&) {
    throw ExpressionError(1, "a number in this expression is too large to compute exactly");
  } catch (const std::exception& e) {
    // the checks above should leave nothing for GiNaC to reject (e.g. atan2(1))
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    // GiNaC simplifies as it reads: x/0, 0^-1, (q1 - q1)^-1 fail there
    if (what.find("division by zero") != std::string::npos) throw ExpressionError(1, "division by zero in '" + std::string(text) + "'");
    throw ExpressionError(1, "malformed expression: " + what);
  }
}

double expression_value_at(const GiNaC::ex& e, const GiNaC::ex& values) {
  GiNaC::ex substituted;
  try {
    substituted = e.subs(values);
  } catch (const std::bad_alloc&) {
    throw ExpressionError(0, "a number in this expression is too large to compute exactly");
  } catch (const std::domain_error&) {  // GiNaC::pole_error: 0^-1 once the values are in
    throw ExpressionError(0, "the expression divides by zero at these values");
  } catch (const std::runtime_error&) {  // CLN's floating-point overflow and underflow
    throw ExpressionError(0, "a number in this expression is too large to evaluate");
  }
  return expression_value(substituted);
}

double expression_value(const GiNaC::ex& e) {
  GiNaC::ex value;
  try {
    value = GiNaC::evalf(e);
  } catch (const std::bad_alloc&) {
    throw ExpressionError(0, "a number in this expression is too large to compute exactly");
  } catch (const std::domain_error&) {
    throw ExpressionError(0, "the expression divides by zero");
  } catch (const std::runtime_error&) {  // CLN: floating point overflow (9^-22^9^9^92deg, found by the fuzzer)
    throw ExpressionError(0, "a number in this expression is too large to evaluate");
  }
  if (!GiNaC::is_a<GiNaC::numeric>(value)) {
    throw ExpressionError(0, "expression '" + [&] {
      std::ostringstream s;
      s << e;
      return s.str();
    }() + "' has free symbols; it needs a value");
  }
  const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(value);
  if (!n.is_real()) throw ExpressionError(0, "value is not a real number");
  const double d = n.to_double();
  if (!std::isfinite(d)) throw ExpressionError(0, "value is not finite");
  return d;
}

}  // namespace eom
