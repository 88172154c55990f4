// Tests `eom derive --form recursive --format cpp`: the headers generated at
// build time compile (this file includes them) and equal the library's
// numbers, which `eom eval` prints, at random states.
#include <gtest/gtest.h>

#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "generated/three_link_recursive.hpp"
#include "generated/two_link_arm_recursive.hpp"
#if EOM_HAVE_ROBOT_HEADERS
#include "generated/panda_recursive.hpp"
#endif
#include "support/matrix_near.hpp"
#include "support/robots.hpp"

namespace eom {
namespace {

template <typename Vector>
void randomize(Vector& x, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < x.size(); ++k) x[k] = u(rng);
}

TEST(RecursiveCode, BipedAgreesWithLibrary) {
  namespace gen = eom_generated::three_link_biped_recursive;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Data data(model);
  std::mt19937 rng(5);
  for (int s = 0; s < 50; ++s) {
    gen::Vector q, qd, qdd;
    randomize(q, rng);
    randomize(qd, rng);
    randomize(qdd, rng);
    EXPECT_MATRIX_NEAR(gen::mass_matrix(q), compute_mass_matrix(model, data, q), 1e-12);
    EXPECT_MATRIX_NEAR(gen::coriolis_vector(q, qd), compute_coriolis_vector(model, data, q, qd), 1e-12);
    EXPECT_MATRIX_NEAR(gen::gravity(q), compute_gravity(model, data, q), 1e-12);
    EXPECT_MATRIX_NEAR(gen::input_matrix(q), model.input_matrix, 0.0);
    EXPECT_MATRIX_NEAR(gen::inverse_dynamics(q, qd, qdd), compute_inverse_dynamics(model, data, q, qd, qdd), 1e-11);
  }
}

TEST(RecursiveCode, KeptParametersAreArguments) {
  namespace gen = eom_generated::two_link_arm_recursive;
  gen::Parameters p;
  p.m2 = 3.0;
  p.l1 = 0.7;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/two_link_arm.yaml", {{"m2", 3.0}, {"l1", 0.7}});
  Data data(model);
  const gen::Vector q(0.4, -1.1), qd(0.3, 2.0);
  EXPECT_MATRIX_NEAR(gen::mass_matrix(q, p), compute_mass_matrix(model, data, q), 1e-12);
  EXPECT_MATRIX_NEAR(gen::coriolis_vector(q, qd, p), compute_coriolis_vector(model, data, q, qd), 1e-12);
  EXPECT_MATRIX_NEAR(gen::gravity(q, p), compute_gravity(model, data, q), 1e-12);
}

#if EOM_HAVE_ROBOT_HEADERS
// the acceptance: Panda's recursive form as C++, equal to eom eval
TEST(RecursiveCode, PandaAgreesWithLibrary) {
  namespace gen = eom_generated::panda_recursive;
  const Model model = load_model(test::robots_dir() + "/panda.urdf");
  ASSERT_EQ(model.nq, gen::nq);
  Data data(model);
  std::mt19937 rng(9);
  for (int s = 0; s < 50; ++s) {
    gen::Vector q, qd, qdd;
    randomize(q, rng);
    randomize(qd, rng);
    randomize(qdd, rng);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_MATRIX_NEAR(gen::mass_matrix(q), D, 1e-12 * D.norm());
    EXPECT_MATRIX_NEAR(gen::coriolis_vector(q, qd), compute_coriolis_vector(model, data, q, qd), 1e-11);
    EXPECT_MATRIX_NEAR(gen::gravity(q), compute_gravity(model, data, q), 1e-11);
    EXPECT_MATRIX_NEAR(gen::inverse_dynamics(q, qd, qdd), compute_inverse_dynamics(model, data, q, qd, qdd), 1e-10);
  }
}
#else
TEST(RecursiveCode, PandaAgreesWithLibrary) { GTEST_SKIP() << "the shared robots are absent: panda.urdf"; }
#endif

}  // namespace
}  // namespace eom
