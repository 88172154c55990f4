// Compiled expression programs equal GiNaC's own evaluation, share repeated
// subexpressions, refuse what they cannot evaluate, and allocate nothing.
#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "eom/core/check.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/symbolic/compile_program.hpp"
#include "support/malloc_counter.hpp"

namespace eom {
namespace {

TEST(ExpressionProgram, EqualsGinacAtRandomPoints) {
  const GiNaC::symbol a("a"), b("b"), c("c");
  const SymbolTable symbols = {{"a", a}, {"b", b}, {"c", c}};
  const std::vector<std::string> texts = {
      "a + b - c",        "a*b/c",           "-a^3 + b^-2",        "sqrt(a^2 + 1)",   "1/sqrt(b^2 + 2)",
      "sin(a)*cos(b) - tan(c/4)", "exp(a/3) + log(b^2 + 1)", "atan2(a, b) + atan(c)", "asin(a/10) + acos(b/10)",
      "sinh(a/5) + cosh(b/5) + tanh(c)", "abs(a - b)", "(a + b)^(3/2) * 0", "2^(a/7)", "pi*a - 150deg*b",
      "(a*b - c)^5 - 3*(a*b - c)^2",
  };
  std::vector<GiNaC::ex> exprs;
  for (const std::string& t : texts) exprs.push_back(parse_expression(t, symbols));
  const ExpressionProgram p = compile_program(exprs, {a, b, c});
  ASSERT_EQ(p.num_outputs(), static_cast<int>(texts.size()));
  std::vector<double> out(texts.size()), work(static_cast<std::size_t>(p.workspace_size()));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(0.2, 3);
  for (int trial = 0; trial < 20; ++trial) {
    const double in[3] = {d(rng), d(rng), d(rng)};
    p.evaluate(in, out.data(), work.data());
    const GiNaC::lst at = {a == in[0], b == in[1], c == in[2]};
    for (std::size_t k = 0; k < texts.size(); ++k) {
      const double expected = expression_value_at(exprs[k], at);
      EXPECT_NEAR(out[k], expected, 1e-12 * (1 + std::abs(expected))) << texts[k];
    }
  }
}

TEST(ExpressionProgram, SharesRepeatedSubexpressions) {
  const GiNaC::symbol x("x"), y("y");
  const GiNaC::ex s = GiNaC::sin(x + y);
  // sin(x + y) appears four times: computed once
  const ExpressionProgram p = compile_program({s * s + s, GiNaC::pow(s, 3), s}, {x, y});
  // x + y and its sine once; then s^2, s^2 + s and s^3: three more
  const ExpressionProgram once = compile_program({s}, {x, y});
  EXPECT_EQ(once.num_instructions(), 2);
  EXPECT_EQ(p.num_instructions(), once.num_instructions() + 3);
}

TEST(ExpressionProgram, ExactConstantsBeyondADoubleKeepTheirValue) {
  // GiNaC reads (q + 1e-22)^14 as 1e-308 (1 + 1e22 q)^14: the coefficient alone underflows a double (it compiled to 0)
  const GiNaC::symbol q("q");
  const GiNaC::ex e = GiNaC::pow(q + GiNaC::numeric(1) / GiNaC::pow(GiNaC::numeric(10), 22), 14);
  const ExpressionProgram p = compile_program({e}, {q});
  std::vector<double> work(static_cast<std::size_t>(p.workspace_size()));
  double in = 0.2, out = 0;
  p.evaluate(&in, &out, work.data());
  EXPECT_NEAR(out, std::pow(0.2, 14), 1e-15 * std::pow(0.2, 14));
  // a constant no rewriting saves is refused, not flushed to 0
  try {
    compile_program({q * GiNaC::pow(GiNaC::numeric(10), -400)}, {q});
    FAIL() << "1e-400 q compiled";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond a double's range"), std::string::npos) << e.what();
  }
}

TEST(ExpressionProgram, RefusesWhatItCannotEvaluate) {
  const GiNaC::symbol x("x"), stray("stray");
  EXPECT_THROW(compile_program({x + stray}, {x}), ArgumentError);
  try {
    compile_program({x + stray}, {x});
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("'stray'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(compile_program({GiNaC::zeta(x)}, {x}), ArgumentError);
  EXPECT_THROW(compile_program({GiNaC::I * x}, {x}), ArgumentError);
}

TEST(ExpressionProgram, EvaluatesWithoutAllocating) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  const GiNaC::symbol x("x"), y("y");
  const ExpressionProgram p = compile_program({GiNaC::sin(x) * GiNaC::pow(y, 4) + GiNaC::sqrt(x * y)}, {x, y});
  std::vector<double> work(static_cast<std::size_t>(p.workspace_size()));
  const double in[2] = {0.3, 1.7};
  double out = 0;
  test::CountAllocations counter;
  for (int k = 0; k < 100; ++k) p.evaluate(in, &out, work.data());
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_NEAR(out, std::sin(0.3) * std::pow(1.7, 4) + std::sqrt(0.3 * 1.7), 1e-14);
}

}  // namespace
}  // namespace eom
