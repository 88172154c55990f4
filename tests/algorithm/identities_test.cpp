// Tests the dynamics algorithms against each other and against their
// definitions, on random states of random trees (revolute, prismatic and fixed
// joints, any axes, 1-12 links, shuffled coordinate order):
//   D symmetric positive definite, T = 1/2 qd^T D qd, G = dU/dq,
//   C = Christoffel symbols of finite-difference dD/dq, Ddot - 2C skew,
//   D qdd + C qd + G = RNEA, C qd = C(q, qd) qd, forward o inverse = identity.
// Finite differences appear only here, never in the library.
#include <gtest/gtest.h>


#include "eom/algorithm/eigenvalues.hpp"
#include "eom/eom.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

constexpr int kTreesPerSize = 4;

// All (model, state) pairs the tests run on; the seed is printed on failure.
template <typename Check>
void for_random_trees(Check check) {
  for (int nlink = 1; nlink <= 12; ++nlink) {
    for (int t = 0; t < kTreesPerSize; ++t) {
      const unsigned seed = 1000u * static_cast<unsigned>(nlink) + static_cast<unsigned>(t);
      SCOPED_TRACE("random tree: nlink " + std::to_string(nlink) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      const Model model = test::random_model(rng, nlink);
      if (model.nv == 0) continue;
      const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
      const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
      const Eigen::VectorXd qdd = test::random_vector(rng, model.nv, 2.0);
      check(model, q, qd, qdd);
    }
  }
}

using test::scale;

bool every_joint_carries_mass(const Model& model) {
  std::vector<double> subtree(model.link_mass);
  for (int i = model.nlink - 1; i > 0; --i) {
    if (model.link_parent[i] >= 0) subtree[model.link_parent[i]] += subtree[i];
  }
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_q_index[i] >= 0 && subtree[i] == 0) return false;
  }
  return true;
}

TEST(Identities, MassMatrixIsSymmetricPositiveDefinite) {
  for_random_trees([](const Model& model, const auto& q, const auto&, const auto&) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_MATRIX_NEAR(D, D.transpose(), 0.0);
    const double smallest = symmetric_eigenvalues(D)[0];
    // definite when every joint carries some mass; a joint carrying none has a zero row
    if (every_joint_carries_mass(model)) {
      EXPECT_GT(smallest, 1e-9 * scale(D));
    } else {
      EXPECT_GT(smallest, -1e-12 * scale(D));
    }
  });
}

// compute_mass_matrix holds the root joints at zero and works in each root
// link's frame (D does not depend on where a root's subtree is); inverse
// dynamics places every link in the world, roots included:
// D e_k = ID(q, 0, e_k) - ID(q, 0, 0), on fixed and floating trees
TEST(Identities, MassMatrixColumnsAreInverseDynamicsOfUnitAccelerations) {
  for (int nlink = 1; nlink <= 10; ++nlink) {
    std::mt19937 rng(700 + nlink);
    for (const Model& model : {test::random_model(rng, nlink), test::random_floating_model(rng, nlink)}) {
      if (model.nv == 0) continue;
      Data data(model);
      const Eigen::VectorXd q = test::random_configuration(rng, model, 3.0), zero = Eigen::VectorXd::Zero(model.nv);
      const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
      const Eigen::VectorXd bias = compute_inverse_dynamics(model, data, q, zero, zero);
      Eigen::MatrixXd columns(model.nv, model.nv);
      for (int k = 0; k < model.nv; ++k) {
        columns.col(k) = compute_inverse_dynamics(model, data, q, zero, Eigen::VectorXd::Unit(model.nv, k)) - bias;
      }
      EXPECT_MATRIX_NEAR(D, columns, 1e-10 * scale(D)) << "nlink " << nlink << (model.nq > model.nv ? ", floating" : "");
    }
  }
}

TEST(Identities, KineticEnergyIsHalfQdDQd) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto&) {
    Data data(model);
    const double T = compute_kinetic_energy(model, data, q, qd);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_NEAR(T, 0.5 * qd.dot(D * qd), 1e-12 * (1 + std::abs(T)));
  });
}

TEST(Identities, GravityIsGradientOfPotential) {
  for_random_trees([](const Model& model, const auto& q, const auto&, const auto&) {
    Data data(model);
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    Eigen::VectorXd dU(model.nq);
    const double h = 1e-6;
    for (int k = 0; k < model.nq; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      dU[k] = (compute_potential_energy(model, data, qp) - compute_potential_energy(model, data, qm)) / (2 * h);
    }
    EXPECT_MATRIX_NEAR(G, dU, 1e-6 * scale(G));
  });
}

// dD/dq_i by central differences
std::vector<Eigen::MatrixXd> mass_matrix_derivatives(const Model& model, Data& data, const Eigen::VectorXd& q) {
  std::vector<Eigen::MatrixXd> dD;
  const double h = 1e-6;
  for (int i = 0; i < model.nq; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::MatrixXd Dp = compute_mass_matrix(model, data, qp);
    dD.push_back((Dp - compute_mass_matrix(model, data, qm)) / (2 * h));
  }
  return dD;
}

