#include "symbolic_values.hpp"

#include <cctype>
#include <set>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "eom/core/error.hpp"
#include "eom/symbolic/expression_printer.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

// Symbols in the order the command line first names them: the printing order.
std::vector<GiNaC::symbol>& declared() {
  static std::vector<GiNaC::symbol> symbols;
  return symbols;
}

}  // namespace

TrigPoly parse_value(const std::string& option, const std::string& text, SymbolTable& symbols) {
  static const std::set<std::string> reserved = {"sin",  "cos",  "tan", "asin", "acos", "atan", "atan2", "sinh",
                                                 "cosh", "tanh", "exp", "log",  "sqrt", "abs",  "pi",    "deg", "rad"};
  // declare every free name as a symbol (a name glued to a number is a unit)
  for (std::size_t i = 0; i < text.size();) {
    if (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_') {
      const bool unit = i > 0 && (std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.');
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      const std::string name = text.substr(i, j - i);
      if (!unit && reserved.count(name) == 0 && symbols.count(name) == 0) {
        const GiNaC::symbol s(name);
        symbols[name] = s;
        declared().push_back(s);
      }
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    } else {
      ++i;
    }
  }
  try {
    const GiNaC::ex e = parse_expression(text, symbols);
    const GiNaC::ex v = GiNaC::evalf(e);
    if (GiNaC::is_a<GiNaC::numeric>(v)) expression_value(e);  // rejects inf, nan, complex
    return TrigPoly(e);
  } catch (const ExpressionError& e) {
    throw InputError({option, 0}, "'" + text + "': " + e.what());
  }
}

std::vector<TrigPoly> parse_values(const std::string& option, const std::string& text, std::size_t count,
                                   SymbolTable& symbols) {
  const std::vector<std::string> words = split_values(text);
  if (words.size() != count) {
    throw InputError({option, 0}, fmt::format("expected {} values, got {} in '{}'", count, words.size(), text));
  }
  std::vector<TrigPoly> out;
  for (const std::string& w : words) out.push_back(parse_value(option, w, symbols));
  return out;
}

Mat3<TrigPoly> parse_matrix3(const std::string& option, const std::string& text, SymbolTable& symbols) {
  Mat3<TrigPoly> m = Mat3<TrigPoly>::Zero();
  if (text.find(';') != std::string::npos) {
    std::vector<std::string> rows;
    std::stringstream in(text);
    std::string row;
    while (std::getline(in, row, ';')) rows.push_back(row);
    if (rows.size() != 3) throw InputError({option, 0}, "expected 3 rows separated by ';', got " + std::to_string(rows.size()));
    for (int r = 0; r < 3; ++r) {
      const std::vector<TrigPoly> v = parse_values(option, rows[r], 3, symbols);
      for (int c = 0; c < 3; ++c) m(r, c) = v[c];
    }
    return m;
  }
  const std::vector<std::string> words = split_values(text);
  if (words.size() == 3) {
    for (int k = 0; k < 3; ++k) m(k, k) = parse_value(option, words[k], symbols);
  } else if (words.size() == 6) {
    const std::vector<TrigPoly> v = parse_values(option, text, 6, symbols);
    m << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  } else if (words.size() == 9) {
    const std::vector<TrigPoly> v = parse_values(option, text, 9, symbols);
    m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  } else {
    throw InputError({option, 0}, "expected a 3x3 matrix: 'a b c; d e f; g h i', 6 values 'ixx iyy izz ixy ixz iyz' or 3 diagonal values, got " +
                                      std::to_string(words.size()) + " values");
  }
  return m;
}

std::string format_value(const TrigPoly& value, int precision) {
  const GiNaC::ex e = value.to_ex();
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (n.is_integer() && GiNaC::abs(n) < GiNaC::numeric("1000000000000000")) {
      std::ostringstream s;
      s << n;
      return s.str();
    }
  }
  const GiNaC::ex v = GiNaC::evalf(e);
  if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    const double x = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    // large or tiny: significant digits, not hundreds of places
    if (x != 0 && (!(std::abs(x) < 1e15) || std::abs(x) < std::pow(10.0, -precision))) return fmt::format("{:.{}g}", x, precision);
    std::string s = fmt::format("{:.{}f}", x, precision);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
  }
  return ExpressionPrinter(Syntax::kText, declared()).print(e);
}

std::string format_matrix(const std::vector<std::vector<std::string>>& rows, int indent) {
  std::size_t width = 0;
  for (const auto& row : rows)
    for (const auto& cell : row) width = std::max(width, cell.size());
  std::string out;
  for (const auto& row : rows) {
    out += std::string(static_cast<std::size_t>(indent), ' ');
    for (const auto& cell : row) out += fmt::format("{:>{}}", cell, width + 2);
    out += "\n";
  }
  return out;
}

}  // namespace eom::cli
