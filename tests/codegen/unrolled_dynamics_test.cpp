// Tests `eom codegen`: headers generated at build time (biped with every
// function; panda, and a floating solo12 without the forward dynamics'
// partials (30 s of compiling), where ../shared/robots is present) compile,
// need only Eigen, and agree with the library on random states. Also: the local-frame
// algorithms they are traced from equal the library's world-frame ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "eom/algorithm/local_frame_algorithms.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "generated/biped_unrolled.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"
#if EOM_HAVE_ROBOT_HEADERS
#include "generated/panda_unrolled.hpp"
#include "generated/solo12_floating_unrolled.hpp"
#endif

namespace eom {
namespace {

// one generated namespace's functions, through their raw-array overloads
struct Generated {
  int nq, nv;
  void (*D)(const double*, double*);
  void (*Cqd)(const double*, const double*, double*);
  void (*G)(const double*, double*);
  void (*tau)(const double*, const double*, const double*, double*);
  void (*qdd)(const double*, const double*, const double*, double*);
  void (*dtau)(const double*, const double*, const double*, double*, double*);
  void (*dqdd)(const double*, const double*, const double*, double*, double*, double*, double*);
};
#define EOM_GENERATED(ns)                                                                                      \
  Generated {                                                                                                  \
    ns::nq, ns::nv, static_cast<void (*)(const double*, double*)>(&ns::mass_matrix),                           \
        static_cast<void (*)(const double*, const double*, double*)>(&ns::coriolis_vector),                    \
        static_cast<void (*)(const double*, double*)>(&ns::gravity),                                           \
        static_cast<void (*)(const double*, const double*, const double*, double*)>(&ns::inverse_dynamics),    \
        static_cast<void (*)(const double*, const double*, const double*, double*)>(&ns::forward_dynamics),    \
        nullptr, nullptr                                                                                       \
  }
// a header with inverse_dynamics_derivatives (all: and forward_dynamics_derivatives, as --derivatives writes)
#define EOM_GENERATED_WITH_DERIVATIVES(ns)                                                                           \
  [] {                                                                                                               \
    Generated g = EOM_GENERATED(ns);                                                                                 \
    g.dtau = static_cast<void (*)(const double*, const double*, const double*, double*, double*)>(                   \
        &ns::inverse_dynamics_derivatives);                                                                          \
    return g;                                                                                                        \
  }()
#define EOM_GENERATED_WITH_ALL_DERIVATIVES(ns)                                                                       \
  [] {                                                                                                               \
    Generated g = EOM_GENERATED_WITH_DERIVATIVES(ns);                                                                \
    g.dqdd = static_cast<void (*)(const double*, const double*, const double*, double*, double*, double*, double*)>( \
        &ns::forward_dynamics_derivatives);                                                                          \
    return g;                                                                                                        \
  }()

void expect_agreement(const Generated& gen, const Model& model) {
  ASSERT_EQ(gen.nq, model.nq);
  ASSERT_EQ(gen.nv, model.nv);
  Data data(model);
  std::mt19937 rng(8);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 3.0);
    const Eigen::VectorXd v = test::random_vector(rng, model.nv, 2.0), a = test::random_vector(rng, model.nv, 2.0);
    Eigen::MatrixXd D(model.nv, model.nv);
    Eigen::VectorXd Cqd(model.nv), G(model.nv), tau(model.nv);
    gen.D(q.data(), D.data());
    gen.Cqd(q.data(), v.data(), Cqd.data());
    gen.G(q.data(), G.data());
    gen.tau(q.data(), v.data(), a.data(), tau.data());
    const double scale = 1 + compute_mass_matrix(model, data, q).cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(D, compute_mass_matrix(model, data, q), 1e-12 * scale);
    EXPECT_MATRIX_NEAR(Cqd, compute_coriolis_vector(model, data, q, v), 1e-11 * scale);
    EXPECT_MATRIX_NEAR(G, compute_gravity(model, data, q), 1e-11 * scale);
    EXPECT_MATRIX_NEAR(tau, compute_inverse_dynamics(model, data, q, v, a), 1e-11 * scale);
    // forward dynamics: by D's factor here, by the articulated-body algorithm in the library
    Eigen::VectorXd qdd(model.nv);
    gen.qdd(q.data(), v.data(), tau.data(), qdd.data());
    const double fd_scale = 1 + a.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(qdd, compute_forward_dynamics_tau(model, data, q, v, tau), 1e-9 * fd_scale);
    EXPECT_MATRIX_NEAR(qdd, a, 1e-9 * fd_scale);
    // the partials, traced from the library's own sweeps
    if (gen.dtau == nullptr) continue;
    Eigen::MatrixXd dq(model.nv, model.nv), dv(model.nv, model.nv);
    gen.dtau(q.data(), v.data(), a.data(), dq.data(), dv.data());
    compute_inverse_dynamics_derivatives(model, data, q, v, a);
    const double dscale = 1 + data.dtau_dq.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(dq, data.dtau_dq, 1e-11 * dscale);
    EXPECT_MATRIX_NEAR(dv, data.dtau_dv, 1e-11 * dscale);
    if (gen.dqdd == nullptr) continue;
    Eigen::MatrixXd fq(model.nv, model.nv), fv(model.nv, model.nv), ftau(model.nv, model.nv);
    gen.dqdd(q.data(), v.data(), tau.data(), qdd.data(), fq.data(), fv.data(), ftau.data());
    compute_forward_dynamics_derivatives(model, data, q, v, tau);
    const double fscale = 1 + data.dqdd_dq.cwiseAbs().maxCoeff() + data.dqdd_dtau.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(qdd, a, 1e-9 * fd_scale);
    EXPECT_MATRIX_NEAR(fq, data.dqdd_dq, 1e-9 * fscale);
    EXPECT_MATRIX_NEAR(fv, data.dqdd_dv, 1e-9 * fscale);
    EXPECT_MATRIX_NEAR(ftau, data.dqdd_dtau, 1e-9 * fscale);
  }
}

