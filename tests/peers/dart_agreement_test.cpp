// eom against DART 6.12 on every robot of ../shared/robots, fixed and
// floating: D, C qd, G, inverse and forward dynamics at random states agree to
// 1e-9 relative, through the library and through `eom eval --format json`.
// Coordinates are matched by joint name (DART orders its dofs its own way);
// the free joint is converted explicitly: DART's FreeJoint takes positions
// (rotation vector, translation) and velocities (angular; linear) in the
// child frame, eom's takes (x y z, quaternion x y z w) and (linear; angular).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

struct Case {
  test::Robot robot;
  bool floating;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.robot.file << (c.floating ? " floating" : " fixed"); }

// The two libraries side by side for one robot, with the permutation between
// their velocity orders: dart_index[k] is the DART dof of eom velocity k.
class DartAgreement : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    path_ = test::robots_dir() + "/" + GetParam().robot.file;
    if (!std::filesystem::exists(path_)) GTEST_SKIP() << "robot file not found: " << path_ << " (set EOM_ROBOTS_DIR)";
    ModelSpec spec = read_model_spec(path_);
    if (GetParam().floating) add_floating_base(spec);
    model_ = build_model(spec);

    // links without <inertial> are massless in URDF; DART's default would be 1 kg
    dart::utils::DartLoader::Options options(nullptr, dart::utils::DartLoader::RootJointType::FIXED,
                                             dart::dynamics::Inertia(0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
    dart::utils::DartLoader loader(options);
    skeleton_ = loader.parseSkeleton(dart::common::Uri::createFromPath(path_));
    ASSERT_NE(skeleton_, nullptr);
    if (GetParam().floating) {
      free_ = skeleton_->getRootBodyNode()->changeParentJointType<dart::dynamics::FreeJoint>();
    }
    skeleton_->setGravity(model_.gravity);
    // URDF <dynamics damping friction> are not part of D, C, G: switch them off in DART
    for (std::size_t j = 0; j < skeleton_->getNumDofs(); ++j) {
      dart::dynamics::DegreeOfFreedom* dof = skeleton_->getDof(j);
      dof->setDampingCoefficient(0);
      dof->setCoulombFriction(0);
      dof->setSpringStiffness(0);
    }
    ASSERT_EQ(static_cast<int>(skeleton_->getNumDofs()), model_.nv);
    dart_index_.assign(model_.nv, -1);
    for (int i = 0; i < model_.nlink; ++i) {
      const int v0 = model_.joint_v_index[i];
      if (model_.joint_type[i] == JointType::kFree) {
        const int d0 = static_cast<int>(free_->getIndexInSkeleton(0));
        for (int k = 0; k < 3; ++k) {
          dart_index_[v0 + k] = d0 + 3 + k;  // linear after angular in DART
          dart_index_[v0 + 3 + k] = d0 + k;
        }
      } else if (v0 >= 0) {
        const dart::dynamics::DegreeOfFreedom* dof = skeleton_->getDof(model_.coordinate_name[model_.joint_q_index[i]]);
        ASSERT_NE(dof, nullptr) << "DART has no dof " << model_.coordinate_name[model_.joint_q_index[i]];
        dart_index_[v0] = static_cast<int>(dof->getIndexInSkeleton());
      }
    }
  }

  // eom vector (nv) -> DART order, and back
  Eigen::VectorXd to_dart(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(x.size());
    for (int k = 0; k < model_.nv; ++k) y[dart_index_[k]] = x[k];
    return y;
  }
  Eigen::VectorXd from_dart(const Eigen::VectorXd& y) const {
    Eigen::VectorXd x(y.size());
    for (int k = 0; k < model_.nv; ++k) x[k] = y[dart_index_[k]];
    return x;
  }
  Eigen::MatrixXd from_dart(const Eigen::MatrixXd& Y) const {
    Eigen::MatrixXd X(Y.rows(), Y.cols());
    for (int r = 0; r < model_.nv; ++r) {
      for (int c = 0; c < model_.nv; ++c) X(r, c) = Y(dart_index_[r], dart_index_[c]);
    }
    return X;
  }

  // sets DART's state from eom's q (nq) and v (nv)
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    Eigen::VectorXd positions(model_.nv);
    for (int i = 0; i < model_.nlink; ++i) {
      const int q0 = model_.joint_q_index[i], v0 = model_.joint_v_index[i];
      if (model_.joint_type[i] == JointType::kFree) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = Eigen::Quaterniond(q[q0 + 6], q[q0 + 3], q[q0 + 4], q[q0 + 5]).normalized().toRotationMatrix();
        X.translation() = q.segment<3>(q0);
        const Eigen::Vector6d p = dart::dynamics::FreeJoint::convertToPositions(X);
        const int d0 = static_cast<int>(free_->getIndexInSkeleton(0));
        positions.segment<6>(d0) = p;
      } else if (v0 >= 0) {
        positions[dart_index_[v0]] = q[q0];
      }
    }
    skeleton_->setPositions(positions);
    skeleton_->setVelocities(to_dart(v));
  }

  static void expect_close(const Eigen::MatrixXd& eom_value, const Eigen::MatrixXd& dart_value, const char* what) {
    const double scale = std::max(1.0, dart_value.cwiseAbs().maxCoeff());
    const double error = (eom_value - dart_value).cwiseAbs().maxCoeff();
    EXPECT_LE(error, 1e-9 * scale) << what << ": max |eom - DART| = " << error << " (scale " << scale << ")\neom:\n"
                                   << eom_value << "\nDART:\n" << dart_value;
  }

  std::string path_;
  Model model_;
  dart::dynamics::SkeletonPtr skeleton_;
  dart::dynamics::FreeJoint* free_ = nullptr;
  std::vector<int> dart_index_;
};

