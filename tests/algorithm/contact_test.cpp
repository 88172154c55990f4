// Contacts, constrained dynamics and impacts, proven by identities on random
// floating and fixed trees and on the seed's biped:
// - J and dJ/dt qd against finite differences of the contact positions along
//   integrate (the configuration manifold's paths of constant velocity);
// - constrained forward dynamics: J qdd + dJ/dt qd = 0 and
//   RNEA(q, qd, qdd) = tau + J^T lambda; Baumgarte drives the rows as asked;
// - impacts: J qd+ = -e J qd-, D (qd+ - qd-) = J^T Lambda, Carnot's energy
//   loss 1/2 (qd- - qd+)^T D (qd- - qd+) for a plastic impact, (1 - e^2)
//   times it with restitution, never a gain;
// - the biped: constrained qdd with foot 1 held equals the pinned model's
//   forward dynamics (examples/three_link_pinned.yaml); angular momentum
//   about the striking foot is conserved; the relabelled state has the new
//   stance foot where the old swing foot was.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/files/yaml.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"

#include <filesystem>

namespace eom {
namespace {

using test::matrix_near;

// contact positions, stacked like the rows (planar points: x, y)
Eigen::VectorXd contact_rows(const Model& model, const Eigen::VectorXd& q) {
  Data data(model);
  compute_contact_kinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  Eigen::VectorXd out(model.ncontact_row);
  for (int c = 0; c < model.ncontact; ++c) {
    for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) out[model.contact_row[c] + r] = data.contact_p_W(r, c);
  }
  return out;
}

// a floating or fixed random tree with point contacts on two distinct links
Model with_contacts(Model model, std::mt19937& rng, int count) {
  std::uniform_int_distribution<int> pick(0, model.nlink - 1);
  std::vector<int> used;
  for (int k = 0; k < count; ++k) {
    int link = pick(rng);
    for (int tries = 0; tries < 20 && std::find(used.begin(), used.end(), link) != used.end(); ++tries) link = pick(rng);
    used.push_back(link);
    add_contact(model, "c" + std::to_string(k), model.link_name[link], test::random_vector(rng, 3, 0.5),
                ContactType::kPoint);
  }
  return model;
}

double kinetic(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Data data(model);
  return compute_kinetic_energy(model, data, q, qd);
}

// The checks on one model and state, for the set `active`; false when the
// set loses rank at this state (a legitimate refusal, counted by callers).
bool check_identities(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, ContactSet active,
                      std::mt19937& rng) {
  Data data(model);
  const Eigen::VectorXd tau = test::random_vector(rng, model.nv, 3.0);
  try {
    compute_constrained_dynamics_tau(model, data, q, qd, tau, active);
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("loses rank"), std::string::npos) << e.what();
    return false;
  }
  const Eigen::VectorXd qdd = data.qdd, lambda = data.contact_force;
  const double s = 1 + qdd.cwiseAbs().maxCoeff() + lambda.cwiseAbs().maxCoeff();

  // the response to the inputs from the same factors: qdd is affine in tau, so
  // adding B e_i moves qdd by exactly the i-th column
  if (model.nu > 0) {
    Data affine(model);
    compute_constrained_dynamics_tau(model, affine, q, qd, tau, active);
    const Eigen::MatrixXd response = compute_constrained_input_response(model, affine, active);
    EXPECT_TRUE(matrix_near(affine.qdd, qdd, 0));  // untouched
    for (int i = 0; i < model.nu; ++i) {
      Data moved(model);
      const Eigen::VectorXd tau_i = tau + model.input_matrix.col(i);
      const Eigen::VectorXd qdd_i = compute_constrained_dynamics_tau(model, moved, q, qd, tau_i, active);
      EXPECT_TRUE(matrix_near(response.col(i), qdd_i - qdd, 1e-9 * s)) << "input " << i;
    }
  }

