#include "eom/symbolic/expression_printer.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

namespace eom {
namespace {

constexpr int kUnranked = 1 << 20;

bool is_negative_term(const GiNaC::ex& t) {
  if (GiNaC::is_a<GiNaC::numeric>(t)) return GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
  if (GiNaC::is_a<GiNaC::mul>(t)) {
    for (std::size_t i = 0; i < t.nops(); ++i) {
      if (GiNaC::is_a<GiNaC::numeric>(t.op(i))) return GiNaC::ex_to<GiNaC::numeric>(t.op(i)).is_negative();
    }
  }
  return false;
}

std::string shortest(double x) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  std::string s(buffer, r.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

void collect_symbols(const GiNaC::ex& e, std::set<GiNaC::ex, GiNaC::ex_is_less>& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out.insert(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace

ExpressionPrinter::ExpressionPrinter(Syntax syntax, const std::vector<GiNaC::symbol>& order,
                                     std::size_t state)
    : syntax_(syntax), state_(static_cast<int>(state)) {
  for (std::size_t i = 0; i < order.size(); ++i) rank_.emplace(order[i], static_cast<int>(i));
  // velocities follow the coordinates: names ending in "dot"
  velocity_ = state_;
  for (std::size_t i = 0; i < state && i < order.size(); ++i) {
    const std::string& n = order[i].get_name();
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "dot") == 0) {
      velocity_ = static_cast<int>(i);
      break;
    }
  }
}

void ExpressionPrinter::rename(const GiNaC::symbol& s, std::string name) { names_[s] = std::move(name); }

void ExpressionPrinter::substitute(const GiNaC::ex& e, std::string name) {
  substitutions_[e] = std::move(name);
}

std::string ExpressionPrinter::latex_name(const std::string& full) {
  std::string name = full, accent;
  for (const char* suffix : {"ddot", "dot"}) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      accent = s;
      name.erase(name.size() - s.size());
      break;
    }
  }
  std::string main = name, sub;
  if (const auto u = name.find('_'); u != std::string::npos) {
    main = name.substr(0, u);
    sub = "\\mathrm{" + name.substr(u + 1) + "}";
  } else {
    std::size_t d = name.size();
    while (d > 0 && std::isdigit(static_cast<unsigned char>(name[d - 1]))) --d;
    if (d > 0 && d < name.size()) {
      main = name.substr(0, d);
      sub = name.substr(d);
    }
  }
  static const std::set<std::string> greek = {"alpha", "beta",  "gamma", "delta", "epsilon", "zeta",
                                              "eta",   "theta", "kappa", "lambda", "mu",     "nu",
                                              "xi",    "rho",   "sigma", "tau",   "phi",     "psi",
                                              "omega", "chi"};
  if (main == "th") main = "theta";
  if (greek.count(main) != 0) {
    main = "\\" + main;
  } else if (main.size() > 1) {
    main = "\\mathrm{" + main + "}";
  }
  if (!accent.empty()) main = "\\" + accent + "{" + main + "}";
  return sub.empty() ? main : main + "_{" + sub + "}";
}

// Sort key of a term (factor = false) or a factor (factor = true).
std::vector<int> ExpressionPrinter::key(const GiNaC::ex& e, bool factor) const {
  std::set<GiNaC::ex, GiNaC::ex_is_less> symbols;
  collect_symbols(e, symbols);
  std::vector<int> state, parameters;
  for (const GiNaC::ex& s : symbols) {
    const auto it = rank_.find(s);
    const int r = it == rank_.end() ? kUnranked : it->second;
    (r < state_ ? state : parameters).push_back(r);
  }
  std::sort(state.begin(), state.end());
  std::sort(parameters.begin(), parameters.end());
  std::vector<int> out;
  if (factor) {
    // parameters, coordinates, functions, velocities, then sums
    int category = 0;
    if (!state.empty()) category = state.front() >= velocity_ ? 3 : 1;
    if (GiNaC::is_a<GiNaC::function>(e)) category = 2;
    if (GiNaC::is_a<GiNaC::add>(e)) category = 4;
    out.push_back(category);
  } else {
    out.push_back(state.empty() ? 0 : 1);  // parameter-only terms first
  }
  out.insert(out.end(), state.begin(), state.end());
  out.push_back(-1);
  out.insert(out.end(), parameters.begin(), parameters.end());
  out.push_back(-1);
  out.push_back(GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))
                    ? static_cast<int>(GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double())
                    : 0);  // lower powers first: 1 - 3 t^2 + 2 t^3
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    int degree = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const GiNaC::ex f = e.op(i);
      if (GiNaC::is_a<GiNaC::symbol>(f)) degree += 1;
      if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) {
        degree += std::max(0, static_cast<int>(GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_double()));  // numerator degree
      }
    }
    out.back() = degree;
  }
  return out;
}

