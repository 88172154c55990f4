// Tests that numeric evaluation allocates nothing once Data exists.
#include <gtest/gtest.h>

#include "eom/eom.hpp"
#include "support/malloc_counter.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

// every numeric call a controller makes in its loop, on a fixed and a floating tree
void expect_no_allocation(Model model, std::mt19937& rng) {
  // two contacts, on the links with the most moving joints above them
  std::vector<std::pair<int, int>> depth;
  for (int i = 0; i < model.nlink; ++i) {
    int d = 0;
    for (int k = i; k >= 0; k = model.link_parent[k]) d += joint_nv(model.joint_type[k]);
    depth.emplace_back(-d, i);
  }
  std::sort(depth.begin(), depth.end());
  add_contact(model, "a", model.link_name[depth[0].second], Eigen::Vector3d(0.1, 0.2, 0.3), ContactType::kPoint);
  // a second one where the base floats (a fixed random tree rarely has the 6 dof for two)
  const bool floating = model.free_joint_count() > 0;
  if (floating) add_contact(model, "b", model.link_name[depth[1].second], Eigen::Vector3d(-0.1, 0, 0.2), ContactType::kPoint);
  const ContactSet all = floating ? ContactSet{0, 1} : ContactSet{0};
  Data data(model);
  const Eigen::VectorXd q = test::random_configuration(rng, model);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd qdd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd u = test::random_vector(rng, model.nu);
  Eigen::VectorXd q_next(model.nq), dq(model.nv), x(model.nv);
  compute_forward_dynamics(model, data, q, qd, u);  // warm-up
  compute_contact_kinematics(model, data, q, qd);
  anchor_contacts(model, data);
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
    compute_inverse_dynamics_derivatives(model, data, q, qd, qdd);
    compute_gravity_derivatives(model, data, q);
    compute_forward_dynamics_derivatives(model, data, q, qd, qdd);
    compute_forward_dynamics(model, data, q, qd, u);
    compute_forward_dynamics_tau(model, data, q, qd, qdd);
    compute_contact_kinematics(model, data, q, qd);
    compute_constrained_dynamics(model, data, q, qd, u, ContactSet{0});
    compute_constrained_dynamics(model, data, q, qd, u, all, {100, 20});
    compute_constrained_input_response(model, data, all);
    compute_constrained_dynamics_derivatives(model, data, q, qd, qdd, all, {100, 20});
    compute_impact(model, data, q, qd, all, {0.5});
    compute_impact_derivatives(model, data, q, qd, all, {0.5});
    compute_reset(model, data, q, qd, all);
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