  // J and dJ/dt qd by finite differences along integrate
  const double h = 1e-5;
  const Eigen::VectorXd p_plus = contact_rows(model, integrate(model, q, qd, h));
  const Eigen::VectorXd p_minus = contact_rows(model, integrate(model, q, qd, -h));
  const Eigen::VectorXd p0 = contact_rows(model, q);
  EXPECT_TRUE(matrix_near(data.contact_J * qd, (p_plus - p_minus) / (2 * h), 1e-6 * (1 + qd.norm())));
  EXPECT_TRUE(matrix_near(data.contact_Jdqd, (p_plus - 2 * p0 + p_minus) / (h * h), 2e-3 * (1 + qd.squaredNorm())));
  // velocities agree with J qd
  for (int c = 0; c < model.ncontact; ++c) {
    for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) {
      EXPECT_NEAR(data.contact_v_W(r, c), data.contact_J.row(model.contact_row[c] + r).dot(qd), 1e-10 * (1 + qd.norm()));
    }
  }

  // held rows do not accelerate; the equations of motion hold with J^T lambda
  for (int c = 0; c < model.ncontact; ++c) {
    for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) {
      const int row = model.contact_row[c] + r;
      const double a = data.contact_J.row(row).dot(qdd) + data.contact_Jdqd[row];
      if (active.contains(c)) {
        EXPECT_NEAR(a, 0, 1e-9 * s) << model.contact_name[c];
      } else {
        EXPECT_EQ(lambda[row], 0) << model.contact_name[c];
      }
    }
  }
  const Eigen::MatrixXd J = data.contact_J;
  Data check(model);
  const Eigen::VectorXd rnea = compute_inverse_dynamics(model, check, q, qd, qdd);
  EXPECT_TRUE(matrix_near(rnea, tau + J.transpose() * lambda, 1e-9 * s));

  // impact, plastic and with restitution
  const Eigen::MatrixXd D = compute_mass_matrix(model, check, q);
  double plastic_loss = 0;
  for (const double e : {0.0, 0.4, 1.0}) {
    compute_impact(model, data, q, qd, active, {e});
    const Eigen::VectorXd qd_plus = data.qd_plus, impulse = data.contact_impulse;
    const double si = 1 + qd.cwiseAbs().maxCoeff() + impulse.cwiseAbs().maxCoeff();
    for (int c = 0; c < model.ncontact; ++c) {
      if (!active.contains(c)) continue;
      for (int r = 0; r < contact_dim(model.contact_type[c]); ++r) {
        const int row = model.contact_row[c] + r;
        EXPECT_NEAR(J.row(row).dot(qd_plus), -e * J.row(row).dot(qd), 1e-9 * si);
        EXPECT_NEAR(data.contact_v_plus[row], J.row(row).dot(qd_plus), 1e-9 * si);
      }
    }
    EXPECT_TRUE(matrix_near(D * (qd_plus - qd), J.transpose() * impulse, 1e-9 * si));
    const double loss = kinetic(model, q, qd) - kinetic(model, q, qd_plus);
    const double scale_T = 1 + kinetic(model, q, qd);
    EXPECT_GE(loss, -1e-10 * scale_T) << "energy gained at e = " << e;
    if (e == 0) {
      // Carnot: the energy lost is the energy of the velocity jump
      plastic_loss = loss;
      EXPECT_NEAR(loss, 0.5 * (qd - qd_plus).dot(D * (qd - qd_plus)), 1e-9 * scale_T);
    } else {
      EXPECT_NEAR(loss, (1 - e * e) * plastic_loss, 1e-9 * scale_T);
    }
  }
  return true;
}

