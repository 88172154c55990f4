// Tests that numeric evaluation allocates nothing once Data exists.
#include <gtest/gtest.h>

#include "eom/eom.hpp"
#include "support/malloc_counter.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

// every numeric call a controller makes in its loop, on a fixed and a floating tree
void expect_no_allocation(const Model& model, std::mt19937& rng) {
  Data data(model);
  const Eigen::VectorXd q = test::random_configuration(rng, model);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd qdd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd u = test::random_vector(rng, model.nu);
  Eigen::VectorXd q_next(model.nq), dq(model.nv), x(model.nv);
  compute_forward_dynamics(model, data, q, qd, u);  // warm-up
  std::size_t count = 0;
  {
    test::CountAllocations counter;
    compute_forward_kinematics(model, data, q);
    compute_velocities(model, data, q, qd);
    compute_com_jacobian(model, data, q, model.nlink - 1);
    compute_kinetic_energy(model, data, q, qd);
    compute_potential_energy(model, data, q);
    compute_mass_matrix(model, data, q);
    factor_mass_matrix(model, data);
    x = qdd;
    solve_mass_matrix(model, data, x);
    compute_coriolis_matrix(model, data, q, qd);
    compute_coriolis_vector(model, data, q, qd);
    compute_gravity(model, data, q);
    compute_inverse_dynamics(model, data, q, qd, qdd);
    compute_forward_dynamics(model, data, q, qd, u);
    compute_forward_dynamics_tau(model, data, q, qd, qdd);
    integrate(model, q, qd, 0.01, q_next);
    difference(model, q, q_next, dq);
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
}

TEST(NoAllocation, EveryAlgorithmAfterWorkspaceIsBuilt) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  std::mt19937 rng(11);
  expect_no_allocation(test::random_model(rng, 12), rng);
}

TEST(NoAllocation, FloatingBaseToo) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  std::mt19937 rng(12);
  expect_no_allocation(test::random_floating_model(rng, 12), rng);
}

TEST(NoAllocation, CounterSeesAllocations) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  // the counter must be able to fail: an Eigen heap vector is one allocation
  std::size_t count = 0;
  {
    test::CountAllocations counter;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(100);
    count = counter.count();
    EXPECT_EQ(v.size(), 100);
  }
  EXPECT_GE(count, 1u);
}

}  // namespace
}  // namespace eom