TEST_P(DartAgreement, MassCoriolisGravityInverseAndForwardDynamics) {
  Data data(model_);
  std::mt19937 rng(2026);
  for (int s = 0; s < 5; ++s) {
    SCOPED_TRACE("state " + std::to_string(s));
    const Eigen::VectorXd q = test::random_configuration(rng, model_, 1.5);
    const Eigen::VectorXd v = test::random_vector(rng, model_.nv, 1.0);
    const Eigen::VectorXd a = test::random_vector(rng, model_.nv, 1.0);
    set_state(q, v);
    expect_close(compute_mass_matrix(model_, data, q), from_dart(Eigen::MatrixXd(skeleton_->getMassMatrix())), "D");
    expect_close(compute_coriolis_vector(model_, data, q, v), from_dart(Eigen::VectorXd(skeleton_->getCoriolisForces())), "C qd");
    expect_close(compute_gravity(model_, data, q), from_dart(Eigen::VectorXd(skeleton_->getGravityForces())), "G");
    skeleton_->setAccelerations(to_dart(a));
    skeleton_->computeInverseDynamics();
    const Eigen::VectorXd tau = compute_inverse_dynamics(model_, data, q, v, a);
    expect_close(tau, from_dart(Eigen::VectorXd(skeleton_->getForces())), "inverse dynamics");
    const Eigen::VectorXd f = test::random_vector(rng, model_.nv, 5.0);
    skeleton_->setForces(to_dart(f));
    skeleton_->computeForwardDynamics();
    expect_close(compute_forward_dynamics_tau(model_, data, q, v, f), from_dart(Eigen::VectorXd(skeleton_->getAccelerations())),
                 "forward dynamics");
    // the Christoffel C is the one whose Ddot - 2C is skew (and C qd = RNEA's)
    const Eigen::MatrixXd C = compute_coriolis_matrix(model_, data, q, v);
    expect_close(C * v, from_dart(Eigen::VectorXd(skeleton_->getCoriolisForces())), "C(q, qd) qd");
    const double h = 1e-6;
    const Eigen::MatrixXd Dp = compute_mass_matrix(model_, data, integrate(model_, q, v, h));
    const Eigen::MatrixXd Dm = compute_mass_matrix(model_, data, integrate(model_, q, v, -h));
    const Eigen::MatrixXd N = (Dp - Dm) / (2 * h) - 2 * C;
    EXPECT_LE((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-6 * (1 + N.cwiseAbs().maxCoeff()));
  }
}

std::string words(const Eigen::VectorXd& x) {
  std::string out;
  for (Eigen::Index k = 0; k < x.size(); ++k) out += (k ? " " : "") + fmt::format("{:.17g}", x[k]);
  return out;
}

Eigen::MatrixXd json_matrix(const nlohmann::json& j) {
  if (!j.is_array() || j.empty()) return Eigen::MatrixXd(0, 0);
  if (!j[0].is_array()) {
    Eigen::VectorXd v(j.size());
    for (std::size_t k = 0; k < j.size(); ++k) v[k] = j[k].get<double>();
    return v;
  }
  Eigen::MatrixXd m(j.size(), j[0].size());
  for (std::size_t r = 0; r < j.size(); ++r) {
    for (std::size_t c = 0; c < j[r].size(); ++c) m(r, c) = j[r][c].get<double>();
  }
  return m;
}

// the acceptance command: eom eval ROBOT.urdf --q --qd --qdd --format json
TEST_P(DartAgreement, EvalJsonMatchesDart) {
  std::mt19937 rng(99);
  const Eigen::VectorXd q = test::random_configuration(rng, model_, 1.5);
  const Eigen::VectorXd v = test::random_vector(rng, model_.nv, 1.0);
  const Eigen::VectorXd a = test::random_vector(rng, model_.nv, 1.0);
  const test::CommandResult r = test::run_eom("eval " + path_ + (GetParam().floating ? " --floating-base" : "") +
                                              " --q '" + words(q) + "' --qd '" + words(v) + "' --qdd '" + words(a) +
                                              "' --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  set_state(q, v);
  expect_close(json_matrix(j["D"]), from_dart(Eigen::MatrixXd(skeleton_->getMassMatrix())), "D");
  expect_close(json_matrix(j["Cqd"]), from_dart(Eigen::VectorXd(skeleton_->getCoriolisForces())), "Cqd");
  expect_close(json_matrix(j["G"]), from_dart(Eigen::VectorXd(skeleton_->getGravityForces())), "G");
  skeleton_->setAccelerations(to_dart(a));
  skeleton_->computeInverseDynamics();
  expect_close(json_matrix(j["tau"]), from_dart(Eigen::VectorXd(skeleton_->getForces())), "tau");
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const test::Robot& r : test::shared_robots()) {
    out.push_back({r, false});
    out.push_back({r, true});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Robots, DartAgreement, ::testing::ValuesIn(cases()), [](const auto& info) {
  return test::robot_name(info.param.robot) + (info.param.floating ? "_floating" : "_fixed");
});

}  // namespace
}  // namespace eom
