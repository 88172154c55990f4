#include "eom/symbolic/trig_poly.hpp"

#include "eom/symbolic/exact_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace eom {
namespace {

thread_local const AngleSet* current_angles = nullptr;

const AngleSet& empty_angles() {
  static const AngleSet empty({});
  return empty;
}

using Frequency = TrigPoly::Frequency;

void trim(Frequency& k) {
  while (!k.empty() && k.back() == 0) k.pop_back();
}

Frequency combine(const Frequency& a, const Frequency& b, int sign) {
  Frequency k(std::max(a.size(), b.size()), 0);
  for (std::size_t i = 0; i < a.size(); ++i) k[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) k[i] += sign * b[i];
  trim(k);
  return k;
}

bool has_angle(const GiNaC::ex& e, const AngleSet& angles) {
  for (const GiNaC::symbol& s : angles.symbols()) {
    if (e.has(s)) return true;
  }
  return false;
}

GiNaC::ex phase(const Frequency& k, const AngleSet& angles) {
  GiNaC::ex out = 0;
  for (std::size_t i = 0; i < k.size(); ++i) out += k[i] * angles.symbols().at(i);
  return out;
}

std::string printed(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

// A coefficient as a reader would write it: common factors pulled out.
GiNaC::ex readable(const GiNaC::ex& c) {
  if (!GiNaC::is_a<GiNaC::add>(c)) return c;
  if (c.nops() <= 16) {
    try {
      return GiNaC::factor(c);
    } catch (const std::exception&) {
      // factor() gives up on some inputs; the collected form is still exact
    }
  }
  return GiNaC::collect_common_factors(c);
}

void collect_angles(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& q, bool inside, std::vector<bool>& found) {
  if (inside) {
    for (std::size_t i = 0; i < q.size(); ++i) found[i] = found[i] || e.has(q[i]);
    return;
  }
  const bool function = GiNaC::is_a<GiNaC::function>(e);
  for (std::size_t i = 0; i < e.nops(); ++i) collect_angles(e.op(i), q, function, found);
}

}  // namespace

std::vector<GiNaC::symbol> angles_in(const std::vector<GiNaC::ex>& expressions, const std::vector<GiNaC::symbol>& q) {
  std::vector<bool> found(q.size(), false);
  for (const GiNaC::ex& e : expressions) collect_angles(e, q, false, found);
  std::vector<GiNaC::symbol> out;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (found[i]) out.push_back(q[i]);
  }
  return out;
}

int AngleSet::index_of(const GiNaC::ex& s) const {
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    if (GiNaC::ex(angles_[i]).is_equal(s)) return static_cast<int>(i);
  }
  return -1;
}

AngleScope::AngleScope(const AngleSet& angles) : previous_(current_angles) {
  current_angles = &angles;
}
AngleScope::~AngleScope() { current_angles = previous_; }
const AngleSet& AngleScope::current() {
  return current_angles ? *current_angles : empty_angles();
}

GiNaC::numeric TrigPoly::exact(double c) {
  if (!std::isfinite(c)) throw std::invalid_argument("TrigPoly: non-finite literal");
  return exact_decimal(c);
}

TrigPoly::TrigPoly(const GiNaC::ex& constant) {
  const GiNaC::ex c = constant.expand();
  if (!c.is_zero()) terms_[{}].cos = c;
}

void TrigPoly::add_term(const Frequency& k_in, const GiNaC::ex& cos_coeff,
                        const GiNaC::ex& sin_coeff) {
  Frequency k = k_in;
  trim(k);
  GiNaC::ex b = sin_coeff;
  if (k.empty()) {
    b = 0;  // sin(0) = 0
  } else {
    const auto first = std::find_if(k.begin(), k.end(), [](int x) { return x != 0; });
    if (*first < 0) {  // cos(-x) = cos x, sin(-x) = -sin x
      for (int& x : k) x = -x;
      b = -b;
    }
  }
  if (cos_coeff.is_zero() && b.is_zero()) return;
  auto it = terms_.find(k);
  if (it == terms_.end()) {
    terms_.emplace(k, Term{cos_coeff, b});
    return;
  }
  it->second.cos = (it->second.cos + cos_coeff).expand();
  it->second.sin = (it->second.sin + b).expand();
  if (it->second.cos.is_zero() && it->second.sin.is_zero()) terms_.erase(it);
}

bool TrigPoly::is_constant() const {
  return terms_.empty() || (terms_.size() == 1 && terms_.begin()->first.empty());
}

GiNaC::ex TrigPoly::constant_part() const {
  const auto it = terms_.find({});
  return it == terms_.end() ? GiNaC::ex(0) : it->second.cos;
}

TrigPoly& TrigPoly::operator+=(const TrigPoly& o) {
  for (const auto& [k, t] : o.terms_) add_term(k, t.cos, t.sin);
  return *this;
}