TEST(Contact, IdentitiesOnRandomFloatingTrees) {
  int checked = 0;
  for (int nlink = 2; nlink <= 10; ++nlink) {
    for (int t = 0; t < 3; ++t) {
      const unsigned seed = 9100u + 10u * static_cast<unsigned>(nlink) + static_cast<unsigned>(t);
      SCOPED_TRACE("floating tree: nlink " + std::to_string(nlink) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      const Model model = with_contacts(test::random_floating_model(rng, nlink), rng, 2);
      const Eigen::VectorXd q = test::random_configuration(rng, model);
      const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
      for (const ContactSet active : {ContactSet{0}, ContactSet{1}, ContactSet{0, 1}}) {
        checked += check_identities(model, q, qd, active, rng) ? 1 : 0;
      }
    }
  }
  EXPECT_GE(checked, 60) << "too many random contact sets lost rank to prove much";
}

// the link with the most moving joints above it: a point there can move in 3-D
int deepest_link(const Model& model) {
  int best = 0, best_depth = -1;
  for (int i = 0; i < model.nlink; ++i) {
    int depth = 0;
    for (int k = i; k >= 0; k = model.link_parent[k]) depth += joint_nv(model.joint_type[k]);
    if (depth > best_depth) {
      best = i;
      best_depth = depth;
    }
  }
  return best;
}

TEST(Contact, IdentitiesOnRandomFixedTrees) {
  int checked = 0;
  for (int nlink = 3; nlink <= 12; ++nlink) {
    for (int t = 0; t < 3; ++t) {
      const unsigned seed = 9300u + 10u * static_cast<unsigned>(nlink) + static_cast<unsigned>(t);
      SCOPED_TRACE("fixed tree: nlink " + std::to_string(nlink) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      Model model = test::random_model(rng, nlink);
      add_contact(model, "tip", model.link_name[deepest_link(model)], test::random_vector(rng, 3, 0.5), ContactType::kPoint);
      const Eigen::VectorXd q = test::random_configuration(rng, model);
      const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
      checked += check_identities(model, q, qd, ContactSet{0}, rng) ? 1 : 0;
    }
  }
  EXPECT_GE(checked, 8) << "too many random contacts lost rank to prove much";
}

TEST(Contact, BaumgarteDrivesTheRowsAsAsked) {
  std::mt19937 rng(5);
  Model model = with_contacts(test::random_floating_model(rng, 6), rng, 1);
  Data data(model);
  const Eigen::VectorXd q = test::random_configuration(rng, model), qd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd tau = test::random_vector(rng, model.nv);
  // no anchors yet: a position gain is refused, not pulled to NaN
  EXPECT_THROW(compute_constrained_dynamics_tau(model, data, q, qd, tau, {0}, {10, 0}), ArgumentError);
  compute_contact_kinematics(model, data, q, qd);
  anchor_contacts(model, data);
  const Eigen::Vector3d offset(0.01, -0.02, 0.03);
  data.contact_anchor_W.col(0) -= offset;  // the point has drifted by offset
  const double kp = 100, kd = 20;
  compute_constrained_dynamics_tau(model, data, q, qd, tau, {0}, {kp, kd});
  const Eigen::Vector3d a = data.contact_J.topRows(3) * data.qdd + data.contact_Jdqd.head(3);
  EXPECT_TRUE(matrix_near(a, -kd * data.contact_v_W.col(0) - kp * offset, 1e-9 * (1 + a.norm())));
}

TEST(Contact, RedundantContactsAreNamed) {
  std::mt19937 rng(3);
  Model model = test::random_floating_model(rng, 4);
  add_contact(model, "heel", model.link_name[2], Eigen::Vector3d(0.1, 0, 0), ContactType::kPoint);
  add_contact(model, "heel_again", model.link_name[2], Eigen::Vector3d(0.1, 0, 0), ContactType::kPoint);
  Data data(model);
  const Eigen::VectorXd q = test::random_configuration(rng, model), qd = Eigen::VectorXd::Zero(model.nv);
  try {
    compute_impact(model, data, q, qd, model.contacts({"heel", "heel_again"}));
    FAIL() << "a repeated contact must be refused";
  } catch (const ArgumentError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("contact 'heel_again' holds 3 of its 3 directions already held by 'heel'"), std::string::npos) << m;
  }
  EXPECT_THROW(model.contacts({"toe"}), ArgumentError);
  EXPECT_THROW(add_contact(model, "heel", model.link_name[1], Eigen::Vector3d::Zero(), ContactType::kPoint), ArgumentError);
  EXPECT_THROW(add_contact(model, "x", "no_such_link", Eigen::Vector3d::Zero(), ContactType::kPoint), ArgumentError);
  EXPECT_THROW(add_contact(model, "y", model.link_name[1], Eigen::Vector3d::Zero(), ContactType::kPlanarPoint),
               ArgumentError);  // a floating model is not planar
  Data stale(test::random_floating_model(rng, 4));
  EXPECT_THROW(compute_impact(model, stale, q, qd, {0}), ArgumentError);
}

TEST(Contact, LumpingFixedLinksCarriesTheContacts) {
  // a foot welded under a shin: lumped into the shin, its contact moves with it
  const char* text = R"(
name: leg
links:
  - {name: thigh, parent: world, joint: {type: revolute, axis: [0, 1, 0]}, mass: 2, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
  - {name: shin, parent: thigh, joint: {type: revolute, axis: [0, 1, 0], origin: {xyz: [0, 0, -0.4]}}, mass: 1, com: [0, 0, -0.2], inertia: {ixx: 0.05, iyy: 0.05, izz: 0.01}}
  - {name: foot, parent: shin, joint: {type: fixed, origin: {xyz: [0.05, 0, -0.4], rpy: [0, 0.3, 0]}}, mass: 0.2, inertia: {ixx: 0.001, iyy: 0.001, izz: 0.001}}
contacts:
  - {name: toe, link: foot, point: [0.1, 0, -0.02]}
)";
  const ModelDescription description = describe_model(read_model_yaml_string(text, "leg.yaml"));
  const Model plain = build_model(description);
  const Model lumped = load_description(description);
  ASSERT_LT(lumped.nlink, plain.nlink);
  EXPECT_EQ(lumped.link_name[lumped.contact_link[0]], "shin");
  const Eigen::Vector2d q(0.4, -0.9), qd(1.0, -2.0);
  Data a(plain), b(lumped);
  compute_contact_kinematics(plain, a, q, qd);
  compute_contact_kinematics(lumped, b, q, qd);
  EXPECT_TRUE(matrix_near(a.contact_p_W, b.contact_p_W, 1e-14));
  EXPECT_TRUE(matrix_near(a.contact_J, b.contact_J, 1e-14));
  EXPECT_TRUE(matrix_near(a.contact_Jdqd, b.contact_Jdqd, 1e-13));
}

// ---- 3-D robots from ../shared/robots, floating, with several feet -----------

Model robot_with_feet(const std::string& file, const std::vector<std::string>& feet) {
  LoadOptions options;
  options.floating_base = true;
  Model model = load_urdf(test::robots_dir() + "/" + file, options);
  for (const std::string& f : feet) add_contact(model, f, f, Eigen::Vector3d::Zero(), ContactType::kPoint);
  return model;
}

TEST(Contact, Solo12LandsOnFourFeet) {
  if (!std::filesystem::exists(test::robots_dir() + "/solo12.urdf")) GTEST_SKIP() << "no " << test::robots_dir() << "/solo12.urdf";
  const Model model = robot_with_feet("solo12.urdf", {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"});
  ASSERT_EQ(model.ncontact_row, 12);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    EXPECT_TRUE(check_identities(model, q, qd, model.contacts({"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}), rng));
    EXPECT_TRUE(check_identities(model, q, qd, model.contacts({"FL_FOOT", "HR_FOOT"}), rng));
  }
}

TEST(Contact, ICubOnOneAndTwoFeet) {
  if (!std::filesystem::exists(test::robots_dir() + "/icub.urdf")) GTEST_SKIP() << "no " << test::robots_dir() << "/icub.urdf";
  const Model model = robot_with_feet("icub.urdf", {"l_sole", "r_sole"});
  std::mt19937 rng(29);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 0.5);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 1.0);
    EXPECT_TRUE(check_identities(model, q, qd, model.contacts({"l_sole"}), rng));
    EXPECT_TRUE(check_identities(model, q, qd, model.contacts({"l_sole", "r_sole"}), rng));
  }
}

// ---- the seed's biped -------------------------------------------------------

std::string example(const char* name) { return std::string(EOM_SOURCE_DIR) + "/examples/" + name; }

// A double-support state: torso leaning, legs spread by 2 alpha, both feet on
// the ground; foot 1 stays (its velocity is zero), foot 2 comes down.
struct BipedState {
  Eigen::VectorXd q, qd;
};
BipedState strike_state(const Model& model) {
  const double alpha = 0.3, q3 = 0.1, l = 1.0;
  BipedState s;
  // absolute leg angles pi + alpha (foot 1 behind the hip) and pi - alpha (foot 2 ahead)
  const double th1 = std::numbers::pi + alpha, th2 = std::numbers::pi - alpha;
  s.q.resize(5);
  s.q << 0, -l * std::cos(th1), th1 - q3, th2 - q3, q3;
  s.q[0] = -l * std::sin(th1);  // foot 1 at the origin
  // velocities: stance leg turning with foot 1 still, swing leg and torso moving
  // absolute rates of leg 1 (vaulting forward), leg 2 (swinging forward) and torso
  const double w1 = 0.8, w2 = -0.3, w3 = 0.1;
  s.qd.resize(5);
  s.qd << l * std::cos(th1) * -w1, l * std::sin(th1) * w1, w1 - w3, w2 - w3, w3;
  (void)model;
  return s;
}

TEST(Contact, BipedFeetAndRelabelFromTheModelFile) {
  const Model model = load_model(example("three_link.yaml"));
  ASSERT_EQ(model.ncontact, 2);
  EXPECT_EQ(model.contact_name[0], "foot1");
  EXPECT_EQ(model.contact_type[1], ContactType::kPlanarPoint);
  EXPECT_EQ(model.ncontact_row, 4);
  ASSERT_FALSE(model.relabel.empty());
  Eigen::MatrixXd swap = Eigen::MatrixXd::Identity(5, 5);
  swap(2, 2) = swap(3, 3) = 0;
  swap(2, 3) = swap(3, 2) = 1;
  EXPECT_TRUE(matrix_near(model.relabel.A, swap, 0));
  EXPECT_TRUE(matrix_near(model.relabel.A_v, swap, 0));
  EXPECT_TRUE(matrix_near(model.relabel.b, Eigen::VectorXd::Zero(5), 0));

  // both feet on the ground in the test state, foot 1 at rest
  const BipedState s = strike_state(model);
  Data data(model);
  compute_contact_kinematics(model, data, s.q, s.qd);
  EXPECT_NEAR(data.contact_p_W(0, 0), 0, 1e-12);
  EXPECT_NEAR(data.contact_p_W(1, 0), 0, 1e-12);
  EXPECT_NEAR(data.contact_p_W(1, 1), 0, 1e-12);
  EXPECT_NEAR(data.contact_v_W.col(0).norm(), 0, 1e-12);
  EXPECT_LT(data.contact_v_W(1, 1), 0);  // foot 2 comes down
}

TEST(Contact, BipedConstrainedDynamicsEqualsThePinnedModel) {
  const Model free = load_model(example("three_link.yaml"));
  const Model pinned = load_model(example("three_link_pinned.yaml"));
  const BipedState s = strike_state(free);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd u = test::random_vector(rng, 2, 20.0);
    Data data(free);
    compute_constrained_dynamics(free, data, s.q, s.qd, u, free.contacts({"foot1"}));
    // the same state in the pinned coordinates (th1, q1, q2), th1 = q1 + q3
    Eigen::Vector3d qp(s.q[2] + s.q[4], s.q[2], s.q[3]), qdp(s.qd[2] + s.qd[4], s.qd[2], s.qd[3]);
    Data pd(pinned);
    const Eigen::VectorXd qdd_pinned = compute_forward_dynamics(pinned, pd, qp, qdp, u);
    EXPECT_NEAR(data.qdd[2] + data.qdd[4], qdd_pinned[0], 1e-10);
    EXPECT_NEAR(data.qdd[2], qdd_pinned[1], 1e-10);
    EXPECT_NEAR(data.qdd[3], qdd_pinned[2], 1e-10);
    // the held foot does not accelerate; the contact force carries the robot
    EXPECT_NEAR((data.contact_J.topRows(2) * data.qdd + data.contact_Jdqd.head(2)).norm(), 0, 1e-10);
  }
}

// angular momentum (z) of the whole robot about a point p of the plane
double angular_momentum_about(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::Vector3d& p) {
  Data data(model);
  compute_velocities(model, data, q, qd);
  Vec6<double> h = Vec6<double>::Zero();  // (linear; angular about the origin)
  for (int i = 0; i < model.nlink; ++i) h += data.link_I_W[i].apply(data.link_v_W[i]);
  return (h.tail<3>() - p.cross(h.head<3>())).z();
}

TEST(Contact, BipedImpactKeepsAngularMomentumAboutTheStrikingFootAndRelabels) {
  const Model model = load_model(example("three_link.yaml"));
  const BipedState s = strike_state(model);
  Data data(model);
  compute_reset(model, data, s.q, s.qd, model.contacts({"foot2"}));
  const Eigen::VectorXd qd_plus = data.qd_plus;
  // the striking foot stops; the released one lifts off
  EXPECT_NEAR((data.contact_J.bottomRows(2) * qd_plus).norm(), 0, 1e-12);
  EXPECT_GT(data.contact_v_plus[1], 0) << "foot 1 should leave the ground";
  const Eigen::Vector3d foot2 = data.contact_p_W.col(1);
  EXPECT_NEAR(angular_momentum_about(model, s.q, qd_plus, foot2), angular_momentum_about(model, s.q, s.qd, foot2),
              1e-12);
  // energy: lost, by Carnot's amount
  EXPECT_LT(kinetic(model, s.q, qd_plus), kinetic(model, s.q, s.qd));
  // relabelled: the new stance foot (foot 1) is where foot 2 struck, at rest
  Data after(model);
  compute_contact_kinematics(model, after, data.reset_q, data.reset_qd);
  EXPECT_TRUE(matrix_near(after.contact_p_W.col(0), foot2, 1e-12));
  EXPECT_NEAR(after.contact_v_W.col(0).norm(), 0, 1e-12);
  EXPECT_TRUE(matrix_near(after.contact_p_W.col(1), data.contact_p_W.col(0), 1e-12));
  // the impulse pushes up and the check finds nothing wrong
  EXPECT_TRUE(check_impact(model, data, model.contacts({"foot2"}), model.contacts({"foot1"}), 0.7).empty());
}

TEST(Contact, ImpactChecksSayWhichAssumptionFails) {
  const Model model = load_model(example("three_link.yaml"));
  BipedState s = strike_state(model);
  Data data(model);
  // the released foot 1 pushed down hard: it cannot lift off
  s.qd[1] -= 3;
  compute_impact(model, data, s.q, s.qd, model.contacts({"foot2"}));
  const std::vector<std::string> problems =
      check_impact(model, data, model.contacts({"foot2"}), model.contacts({"foot1"}), 0.01);
  std::string all;
  for (const std::string& p : problems) all += p + "\n";
  EXPECT_NE(all.find("contact 'foot1': released, but it moves into the ground"), std::string::npos) << all;
  EXPECT_NE(all.find("friction cone"), std::string::npos) << all;
  // a foot moving up at "impact" needs the ground to pull
  BipedState up = strike_state(model);
  up.qd = -up.qd;
  compute_impact(model, data, up.q, up.qd, model.contacts({"foot2"}));
  const std::vector<std::string> pull = check_impact(model, data, model.contacts({"foot2"}), {}, -1);
  ASSERT_EQ(pull.size(), 1u);
  EXPECT_NE(pull[0].find("normal impulse is negative"), std::string::npos) << pull[0];
}

TEST(Contact, RelabelMapsMustBeBijections) {
  Model model = load_model(example("three_link.yaml"));
  EXPECT_THROW(set_relabel(model, {{"q1", {{"q2", 1}}, 0}, {"q2", {{"q2", 1}}, 0}}), ArgumentError);
  try {
    set_relabel(model, {{"q1", {{"q2", 1}}, 0}, {"q2", {{"q2", 1}}, 0}});
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("not a bijection"), std::string::npos) << e.what();
  }
  EXPECT_THROW(set_relabel(model, {{"q9", {{"q2", 1}}, 0}}), ArgumentError);
  // affine: an offset is kept
  set_relabel(model, {{"q3", {{"q3", 1}}, std::numbers::pi}});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5), qd = Eigen::VectorXd::Ones(5), qo, qdo;
  apply_relabel(model, q, qd, qo, qdo);
  EXPECT_DOUBLE_EQ(qo[4], std::numbers::pi);
  EXPECT_TRUE(matrix_near(qdo, qd, 0));
}

}  // namespace
}  // namespace eom
