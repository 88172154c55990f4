// Tests `eom derive --format cpp`: the headers generated at build time from
// examples/ compile (this file includes them) and agree with the library.
#include <gtest/gtest.h>

#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "generated/three_link.hpp"
#include "generated/three_link_regressor.hpp"
#include "generated/two_link_arm.hpp"
#include "support/matrix_near.hpp"
#include "support/malloc_counter.hpp"

namespace eom {
namespace {

TEST(GeneratedCode, BipedAgreesWithLibrary) {
  namespace gen = eom_generated::three_link_biped;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Data data(model);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int s = 0; s < 100; ++s) {
    gen::Vector q, qd;
    for (int k = 0; k < gen::nq; ++k) {
      q[k] = u(rng);
      qd[k] = u(rng);
    }
    Eigen::Matrix<double, 5, 5> D, C;
    Eigen::Matrix<double, 5, 1> G, Cqd;
    Eigen::Matrix<double, 5, 2> B;
    Eigen::Matrix<double, 3, 3> P;
    gen::mass_matrix(q, D);
    gen::coriolis_matrix(q, qd, C);
    gen::coriolis_vector(q, qd, Cqd);
    gen::gravity(q, G);
    gen::input_matrix(q, B);
    gen::com_positions(q, P);
    EXPECT_MATRIX_NEAR(D, compute_mass_matrix(model, data, q), 1e-12);
    EXPECT_MATRIX_NEAR(C, compute_coriolis_matrix(model, data, q, qd), 1e-12);
    EXPECT_MATRIX_NEAR(Cqd, compute_coriolis_vector(model, data, q, qd), 1e-12);
    EXPECT_MATRIX_NEAR(G, compute_gravity(model, data, q), 1e-12);
    EXPECT_MATRIX_NEAR(B, model.input_matrix, 0.0);
    // the return-value forms, named as in `eom codegen`
    EXPECT_MATRIX_NEAR(gen::mass_matrix(q), D, 0.0);
    EXPECT_MATRIX_NEAR(gen::gravity(q), G, 0.0);
    EXPECT_MATRIX_NEAR(gen::coriolis_vector(q, qd), Cqd, 0.0);
    static_assert(gen::nv == gen::nq);
    compute_velocities(model, data, q, qd);
    EXPECT_MATRIX_NEAR(P, data.P, 1e-12);
    EXPECT_NEAR(gen::kinetic_energy(q, qd), compute_kinetic_energy(model, data, q, qd), 1e-11);
    EXPECT_NEAR(gen::potential_energy(q), compute_potential_energy(model, data, q), 1e-11);
  }
}

TEST(GeneratedCode, KeptParametersAreArguments) {
  namespace gen = eom_generated::two_link_arm;
  gen::Parameters p;
  p.m2 = 3.0;
  p.l1 = 0.7;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/two_link_arm.yaml", {{"m2", 3.0}, {"l1", 0.7}});
  Data data(model);
  const gen::Vector q(0.4, -1.1);
  Eigen::Matrix2d D;
  gen::mass_matrix(q, D, p);
  EXPECT_MATRIX_NEAR(D, compute_mass_matrix(model, data, q), 1e-12);
}

TEST(GeneratedCode, RegressorAgreesWithLibrary) {
  namespace gen = eom_generated::three_link_biped_regressor;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Data data(model);
  const gen::Vector q(0.1, 0.9, 2.5, 2.0, 0.4), qd(-0.3, 0.2, 0.5, 0.9, -1.0), qdd(1, -2, 0.5, 0.3, 0.1);
  Eigen::Matrix<double, 5, 30> Y;
  gen::regressor(q, qd, qdd, Y);
  Eigen::MatrixXd Y_lib;
  compute_regressor(model, data, q, qd, qdd, Y_lib);
  EXPECT_MATRIX_NEAR(Y, Y_lib, 1e-12);
}

TEST(GeneratedCode, AllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  namespace gen = eom_generated::three_link_biped;
  const gen::Vector q = gen::Vector::Constant(0.3), qd = gen::Vector::Constant(-0.2);
  Eigen::Matrix<double, 5, 5> D, C;
  test::CountAllocations counter;
  gen::mass_matrix(q, D);
  gen::coriolis_matrix(q, qd, C);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace eom
