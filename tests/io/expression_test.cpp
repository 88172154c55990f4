// Tests io/expression.hpp: values, exact decimals, units, error columns.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "eom/symbolic/expression.hpp"

namespace eom {
namespace {

double value(const std::string& s, const SymbolTable& t = {}) { return expression_value(parse_expression(s, t)); }

int error_column(const std::string& s) {
  try {
    parse_expression(s, {{"x", GiNaC::symbol("x")}});
  } catch (const ExpressionError& e) {
    return e.column();
  }
  return -1;
}

TEST(Expression, Values) {
  EXPECT_DOUBLE_EQ(value("sqrt(3)/2"), std::sqrt(3.0) / 2);
  EXPECT_DOUBLE_EQ(value("150deg"), 150 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(value("pi/6"), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(value("-0.8049"), -0.8049);
  EXPECT_DOUBLE_EQ(value("2*-3"), -6);
  EXPECT_DOUBLE_EQ(value("1.5e2"), 150);
  EXPECT_DOUBLE_EQ(value("2.5E-3"), 0.0025);
  EXPECT_DOUBLE_EQ(value(".5"), 0.5);
  EXPECT_DOUBLE_EQ(value("1rad"), 1);
  EXPECT_DOUBLE_EQ(value("2^3"), 8);
  EXPECT_DOUBLE_EQ(value("atan2(1, 1)"), std::numbers::pi / 4);
}

TEST(Expression, DecimalsAreExactRationals) {
  const GiNaC::ex e = parse_expression("9.81", {});
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(e));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(e).is_rational());
  EXPECT_TRUE((e - GiNaC::numeric(981, 100)).is_zero());
  EXPECT_TRUE((parse_expression("5*9.81/2", {}) - GiNaC::numeric(981, 40)).is_zero());
}

TEST(Expression, Symbols) {
  const GiNaC::symbol m("m_leg");
  const GiNaC::ex e = parse_expression("m_leg/2 + 1", {{"m_leg", m}});
  EXPECT_TRUE((e - (m / 2 + 1)).expand().is_zero());
}

TEST(Expression, ErrorsNameTheColumn) {
  EXPECT_EQ(error_column("2*(3+"), 6);        // ends too early (just past the end)
  EXPECT_EQ(error_column("(x + 1"), 1);       // unclosed paren
  EXPECT_EQ(error_column("x + y"), 5);        // unknown symbol
  EXPECT_EQ(error_column("x * * 2"), 5);      // missing operand
  EXPECT_EQ(error_column("3 $ 4"), 3);        // bad character
  EXPECT_EQ(error_column("150dg"), 4);        // unknown unit
  EXPECT_EQ(error_column("sine(x)"), 1);      // unknown function
  EXPECT_EQ(error_column("x)"), 2);           // unmatched
  EXPECT_EQ(error_column("nan"), 1);
  EXPECT_EQ(error_column(""), 1);
}

TEST(Expression, MessagesSuggest) {
  try {
    parse_expression("m_lg * 2", {{"m_leg", GiNaC::symbol("m_leg")}});
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'm_leg'"), std::string::npos) << e.what();
  }
}

TEST(Expression, ValueNeedsNoFreeSymbolsAndFiniteReal) {
  const GiNaC::symbol x("x");
  EXPECT_THROW(expression_value(parse_expression("x", {{"x", x}})), ExpressionError);
  EXPECT_THROW(expression_value(parse_expression("sqrt(-1)", {})), ExpressionError);
  EXPECT_THROW(value("1e400"), ExpressionError);
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

TEST(Expression, SignedExponentBindsAloneAsInMatlab) {
  // GiNaC alone would read 2^-2*3 as 2^(-(2*3)); MATLAB, Python and eom read (2^-2)*3
  const auto value = [](const char* text) { return expression_value(parse_expression(text, {})); };
  EXPECT_DOUBLE_EQ(value("2^-2*3"), 0.75);
  EXPECT_DOUBLE_EQ(value("2^-2 * 3"), 0.75);
  EXPECT_DOUBLE_EQ(value("2^-(1+1)*3"), 0.75);
  EXPECT_DOUBLE_EQ(value("2^-1+1"), 1.5);
  EXPECT_DOUBLE_EQ(value("2^+2/8"), 0.5);
  EXPECT_DOUBLE_EQ(value("2^-2^2"), 0.0625);  // the exponent's own power stays in it
  EXPECT_DOUBLE_EQ(value("sin(2^-1*pi)"), 1.0);
  EXPECT_DOUBLE_EQ(value("atan2(2^-1, 2^-1)*4"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(value("(3^-1)*3"), 1.0);
  EXPECT_DOUBLE_EQ(value("-2^2"), -4.0);
}

}  // namespace
}  // namespace eom
