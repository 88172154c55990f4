// The CVODE wrapper: accuracy against closed-form solutions, event times
// located to 1e-10, crossing directions, dense output, restarts, and errors
// that say at what time and state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "eom/simulation/ode_integrator.hpp"

namespace eom {
namespace {

using V = Eigen::VectorXd;

// x'' = -x, x(0) = 1: x = cos t; the event is x = 0
OdeIntegrator oscillator(std::vector<int> direction, IntegratorOptions options = {}) {
  return OdeIntegrator(
      2, [](double, OdeIntegrator::ConstRef x, OdeIntegrator::Ref xd) { xd << x[1], -x[0]; }, 1,
      [](double, OdeIntegrator::ConstRef x, OdeIntegrator::Ref g) { g[0] = x[0]; }, std::move(direction), options);
}

TEST(OdeIntegrator, MatchesTheClosedFormAndLocatesEvents) {
  for (const auto method : {IntegratorOptions::Method::kAdams, IntegratorOptions::Method::kBdf}) {
    IntegratorOptions options;
    options.method = method;
    options.rtol = 1e-10;
    options.atol = 1e-12;
    OdeIntegrator ode = oscillator({-1}, options);  // falling crossings only: pi/2, 5 pi/2, ...
    ode.reset(0, V::Unit(2, 0));
    const OdeIntegrator::Stop first = ode.advance(10);
    ASSERT_TRUE(first.event);
    EXPECT_EQ(first.fired[0], -1);
    EXPECT_NEAR(first.t, std::numbers::pi / 2, 1e-10);
    EXPECT_NEAR(ode.state()[0], 0, 1e-10);
    // continue: the rising crossing at 3 pi / 2 is filtered out
    const OdeIntegrator::Stop second = ode.advance(10);
    ASSERT_TRUE(second.event);
    EXPECT_NEAR(second.t, 2.5 * std::numbers::pi, 1e-9);
    const OdeIntegrator::Stop end = ode.advance(10);
    EXPECT_FALSE(end.event);
    EXPECT_DOUBLE_EQ(end.t, 10);
    EXPECT_NEAR(ode.state()[0], std::cos(10.0), 1e-8);
    EXPECT_NEAR(ode.state()[1], -std::sin(10.0), 1e-8);
    EXPECT_GT(ode.steps(), 10);
  }
}

TEST(OdeIntegrator, BothDirectionsAndRestarts) {
  OdeIntegrator ode = oscillator({0});
  ode.reset(0, V::Unit(2, 0));
  const OdeIntegrator::Stop falling = ode.advance(10);
  EXPECT_EQ(falling.fired[0], -1);
  EXPECT_NEAR(falling.t, std::numbers::pi / 2, 1e-7);  // the solution's own error, rtol 1e-8
  EXPECT_LT(std::abs(ode.state()[0]), 1e-10);          // the event itself: the guard is at zero
  const OdeIntegrator::Stop rising = ode.advance(10);
  EXPECT_EQ(rising.fired[0], 1);
  EXPECT_NEAR(rising.t, 1.5 * std::numbers::pi, 1e-7);

  // a bouncing reset at a falling crossing, events falling only: the next is pi later
  OdeIntegrator ball = oscillator({-1});
  ball.reset(0, V::Unit(2, 0));
  const double t1 = ball.advance(10).t;
  V x = ball.state();
  x[1] = -x[1];
  ball.reset(t1, x);
  const OdeIntegrator::Stop next = ball.advance(10);
  ASSERT_TRUE(next.event);
  EXPECT_NEAR(next.t, t1 + std::numbers::pi, 1e-7);
}

TEST(OdeIntegrator, InterpolatesWithinTheLastStep) {
  OdeIntegrator ode = oscillator({-1});
  ode.reset(0, V::Unit(2, 0));
  const double t = ode.advance(1.0).t;
  V x(2);
  ode.interpolate(0.5 * (t + 0.999 * t), x);  // inside the last step, near its end
  EXPECT_NEAR(x[0], std::cos(0.9995 * t), 1e-7);
  EXPECT_THROW(ode.interpolate(t + 10, x), IntegrationError);
}

TEST(OdeIntegrator, FailuresSayWhenAndWhere) {
  // a right-hand side that blows up in finite time: x' = x^2, x(0) = 1 -> t = 1
  IntegratorOptions few;
  few.max_steps = 5000;
  OdeIntegrator ode(
      1, [](double, OdeIntegrator::ConstRef x, OdeIntegrator::Ref xd) { xd[0] = x[0] * x[0]; }, 0,
      [](double, OdeIntegrator::ConstRef, OdeIntegrator::Ref) {}, {}, few);
  ode.reset(0, V::Ones(1));
  try {
    ode.advance(2);
    FAIL() << "x' = x^2 from 1 cannot reach t = 2";
  } catch (const IntegrationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the integrator failed at t = 0.99"), std::string::npos) << m;
    EXPECT_NE(m.find("state ("), std::string::npos) << m;
  }
  // an exception from the right-hand side reaches the caller as it was thrown
  OdeIntegrator throwing(
      1, [](double t, OdeIntegrator::ConstRef, OdeIntegrator::Ref) { if (t > 0.5) throw std::logic_error("singular"); }, 0,
      [](double, OdeIntegrator::ConstRef, OdeIntegrator::Ref) {}, {});
  throwing.reset(0, V::Ones(1));
  EXPECT_THROW(throwing.advance(1), std::logic_error);
  EXPECT_THROW(ode.reset(0, V::Constant(1, NAN)), IntegrationError);
}

}  // namespace
}  // namespace eom
