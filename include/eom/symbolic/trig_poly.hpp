// TrigPoly: eom's symbolic scalar. A trigonometric polynomial in the angle
// coordinates whose coefficients are GiNaC expressions in everything else
// (parameters, velocities, sliding coordinates):
//
//     sum over integer frequency vectors k of  a_k cos(k.theta) + b_k sin(k.theta)
//
// This form is canonical: each product is expanded by the product-to-sum
// identities and like terms merge, so sin^2 + cos^2 = 1, angle sums recombine
// (cos q1 cos(q1+q2) + sin q1 sin(q1+q2) = cos q2) and exact zeros vanish
// as the algorithms run, instead of swelling and being simplified afterwards.
// The same templated algorithms that run on double run on TrigPoly.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace eom {

/// The angle variables of a derivation: the coordinates that appear inside
/// sin and cos. Frequencies index into this list. Set one with AngleScope
/// before creating TrigPolys that use angles; it is thread-local.
class AngleSet {
 public:
  explicit AngleSet(std::vector<GiNaC::symbol> angles) : angles_(std::move(angles)) {}
  const std::vector<GiNaC::symbol>& symbols() const { return angles_; }
  /// Index of `s` among the angles, or -1.
  int index_of(const GiNaC::ex& s) const;

 private:
  std::vector<GiNaC::symbol> angles_;
};

/// The coordinates among `q` that occur inside a function's argument in any of
/// `expressions` (sin(q1 + q3) makes q1 and q3 angles): the angles to use when
/// converting those expressions to TrigPoly.
std::vector<GiNaC::symbol> angles_in(const std::vector<GiNaC::ex>& expressions,
                                     const std::vector<GiNaC::symbol>& q);

/// Makes `angles` current for this thread while the scope lives.
class AngleScope {
 public:
  explicit AngleScope(const AngleSet& angles);
  ~AngleScope();
  AngleScope(const AngleScope&) = delete;
  AngleScope& operator=(const AngleScope&) = delete;

  /// The current angle set (an empty one if no scope is active).
  static const AngleSet& current();

 private:
  const AngleSet* previous_;
};

/// Thrown when an expression is not a trigonometric polynomial in the angles
/// (e.g. sin(q1^2), 1/cos(q1)).
struct NotTrigPolynomial : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown when TrigPoly arithmetic exceeds the current WorkBudget.
struct WorkBudgetExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A cap on the work of expanding, for this thread while it lives: each
/// product of TrigPolys of p and r terms costs p r (a constant factor: p),
/// and arithmetic past the cap throws WorkBudgetExceeded. The work grows
/// with the size of the expanded result, so the cap stops a derivation that
/// would print megabytes after minutes within about a second per 10^6.
class WorkBudget {
 public:
  /// `progress`, if given, hears the fraction of the budget used at every
  /// further 2 % (for a progress line).
  explicit WorkBudget(double limit, std::function<void(double fraction)> progress = {});
  ~WorkBudget();
  WorkBudget(const WorkBudget&) = delete;
  WorkBudget& operator=(const WorkBudget&) = delete;
  double used() const { return used_; }
  double limit() const { return limit_; }
  /// Called by TrigPoly arithmetic: adds `work` to the current budget, if any.
  static void spend(double work);

 private:
  double limit_, used_ = 0, next_report_ = 0;
  std::function<void(double)> progress_;
  WorkBudget* previous_;
};

class TrigPoly {
 public:
  using Frequency = std::vector<int>;  // trailing zeros trimmed; first nonzero entry > 0
  struct Term {
    GiNaC::ex cos = 0;  // coefficient of cos(k.theta); the constant term when k = 0
    GiNaC::ex sin = 0;  // coefficient of sin(k.theta); always 0 when k = 0
  };

  TrigPoly() = default;
  TrigPoly(int c) : TrigPoly(GiNaC::ex(c)) {}             // NOLINT: scalar literal
  TrigPoly(double c) : TrigPoly(GiNaC::ex(exact(c))) {}   // NOLINT
  TrigPoly(const GiNaC::ex& constant);                     // NOLINT: no angle inside

  /// Converts a GiNaC expression; sin and cos of integer combinations of the
  /// current angles (plus a constant phase) become Fourier terms. Throws
  /// NotTrigPolynomial for anything else that involves an angle.
  static TrigPoly from_ex(const GiNaC::ex& e);
  /// The expression sum a_k cos(k.theta) + b_k sin(k.theta), coefficients
  /// factored for reading.
  GiNaC::ex to_ex() const;

  const std::map<Frequency, Term>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  /// True if no angle appears (a single k = 0 term or zero).
  bool is_constant() const;
  /// The constant term's coefficient (the whole value when is_constant()).
  GiNaC::ex constant_part() const;

  /// d/ds for an angle or any other symbol.
  TrigPoly diff(const GiNaC::symbol& s) const;
  /// Replaces symbols in the coefficients (not the angles).
  TrigPoly subs_coefficients(const GiNaC::ex& substitutions) const;
  /// Value at numeric angles, with `substitutions` giving every coefficient symbol.
  double evaluate(const std::vector<double>& angles, const GiNaC::ex& substitutions) const;

  TrigPoly& operator+=(const TrigPoly& o);
  TrigPoly& operator-=(const TrigPoly& o);
  TrigPoly& operator*=(const TrigPoly& o);
  TrigPoly& operator/=(const TrigPoly& o);  // o must be constant
  TrigPoly operator-() const;

  friend TrigPoly operator+(TrigPoly a, const TrigPoly& b) { return a += b; }
  friend TrigPoly operator-(TrigPoly a, const TrigPoly& b) { return a -= b; }
  friend TrigPoly operator*(const TrigPoly& a, const TrigPoly& b);
  friend TrigPoly operator/(TrigPoly a, const TrigPoly& b) { return a /= b; }
  friend bool operator==(const TrigPoly& a, const TrigPoly& b);
  friend bool operator!=(const TrigPoly& a, const TrigPoly& b) { return !(a == b); }

  /// Exact rational for a double literal used inside algorithms (2, 0.5).
  static GiNaC::numeric exact(double c);

 private:
  void add_term(const Frequency& k, const GiNaC::ex& cos_coeff, const GiNaC::ex& sin_coeff);
  std::map<Frequency, Term> terms_;
};

TrigPoly sin(const TrigPoly& x);
TrigPoly cos(const TrigPoly& x);
std::ostream& operator<<(std::ostream& os, const TrigPoly& p);

// Eigen needs these to treat TrigPoly as a real scalar.
inline const TrigPoly& conj(const TrigPoly& x) { return x; }
inline const TrigPoly& real(const TrigPoly& x) { return x; }
inline TrigPoly imag(const TrigPoly&) { return TrigPoly(0); }
inline TrigPoly abs2(const TrigPoly& x) { return x * x; }

}  // namespace eom

#include "eom/spatial/exact_scalar_traits.hpp"

// a product of two TrigPolys costs far more than a double's: Eigen plans with that
template <>
struct Eigen::NumTraits<eom::TrigPoly> : eom::ExactScalarTraits<eom::TrigPoly, 50, 200> {};