TrigPoly& TrigPoly::operator-=(const TrigPoly& o) {
  for (const auto& [k, t] : o.terms_) add_term(k, -t.cos, -t.sin);
  return *this;
}

TrigPoly TrigPoly::operator-() const {
  TrigPoly out;
  for (const auto& [k, t] : terms_) out.terms_.emplace(k, Term{-t.cos, -t.sin});
  return out;
}

namespace {
thread_local WorkBudget* current_budget = nullptr;
}  // namespace

WorkBudget::WorkBudget(double limit, std::function<void(double)> progress)
    : limit_(limit), next_report_(0.02 * limit), progress_(std::move(progress)), previous_(current_budget) {
  current_budget = this;
}
WorkBudget::~WorkBudget() { current_budget = previous_; }
void WorkBudget::spend(double work) {
  WorkBudget* b = current_budget;
  if (b == nullptr) return;
  b->used_ += work;
  if (b->used_ > b->limit_) throw WorkBudgetExceeded("the expansion exceeds its work budget");
  if (b->progress_ && b->used_ >= b->next_report_) {
    b->next_report_ = b->used_ + 0.02 * b->limit_;
    b->progress_(b->used_ / b->limit_);
  }
}

TrigPoly operator*(const TrigPoly& a, const TrigPoly& b) {
  TrigPoly out;
  if (a.is_zero() || b.is_zero()) return out;
  WorkBudget::spend(static_cast<double>(a.terms_.size()) * static_cast<double>(b.terms_.size()));
  // a constant factor scales every term
  if (a.is_constant() || b.is_constant()) {
    const TrigPoly& p = a.is_constant() ? b : a;
    const GiNaC::ex c = a.is_constant() ? a.constant_part() : b.constant_part();
    for (const auto& [k, t] : p.terms_) {
      out.add_term(k, (c * t.cos).expand(), (c * t.sin).expand());
    }
    return out;
  }
  // product-to-sum: with A = k1.theta, B = k2.theta,
  //   (a1 cos A + b1 sin A)(a2 cos B + b2 sin B) = 1/2 [(a1a2 + b1b2) cos(A-B)
  //   + (a1a2 - b1b2) cos(A+B) + (b1a2 - a1b2) sin(A-B) + (b1a2 + a1b2) sin(A+B)]
  const GiNaC::numeric half(1, 2);
  for (const auto& [k1, t1] : a.terms_) {
    for (const auto& [k2, t2] : b.terms_) {
      const GiNaC::ex aa = (t1.cos * t2.cos).expand(), bb = (t1.sin * t2.sin).expand();
      const GiNaC::ex ba = (t1.sin * t2.cos).expand(), ab = (t1.cos * t2.sin).expand();
      out.add_term(combine(k1, k2, -1), (half * (aa + bb)).expand(), (half * (ba - ab)).expand());
      out.add_term(combine(k1, k2, +1), (half * (aa - bb)).expand(), (half * (ba + ab)).expand());
    }
  }
  return out;
}

TrigPoly& TrigPoly::operator*=(const TrigPoly& o) {
  *this = *this * o;
  return *this;
}

TrigPoly& TrigPoly::operator/=(const TrigPoly& o) {
  if (!o.is_constant() || o.is_zero()) {
    throw NotTrigPolynomial("division by a non-constant or zero trigonometric polynomial");
  }
  const GiNaC::ex c = o.constant_part();
  for (auto& [k, t] : terms_) {
    t.cos = (t.cos / c).expand();
    t.sin = (t.sin / c).expand();
  }
  return *this;
}

bool operator==(const TrigPoly& a, const TrigPoly& b) { return (a - b).is_zero(); }