std::vector<GiNaC::ex> ExpressionPrinter::sorted(const GiNaC::ex& e, bool factors) const {
  // ties break on the printed text: GiNaC's own order changes from run to run
  struct Item {
    std::vector<int> key;
    std::string text;
    GiNaC::ex e;
  };
  std::vector<Item> items;
  for (std::size_t i = 0; i < e.nops(); ++i) items.push_back({key(e.op(i), factors), print(e.op(i), kAtom), e.op(i)});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.key != b.key) return a.key < b.key;
    return a.text < b.text;
  });
  std::vector<GiNaC::ex> out;
  for (auto& item : items) out.push_back(item.e);
  return out;
}

std::string ExpressionPrinter::print(const GiNaC::ex& e) const { return print(e, 0); }

namespace {

// The exact decimal of a rational whose denominator is a multiple of 10 with
// no prime factor but 2 and 5 (0.05773625); "" for any other.
std::string terminating_decimal(const GiNaC::numeric& n) {
  GiNaC::numeric den = n.denom();
  if (!GiNaC::irem(den, GiNaC::numeric(10)).is_zero()) return "";
  int twos = 0, fives = 0;
  while (GiNaC::irem(den, GiNaC::numeric(2)).is_zero()) den = den / 2, ++twos;
  while (GiNaC::irem(den, GiNaC::numeric(5)).is_zero()) den = den / 5, ++fives;
  if (!den.is_equal(1)) return "";
  const int digits = std::max(twos, fives);
  const GiNaC::numeric scaled = GiNaC::abs(n) * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(digits));  // an integer
  std::ostringstream s;
  s << scaled;
  std::string text = s.str();
  if (static_cast<int>(text.size()) <= digits) text = std::string(static_cast<std::size_t>(digits) + 1 - text.size(), '0') + text;
  const std::size_t point = text.size() - static_cast<std::size_t>(digits);
  return std::string(n.is_negative() ? "-" : "") + text.substr(0, point) + "." + text.substr(point);
}

}  // namespace

std::string ExpressionPrinter::number(const GiNaC::numeric& n, bool in_product) const {
  if (syntax_ == Syntax::kCpp || !n.is_rational()) {
    const std::string s = shortest(n.to_double());
    return s;
  }
  std::ostringstream s;
  if (n.is_integer()) {
    s << n;
    return s.str();
  }
  const GiNaC::numeric num = n.numer(), den = n.denom();
  // a decimal as written (URDF's 0.13585 = 2717/20000, products of them):
  // exactly that decimal; 1/2, 5/4, 1/3 stay fractions
  if (decimals_) {
    // past 24 digits a decimal is a floating-point value's exact expansion
    // (a rotation's entry): its shortest double reads better and says as much
    if (const std::string d = terminating_decimal(n); !d.empty()) return d.size() > 26 ? shortest(n.to_double()) : d;
  }
  if (syntax_ == Syntax::kLatex) {
    s << (num.is_negative() ? "-" : "") << "\\frac{" << GiNaC::abs(num) << "}{" << den << "}";
    return s.str();
  }
  (void)in_product;
  s << num << "/" << den;
  return s.str();
}

std::string ExpressionPrinter::print(const GiNaC::ex& e, int context) const {
  if (const auto it = substitutions_.find(e); it != substitutions_.end()) return it->second;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    std::string s = number(n, false);
    const bool compound = n.is_negative() || (!n.is_integer() && syntax_ != Syntax::kLatex && syntax_ != Syntax::kCpp);
    if (compound && context > kSum) s = "(" + s + ")";
    return s;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    if (const auto it = names_.find(e); it != names_.end()) return it->second;
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    return syntax_ == Syntax::kLatex ? latex_name(name) : name;
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) {
    if (e.is_equal(GiNaC::Pi)) {
      switch (syntax_) {
        case Syntax::kLatex: return "\\pi";
        case Syntax::kPython: return "np.pi";
        case Syntax::kCpp: return "3.141592653589793";
        default: return "pi";
      }
    }
    std::ostringstream s;
    s << e;
    return s.str();
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    const std::string s = sum(e);
    return context > kSum ? (syntax_ == Syntax::kLatex ? "\\left(" + s + "\\right)" : "(" + s + ")") : s;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    const std::string s = product(e);
    const bool wrap = context > kProduct || (context > kSum && !s.empty() && s[0] == '-');
    return wrap ? (syntax_ == Syntax::kLatex ? "\\left(" + s + "\\right)" : "(" + s + ")") : s;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const std::string s = power(e.op(0), e.op(1));
    return context > kPower && syntax_ != Syntax::kLatex ? "(" + s + ")" : s;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) return function(e);
  std::ostringstream s;
  s << e;
  return s.str();
}

std::vector<std::string> ExpressionPrinter::print_terms(const GiNaC::ex& e) const {
  if (!GiNaC::is_a<GiNaC::add>(e) || substitutions_.count(e) != 0) return {print(e)};
  const bool spaced = syntax_ != Syntax::kText;
  std::vector<std::string> out;
  for (const GiNaC::ex& term : sorted(e, false)) {
    const bool negative = is_negative_term(term);
    const GiNaC::ex magnitude = negative ? GiNaC::ex(-term) : term;
    const std::string body = print(magnitude, GiNaC::is_a<GiNaC::numeric>(magnitude) ? kSum : kProduct);
    if (out.empty()) {
      out.push_back(negative ? "-" + body : body);
    } else {
      out.push_back((spaced ? (negative ? "- " : "+ ") : (negative ? "-" : "+")) + body);
    }
  }
  return out;
}