TEST(Codegen, BipedAgreesWithLibrary) {
  expect_agreement(EOM_GENERATED_WITH_ALL_DERIVATIVES(eom_generated::biped_unrolled),
                   load_model(EOM_SOURCE_DIR "/examples/three_link.yaml"));
  // and the Eigen overloads give the same
  namespace gen = eom_generated::biped_unrolled;
  gen::Configuration q = gen::Configuration::Constant(0.3);
  gen::Vector v = gen::Vector::Constant(-0.2), a = gen::Vector::Constant(0.1);
  EXPECT_MATRIX_NEAR(gen::inverse_dynamics(q, v, a), Eigen::VectorXd(gen::mass_matrix(q) * a + gen::coriolis_vector(q, v) + gen::gravity(q)), 1e-12);
  EXPECT_MATRIX_NEAR(gen::forward_dynamics(q, v, gen::inverse_dynamics(q, v, a)), a, 1e-12);
  gen::Vector qdd;
  gen::Matrix dq, dv, dtau;
  gen::forward_dynamics_derivatives(q, v, gen::inverse_dynamics(q, v, a), qdd, dq, dv, dtau);
  EXPECT_MATRIX_NEAR(qdd, a, 1e-12);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(dtau * gen::mass_matrix(q)), Eigen::MatrixXd::Identity(gen::nv, gen::nv), 1e-12);
}