TrigPoly TrigPoly::from_ex(const GiNaC::ex& e) {
  const AngleSet& angles = AngleScope::current();
  if (!has_angle(e, angles)) return TrigPoly(e);
  if (GiNaC::is_a<GiNaC::symbol>(e)) return TrigPoly(e);  // an angle as a polynomial variable
  if (GiNaC::is_a<GiNaC::add>(e)) {
    TrigPoly out;
    for (std::size_t i = 0; i < e.nops(); ++i) out += from_ex(e.op(i));
    return out;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    TrigPoly out(1);
    for (std::size_t i = 0; i < e.nops(); ++i) out *= from_ex(e.op(i));
    return out;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex exponent = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
        GiNaC::ex_to<GiNaC::numeric>(exponent).is_nonneg_integer()) {
      const TrigPoly base = from_ex(e.op(0));
      TrigPoly out(1);
      for (long n = GiNaC::ex_to<GiNaC::numeric>(exponent).to_long(); n > 0; --n) out *= base;
      return out;
    }
    throw NotTrigPolynomial("'" + printed(e) +
                            "' is not a polynomial in sines and cosines of the angles");
  }
  if (GiNaC::is_exactly_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") {
      // argument = k.theta + rest, k integer
      const GiNaC::ex arg = e.op(0).expand();
      Frequency k(angles.symbols().size(), 0);
      GiNaC::ex rest = arg;
      for (std::size_t i = 0; i < angles.symbols().size(); ++i) {
        const GiNaC::symbol& th = angles.symbols()[i];
        if (!arg.has(th)) continue;
        const GiNaC::ex c = arg.coeff(th, 1);
        if (arg.degree(th) != 1 || !GiNaC::is_a<GiNaC::numeric>(c) ||
            !GiNaC::ex_to<GiNaC::numeric>(c).is_integer()) {
          throw NotTrigPolynomial("'" + printed(e) +
                                  "': the argument must be an integer combination of angles "
                                  "plus a constant");
        }
        k[i] = GiNaC::ex_to<GiNaC::numeric>(c).to_int();
        rest = (rest - c * th).expand();
      }
      if (has_angle(rest, angles)) {
        throw NotTrigPolynomial("'" + printed(e) + "' is not a trigonometric polynomial");
      }
      TrigPoly out;
      // sin(K + r) = cos r sin K + sin r cos K;  cos(K + r) = cos r cos K - sin r sin K
      const GiNaC::ex cr = GiNaC::cos(rest), sr = GiNaC::sin(rest);
      if (name == "sin") {
        out.add_term(k, sr.expand(), cr.expand());
      } else {
        out.add_term(k, cr.expand(), (-sr).expand());
      }
      return out;
    }
  }
  throw NotTrigPolynomial("'" + printed(e) +
                          "' is not a polynomial in sines and cosines of the angles");
}

GiNaC::ex TrigPoly::to_ex() const {
  const AngleSet& angles = AngleScope::current();
  GiNaC::ex out = 0;
  for (const auto& [k, t] : terms_) {
    if (k.size() > angles.symbols().size()) {
      throw std::logic_error("TrigPoly::to_ex: no angle set for this polynomial");
    }
    if (k.empty()) {
      out += readable(t.cos);
      continue;
    }
    const GiNaC::ex arg = phase(k, angles);
    if (!t.cos.is_zero()) out += readable(t.cos) * GiNaC::cos(arg);
    if (!t.sin.is_zero()) out += readable(t.sin) * GiNaC::sin(arg);
  }
  return out;
}

TrigPoly TrigPoly::diff(const GiNaC::symbol& s) const {
  const int j = AngleScope::current().index_of(s);
  TrigPoly out;
  for (const auto& [k, t] : terms_) {
    GiNaC::ex a = t.cos.diff(s), b = t.sin.diff(s);
    // d/dtheta_j (a cos K + b sin K) = -a k_j sin K + b k_j cos K
    if (j >= 0 && static_cast<std::size_t>(j) < k.size() && k[j] != 0) {
      a += k[j] * t.sin;
      b -= k[j] * t.cos;
    }
    out.add_term(k, a.expand(), b.expand());
  }
  return out;
}

TrigPoly TrigPoly::subs_coefficients(const GiNaC::ex& substitutions) const {
  TrigPoly out;
  for (const auto& [k, t] : terms_) {
    out.add_term(k, t.cos.subs(substitutions).expand(), t.sin.subs(substitutions).expand());
  }
  return out;
}

double TrigPoly::evaluate(const std::vector<double>& angles, const GiNaC::ex& substitutions) const {
  const AngleSet& set = AngleScope::current();
  GiNaC::lst all;
  if (GiNaC::is_a<GiNaC::lst>(substitutions)) all = GiNaC::ex_to<GiNaC::lst>(substitutions);
  for (std::size_t i = 0; i < angles.size() && i < set.symbols().size(); ++i) {
    all.append(set.symbols()[i] == GiNaC::numeric(angles[i]));
  }
  const auto value = [&](const GiNaC::ex& c) {
    const GiNaC::ex v = GiNaC::evalf(c.subs(all));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) {
      throw std::invalid_argument("TrigPoly::evaluate: no value for a symbol in " + printed(c));
    }
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  };
  double out = 0;
  for (const auto& [k, t] : terms_) {
    double arg = 0;
    for (std::size_t i = 0; i < k.size(); ++i) arg += k[i] * angles.at(i);
    out += value(t.cos) * std::cos(arg);
    if (!t.sin.is_zero()) out += value(t.sin) * std::sin(arg);
  }
  return out;
}

TrigPoly sin(const TrigPoly& x) {
  if (!x.is_constant()) throw NotTrigPolynomial("sin of a trigonometric polynomial");
  return TrigPoly::from_ex(GiNaC::sin(x.constant_part()));
}

TrigPoly cos(const TrigPoly& x) {
  if (!x.is_constant()) throw NotTrigPolynomial("cos of a trigonometric polynomial");
  return TrigPoly::from_ex(GiNaC::cos(x.constant_part()));
}

std::ostream& operator<<(std::ostream& os, const TrigPoly& p) { return os << p.to_ex(); }

}  // namespace eom