std::string ExpressionPrinter::sum(const GiNaC::ex& e) const {
  const bool spaced = syntax_ != Syntax::kText;
  std::string out;
  for (const std::string& term : print_terms(e)) out += out.empty() || !spaced ? term : " " + term;
  return out;
}

std::string ExpressionPrinter::product(const GiNaC::ex& e) const {
  GiNaC::numeric coefficient(1);
  std::vector<GiNaC::ex> numerator, denominator;
  for (const GiNaC::ex& f : sorted(e, true)) {
    if (GiNaC::is_a<GiNaC::numeric>(f)) {
      coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
    } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative() &&
               substitutions_.count(f) == 0) {
      denominator.push_back(GiNaC::pow(f.op(0), -f.op(1)));
    } else {
      numerator.push_back(f);
    }
  }
  const bool latex = syntax_ == Syntax::kLatex;
  const std::string times = latex ? " " : "*";
  std::string sign = coefficient.is_negative() ? "-" : "";
  const GiNaC::numeric c = GiNaC::abs(coefficient);
  std::string head;  // the coefficient and numerator factors
  if (!c.is_equal(1) || numerator.empty()) head = number(c, true);
  for (const GiNaC::ex& f : numerator) {
    const std::string s = print(f, kProduct);
    head += head.empty() ? s : times + s;
  }
  if (denominator.empty()) return sign + head;
  std::string den;
  for (const GiNaC::ex& f : denominator) {
    const std::string s = print(f, kProduct);
    den += den.empty() ? s : times + s;
  }
  if (latex) {
    if (head.rfind("\\frac{", 0) == 0 || head.empty()) return sign + "\\frac{" + (head.empty() ? "1" : head) + "}{" + den + "}";
    return sign + "\\frac{" + head + "}{" + den + "}";
  }
  if (denominator.size() > 1) den = "(" + den + ")";
  return sign + head + "/" + den;
}

std::string ExpressionPrinter::power(const GiNaC::ex& base, const GiNaC::ex& exponent) const {
  const bool latex = syntax_ == Syntax::kLatex;
  const std::string b = print(base, kAtom);
  if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (n.is_equal(GiNaC::numeric(1, 2))) {
      const std::string inner = print(base, 0);
      switch (syntax_) {
        case Syntax::kLatex: return "\\sqrt{" + inner + "}";
        case Syntax::kPython: return "np.sqrt(" + inner + ")";
        case Syntax::kCpp: return "std::sqrt(" + inner + ")";
        default: return "sqrt(" + inner + ")";
      }
    }
    if (n.is_negative()) return (latex ? "\\frac{1}{" : "1/") + power(base, -exponent) + (latex ? "}" : "");
    if (n.is_equal(1)) return latex ? print(base, 0) : b;  // 1/x, not 1/x^1
    if (n.is_integer()) {
      const std::string k = number(n, false);
      switch (syntax_) {
        case Syntax::kLatex: return b + "^{" + k + "}";
        case Syntax::kPython:
        case Syntax::kSympy: return b + "**" + k;
        case Syntax::kCpp: return n.is_equal(2) ? b + "*" + b : "std::pow(" + print(base, 0) + ", " + k + ")";
        default: return b + "^" + k;
      }
    }
  }
  const std::string x = print(exponent, kAtom);
  switch (syntax_) {
    case Syntax::kLatex: return b + "^{" + print(exponent, 0) + "}";
    case Syntax::kPython:
    case Syntax::kSympy: return b + "**" + x;
    case Syntax::kCpp: return "std::pow(" + print(base, 0) + ", " + print(exponent, 0) + ")";
    default: return b + "^" + x;
  }
}

std::string ExpressionPrinter::function(const GiNaC::ex& e) const {
  const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  std::string args;
  for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + print(e.op(i), 0);
  switch (syntax_) {
    case Syntax::kLatex:
      if (name == "abs") return "\\left|" + args + "\\right|";
      if (name == "atan2" || name == "asin" || name == "acos" || name == "atan") {
        return "\\operatorname{" + name + "}\\left(" + args + "\\right)";
      }
      return "\\" + name + "\\left(" + args + "\\right)";
    case Syntax::kPython: {
      static const std::map<std::string, std::string> numpy = {
          {"asin", "arcsin"}, {"acos", "arccos"}, {"atan", "arctan"}, {"atan2", "arctan2"}};
      const auto it = numpy.find(name);
      return "np." + (it == numpy.end() ? name : it->second) + "(" + args + ")";
    }
    case Syntax::kCpp: return "std::" + name + "(" + args + ")";
    default: return name + "(" + args + ")";
  }
}

}  // namespace eom