// --contact foot1 --contact foot2: the constrained dynamics, the impact map
// and their partials with both feet held, against the library's
TEST(Codegen, BipedContactFunctionsAgreeWithLibrary) {
  namespace gen = eom_generated::biped_unrolled;
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  const ContactSet feet = model.contacts({"foot1", "foot2"});
  ASSERT_EQ(gen::ncontact_row, 4);
  Data data(model);
  std::mt19937 rng(81);
  const int n = model.nv, m = gen::ncontact_row;
  // lambda's rows as the header orders them: the held rows of the model's stack
  const auto held = [&](const Eigen::MatrixXd& rows) { return Eigen::MatrixXd(rows.topRows(m)); };
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd v = test::random_vector(rng, n, 2.0), tau = test::random_vector(rng, n, 5.0);
    Eigen::VectorXd qdd(n), lambda(m), v_plus(n), impulse(m);
    gen::constrained_dynamics(q.data(), v.data(), tau.data(), qdd.data(), lambda.data());
    compute_constrained_dynamics_derivatives(model, data, q, v, tau, feet);
    const double scale = 1 + data.contact_force.cwiseAbs().maxCoeff() + data.qdd.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(qdd, data.qdd, 1e-10 * scale);
    EXPECT_MATRIX_NEAR(lambda, held(data.contact_force), 1e-10 * scale);
    Eigen::MatrixXd dq(n, n), dv(n, n), dtau(n, n), lq(m, n), lv(m, n), ltau(m, n);
    gen::constrained_dynamics_derivatives(q.data(), v.data(), tau.data(), qdd.data(), lambda.data(), dq.data(), dv.data(),
                                          dtau.data(), lq.data(), lv.data(), ltau.data());
    const double dscale = 1 + data.dlambda_dq.cwiseAbs().maxCoeff() + data.dqdd_dq.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(qdd, data.qdd, 1e-10 * scale);
    EXPECT_MATRIX_NEAR(dq, data.dqdd_dq, 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(dv, data.dqdd_dv, 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(dtau, data.dqdd_dtau, 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(lq, held(data.dlambda_dq), 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(lv, held(data.dlambda_dv), 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(ltau, held(data.dlambda_dtau), 1e-9 * dscale);
    // the impact with both feet closing (restitution 0)
    gen::impact(q.data(), v.data(), v_plus.data(), impulse.data());
    compute_impact_derivatives(model, data, q, v, feet);
    EXPECT_MATRIX_NEAR(v_plus, data.qd_plus, 1e-10 * scale);
    EXPECT_MATRIX_NEAR(impulse, held(data.contact_impulse), 1e-10 * scale);
    gen::impact_derivatives(q.data(), v.data(), v_plus.data(), dq.data(), dv.data());
    EXPECT_MATRIX_NEAR(dq, data.dqd_plus_dq, 1e-9 * dscale);
    EXPECT_MATRIX_NEAR(dv, data.dqd_plus_dqd_minus, 1e-9 * dscale);
  }
  // the Eigen overloads: the held feet do not accelerate, and are still after the impact
  gen::Configuration q = gen::Configuration::Constant(0.3);
  gen::Vector v = gen::Vector::Constant(-0.2), qdd, v_plus;
  gen::ContactVector lambda, impulse;
  gen::constrained_dynamics(q, v, gen::Vector::Zero(), qdd, lambda);
  gen::impact(q, v, v_plus, impulse);
  compute_contact_kinematics(model, data, q, v);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(data.contact_J * qdd + data.contact_Jdqd), Eigen::VectorXd::Zero(m), 1e-10);
  compute_contact_kinematics(model, data, q, v_plus);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(data.contact_J * v_plus), Eigen::VectorXd::Zero(m), 1e-12);
}

TEST(Codegen, SharedRobotsAgreeWithLibrary) {
#if EOM_HAVE_ROBOT_HEADERS
  expect_agreement(EOM_GENERATED(eom_generated::panda_unrolled), load_model(test::robots_dir() + "/panda.urdf"));
  ModelSpec spec = read_model_spec(test::robots_dir() + "/solo12.urdf");
  add_floating_base(spec);
  expect_agreement(EOM_GENERATED_WITH_DERIVATIVES(eom_generated::solo12_floating_unrolled), build_model(spec));
#else
  GTEST_SKIP() << "no ../shared/robots at configure time: robot headers were not generated";
#endif
}

TEST(LocalFrameAlgorithms, EqualTheWorldFrameOnes) {
  for (int nlink = 1; nlink <= 10; ++nlink) {
    std::mt19937 rng(90 + nlink);
    for (const Model& model : {test::random_model(rng, nlink), test::random_floating_model(rng, nlink)}) {
      if (model.nv == 0) continue;
      Data data(model);
      const Eigen::VectorXd q = test::random_configuration(rng, model);
      const Eigen::VectorXd v = test::random_vector(rng, model.nv), a = test::random_vector(rng, model.nv);
      EXPECT_MATRIX_NEAR(local::mass_matrix(model, q), compute_mass_matrix(model, data, q), 1e-11);
      EXPECT_MATRIX_NEAR(local::inverse_dynamics(model, q, v, &a, true), compute_inverse_dynamics(model, data, q, v, a), 1e-10);
      EXPECT_MATRIX_NEAR(local::inverse_dynamics<double>(model, q, v, nullptr, false), compute_coriolis_vector(model, data, q, v), 1e-10);
    }
  }
}

}  // namespace
}  // namespace eom