TEST(Identities, CoriolisMatrixIsChristoffelSymbolsOfFirstKind) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto&) {
    Data data(model);
    const std::vector<Eigen::MatrixXd> dD = mass_matrix_derivatives(model, data, q);
    // the seed's LagrangianDynamics: C_kj = 1/2 sum_i (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qd_i
    const int n = model.nv;
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          expected(k, j) += 0.5 * (dD[i](k, j) + dD[j](k, i) - dD[k](i, j)) * qd[i];
    const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
    EXPECT_MATRIX_NEAR(C, expected, 1e-6 * scale(C));
  });
}

TEST(Identities, DdotMinusTwoCIsSkewSymmetric) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto&) {
    Data data(model);
    const double h = 1e-6;
    const Eigen::MatrixXd Dp = compute_mass_matrix(model, data, q + h * qd);
    const Eigen::MatrixXd Dm = compute_mass_matrix(model, data, q - h * qd);
    const Eigen::MatrixXd Ddot = (Dp - Dm) / (2 * h);
    const Eigen::MatrixXd N = Ddot - 2 * compute_coriolis_matrix(model, data, q, qd);
    EXPECT_MATRIX_NEAR(N, -N.transpose(), 1e-6 * scale(Ddot));
  });
}

TEST(Identities, EquationsOfMotionEqualInverseDynamics) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto& qdd) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
    const Eigen::VectorXd Cqd = compute_coriolis_vector(model, data, q, qd);
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    const double tol = 1e-10 * (1 + tau.cwiseAbs().maxCoeff());
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(D * qdd + C * qd + G), tau, tol);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(C * qd), Cqd, tol);
    // G = RNEA(q, 0, 0); D column k = RNEA(q, 0, e_k) - G
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
    EXPECT_MATRIX_NEAR(compute_inverse_dynamics(model, data, q, zero, zero), G, tol);
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
      EXPECT_MATRIX_NEAR(Eigen::VectorXd(compute_inverse_dynamics(model, data, q, zero, e) - G),
                         Eigen::VectorXd(D.col(k)), tol);
    }
  });
}

TEST(Identities, ForwardThenInverseDynamicsIsIdentity) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto& qdd) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    const Eigen::VectorXd eigen = symmetric_eigenvalues(D);
    if (eigen[0] < 1e-6) return;
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    const Eigen::VectorXd back = compute_forward_dynamics_tau(model, data, q, qd, tau);
    const double cond = eigen.maxCoeff() / eigen[0];
    EXPECT_MATRIX_NEAR(back, qdd, 1e-12 * cond * (1 + qdd.cwiseAbs().maxCoeff()));
  });
}

TEST(Identities, TreeFactorizationSolvesLikeADenseOne) {
  // L^T diag L along the tree, with coordinates in shuffled (non-tree) order
  for_random_trees([](const Model& model, const auto& q, const auto&, const auto& b) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    const Eigen::VectorXd eigen = symmetric_eigenvalues(D);
    if (eigen[0] < 1e-6) return;
    factor_mass_matrix(model, data);
    Eigen::VectorXd x = b;
    solve_mass_matrix(model, data, x);
    const double cond = eigen.maxCoeff() / eigen[0];
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(D * x), Eigen::VectorXd(b), 1e-12 * cond * (1 + b.cwiseAbs().maxCoeff()));
  });
}

TEST(Identities, ForwardDynamicsThroughInputMatrix) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto&) {
    if (model.nu == 0) return;
    Data data(model);
    std::mt19937 rng(3);
    const Eigen::VectorXd u = test::random_vector(rng, model.nu, 5.0);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    if (symmetric_eigenvalues(D)[0] < 1e-6) return;
    const Eigen::VectorXd qdd = compute_forward_dynamics(model, data, q, qd, u);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_MATRIX_NEAR(tau, Eigen::VectorXd(model.input_matrix * u), 1e-8 * (1 + tau.cwiseAbs().maxCoeff()));
  });
}

TEST(Identities, EnergyRateIsPowerOfGeneralizedForces) {
  // d/dt (T + U) = qd^T tau along any motion (the D-dot - 2C skew property in action)
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto& qdd) {
    Data data(model);
    const double h = 1e-6;
    const auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      return compute_kinetic_energy(model, data, qq, vv) + compute_potential_energy(model, data, qq);
    };
    const Eigen::VectorXd q_p = q + h * qd + 0.5 * h * h * qdd, q_m = q - h * qd + 0.5 * h * h * qdd;
    const double rate = (energy(q_p, qd + h * qdd) - energy(q_m, qd - h * qdd)) / (2 * h);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_NEAR(rate, qd.dot(tau), 1e-5 * (1 + std::abs(rate)));
  });
}

TEST(Identities, SizeErrorsNameTheArgument) {
  std::mt19937 rng(1);
  const Model model = test::random_model(rng, 4);
  Data data(model);
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(model.nq + 2);
  try {
    compute_mass_matrix(model, data, wrong);
    FAIL() << "no error for a wrong-sized q";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("q has " + std::to_string(model.nq + 2) + " entries, model.nq is " +
                                          std::to_string(model.nq)),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

TEST(Identities, RegressorTimesParametersIsInverseDynamics) {
  for_random_trees([](const Model& model, const auto& q, const auto& qd, const auto& qdd) {
    Data data(model);
    Eigen::MatrixXd Y;
    Eigen::VectorXd pi;
    compute_regressor(model, data, q, qd, qdd, Y);
    inertial_parameters(model, pi);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(Y * pi), tau, 1e-10 * (1 + tau.cwiseAbs().maxCoeff()));
  });
}

}  // namespace
}  // namespace eom
