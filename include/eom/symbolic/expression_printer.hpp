// Prints GiNaC expressions the way a person (or a compiler) reads them:
// terms in coordinate order (x + 1/2*sin(q1+q3), not sin(q3+q1)/2 + x),
// exact rationals, and one syntax per target language.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace eom {

enum class Syntax {
  kText,    // 5/2*cos(q1+q3), x^2: the model-file syntax
  kLatex,   // \frac{5}{2} \cos\left(q_{1} + q_{3}\right)
  kMatlab,  // 5/2*cos(q1+q3), x^2
  kPython,  // 5/2*np.cos(q1+q3), x**2 (SymPy parses it too, without the np.)
  kSympy,   // 5/2*cos(q1+q3), x**2: what sympy.sympify reads
  kCpp,     // 2.5*std::cos(q1+q3), x*x
};

class ExpressionPrinter {
 public:
  /// `order` ranks symbols: terms and factors print in this order (coordinates,
  /// then velocities, then parameters, say); unranked symbols come last.
  /// `state` counts how many leading symbols of `order` are state variables
  /// (q, qd, qdd); the rest are parameters. Sums list parameter-only terms
  /// first (m1*lc1^2 + I1 + 2*m2*l1*lc2*cos(q2)); products list parameters,
  /// then coordinates, functions, velocities, sums (-m2*l1*lc2*sin(q2)*q2dot).
  ExpressionPrinter(Syntax syntax, const std::vector<GiNaC::symbol>& order, std::size_t state = 0);

  /// Prints rationals whose denominator is a multiple of 10 with no prime
  /// factor but 2 and 5 as their exact decimals (0.05773625 for 46189/800000):
  /// numbers that came from decimals (URDF) read as decimals.
  void print_decimals(bool on) { decimals_ = on; }
  /// Replaces a symbol's printed name (q1 -> q(0) in generated code).
  void rename(const GiNaC::symbol& s, std::string name);
  /// Prints `name` wherever the exact subexpression `e` occurs (for CSE).
  void substitute(const GiNaC::ex& e, std::string name);

  std::string print(const GiNaC::ex& e) const;
  /// The terms of a sum, each printed with its sign ("-x", "+y"; the first
  /// without "+"): for breaking long formulas across lines.
  std::vector<std::string> print_terms(const GiNaC::ex& e) const;

  /// LaTeX for a symbol name: q1 -> q_{1}, q1dot -> \dot{q}_{1}, th2 -> \theta_{2}.
  static std::string latex_name(const std::string& name);

 private:
  bool decimals_ = false;
  enum Precedence { kSum = 1, kProduct = 2, kPower = 3, kAtom = 4 };
  std::string print(const GiNaC::ex& e, int context) const;
  std::string number(const GiNaC::numeric& n, bool in_product) const;
  std::string sum(const GiNaC::ex& e) const;
  std::string product(const GiNaC::ex& e) const;
  std::string power(const GiNaC::ex& base, const GiNaC::ex& exponent) const;
  std::string function(const GiNaC::ex& e) const;
  std::vector<int> key(const GiNaC::ex& e, bool factor) const;
  std::vector<GiNaC::ex> sorted(const GiNaC::ex& e, bool factors) const;

  Syntax syntax_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> rank_;
  int state_ = 0;     // ranks below this are state variables
  int velocity_ = 0;  // ranks from this on (below state_) are velocities and accelerations
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> names_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> substitutions_;
};

}  // namespace eom
