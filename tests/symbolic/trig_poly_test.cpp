// Tests symbolic/trig_poly.hpp: canonical form and its identities.
#include <gtest/gtest.h>

#include "eom/symbolic/trig_poly.hpp"

namespace eom {
namespace {

class TrigPolyTest : public ::testing::Test {
 protected:
  GiNaC::symbol q1{"q1"}, q2{"q2"}, q3{"q3"}, m{"m"}, l{"l"}, qd{"qd"};
  AngleSet angles{{q1, q2, q3}};
  AngleScope scope{angles};

  TrigPoly tp(const GiNaC::ex& e) { return TrigPoly::from_ex(e); }
  static bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }
};

TEST_F(TrigPolyTest, PythagorasIsOne) {
  EXPECT_EQ(tp(GiNaC::pow(GiNaC::sin(q1), 2) + GiNaC::pow(GiNaC::cos(q1), 2)), TrigPoly(1));
  EXPECT_TRUE(same(tp(GiNaC::pow(GiNaC::sin(q1 + q2), 2) + GiNaC::pow(GiNaC::cos(q1 + q2), 2)).to_ex(), 1));
}

TEST_F(TrigPolyTest, AngleSumsRecombine) {
  const GiNaC::ex e = GiNaC::cos(q1) * GiNaC::cos(q1 + q2) + GiNaC::sin(q1) * GiNaC::sin(q1 + q2);
  EXPECT_TRUE(same(tp(e).to_ex(), GiNaC::cos(q2)));
  const GiNaC::ex f = GiNaC::sin(q1) * GiNaC::cos(q2) + GiNaC::cos(q1) * GiNaC::sin(q2);
  EXPECT_TRUE(same(tp(f).to_ex(), GiNaC::sin(q1 + q2)));
}

TEST_F(TrigPolyTest, ConstantPhasesAreExact) {
  // sin(th + pi) = -sin th; cos(pi - th) = -cos th
  EXPECT_EQ(tp(GiNaC::sin(q1 + GiNaC::Pi)), tp(-GiNaC::sin(q1)));
  EXPECT_EQ(tp(GiNaC::cos(GiNaC::Pi - q1)), tp(-GiNaC::cos(q1)));
}

TEST_F(TrigPolyTest, CoefficientsFactorForReading) {
  const TrigPoly p = tp(-GiNaC::numeric(5, 2) * GiNaC::sin(q1 + q3) * (qd + l * qd));
  const GiNaC::ex e = p.to_ex();
  EXPECT_TRUE(same(e, -GiNaC::numeric(5, 2) * GiNaC::sin(q1 + q3) * (qd + l * qd)));
}

TEST_F(TrigPolyTest, DerivativesOfAnglesAndCoefficients) {
  const TrigPoly p = tp(m * l * GiNaC::cos(q1 + 2 * q2) + qd * qd * GiNaC::sin(q3));
  EXPECT_TRUE(same(p.diff(q2).to_ex(), -2 * m * l * GiNaC::sin(q1 + 2 * q2)));
  EXPECT_TRUE(same(p.diff(qd).to_ex(), 2 * qd * GiNaC::sin(q3)));
  EXPECT_TRUE(same(p.diff(m).to_ex(), l * GiNaC::cos(q1 + 2 * q2)));
}

TEST_F(TrigPolyTest, EvaluateMatchesDouble) {
  const TrigPoly p = tp(m * GiNaC::pow(GiNaC::cos(q1), 3) * GiNaC::sin(q2 - q3) + l);
  const double v = p.evaluate({0.3, -1.2, 2.0}, GiNaC::lst{m == 2, l == GiNaC::numeric(1, 4)});
  EXPECT_NEAR(v, 2 * std::pow(std::cos(0.3), 3) * std::sin(-1.2 - 2.0) + 0.25, 1e-15);
}

TEST_F(TrigPolyTest, RejectsNonPolynomials) {
  EXPECT_THROW(tp(GiNaC::sin(q1 * q1)), NotTrigPolynomial);
  EXPECT_THROW(tp(1 / GiNaC::cos(q1)), NotTrigPolynomial);
  EXPECT_THROW(tp(GiNaC::sin(q1 / 2)), NotTrigPolynomial);
}

TEST_F(TrigPolyTest, ExactLiterals) {
  EXPECT_TRUE((TrigPoly::exact(9.81) - GiNaC::numeric(981, 100)).is_zero());
  EXPECT_TRUE((TrigPoly::exact(0.5) - GiNaC::numeric(1, 2)).is_zero());
  EXPECT_TRUE((TrigPoly::exact(-2) + 2).is_zero());
}

}  // namespace
}  // namespace eom
