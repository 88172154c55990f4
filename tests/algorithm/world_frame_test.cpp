// After every public algorithm, every field whose name says world frame (_W,
// _WL) holds the world frame's values: what compute_forward_kinematics and
// compute_velocities give at the same state, or, where the algorithm does not
// compute it, what was there before. Root-relative scratch lives in fields
// named for it (link_R_RL ...). Random floating and fixed trees.
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eom/eom.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

struct Algorithm {
  std::string name;
  std::function<void(const Model&, Data&, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)> run;
};

std::vector<Algorithm> public_algorithms() {
  const ContactSet both{0};  // one point: its 3 rows fit every tree here
  return {
      {"compute_forward_kinematics", [](auto& m, auto& d, auto& q, auto&) { compute_forward_kinematics(m, d, q); }},
      {"compute_velocities", [](auto& m, auto& d, auto& q, auto& qd) { compute_velocities(m, d, q, qd); }},
      {"compute_mass_matrix", [](auto& m, auto& d, auto& q, auto&) { compute_mass_matrix(m, d, q); }},
      {"compute_gravity", [](auto& m, auto& d, auto& q, auto&) { compute_gravity(m, d, q); }},
      {"compute_coriolis_matrix", [](auto& m, auto& d, auto& q, auto& qd) { compute_coriolis_matrix(m, d, q, qd); }},
      {"compute_coriolis_vector", [](auto& m, auto& d, auto& q, auto& qd) { compute_coriolis_vector(m, d, q, qd); }},
      {"compute_inverse_dynamics",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_inverse_dynamics(m, d, q, qd, Eigen::VectorXd(qd * 0.5)); }},
      {"compute_forward_dynamics_tau",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_forward_dynamics_tau(m, d, q, qd, Eigen::VectorXd(qd)); }},
      {"compute_forward_dynamics",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_forward_dynamics(m, d, q, qd, Eigen::VectorXd::Zero(m.nu)); }},
      {"compute_kinetic_energy", [](auto& m, auto& d, auto& q, auto& qd) { compute_kinetic_energy(m, d, q, qd); }},
      {"compute_potential_energy", [](auto& m, auto& d, auto& q, auto&) { compute_potential_energy(m, d, q); }},
      {"compute_point_jacobian",
       [](auto& m, auto& d, auto& q, auto&) { compute_point_jacobian(m, d, q, m.nlink - 1, Vec3<double>(0.1, 0.2, 0.3)); }},
      {"compute_com_jacobian", [](auto& m, auto& d, auto& q, auto&) { compute_com_jacobian(m, d, q, m.nlink - 1); }},
      {"compute_link_jacobian", [](auto& m, auto& d, auto& q, auto&) { compute_link_jacobian(m, d, q, m.nlink - 1); }},
      {"compute_frame_jacobian",
       [](auto& m, auto& d, auto& q, auto&) {
         if (!m.frame_name.empty()) compute_frame_jacobian(m, d, q, static_cast<int>(m.frame_name.size()) - 1);
       }},
      {"compute_regressor",
       [](auto& m, auto& d, auto& q, auto& qd) {
         Eigen::MatrixXd Y;
         compute_regressor(m, d, q, qd, Eigen::VectorXd(qd * 0.3), Y);
       }},
      {"compute_inverse_dynamics_derivatives",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_inverse_dynamics_derivatives(m, d, q, qd, Eigen::VectorXd(qd)); }},
      {"compute_forward_dynamics_derivatives",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_forward_dynamics_derivatives(m, d, q, qd, Eigen::VectorXd(qd)); }},
      {"compute_gravity_derivatives", [](auto& m, auto& d, auto& q, auto&) { compute_gravity_derivatives(m, d, q); }},
      {"compute_coriolis_vector_derivatives",
       [](auto& m, auto& d, auto& q, auto& qd) { compute_coriolis_vector_derivatives(m, d, q, qd); }},
      {"compute_contact_kinematics", [](auto& m, auto& d, auto& q, auto& qd) { compute_contact_kinematics(m, d, q, qd); }},
      {"compute_constrained_dynamics_tau",
       [both](auto& m, auto& d, auto& q, auto& qd) {
         compute_constrained_dynamics_tau(m, d, q, qd, Eigen::VectorXd(qd), both);
       }},
      {"compute_constrained_dynamics",
       [both](auto& m, auto& d, auto& q, auto& qd) {
         compute_constrained_dynamics(m, d, q, qd, Eigen::VectorXd::Zero(m.nu), both);
       }},
      {"compute_constrained_input_response",
       [both](auto& m, auto& d, auto& q, auto& qd) {
         compute_constrained_dynamics(m, d, q, qd, Eigen::VectorXd::Zero(m.nu), both);
         compute_constrained_input_response(m, d, both);
       }},
      {"compute_constrained_dynamics_derivatives",
       [both](auto& m, auto& d, auto& q, auto& qd) {
         compute_constrained_dynamics_derivatives(m, d, q, qd, Eigen::VectorXd(qd), both);
       }},
      {"compute_impact", [both](auto& m, auto& d, auto& q, auto& qd) { compute_impact(m, d, q, qd, both); }},
      {"compute_reset", [both](auto& m, auto& d, auto& q, auto& qd) { compute_reset(m, d, q, qd, both); }},
      {"compute_impact_derivatives",
       [both](auto& m, auto& d, auto& q, auto& qd) { compute_impact_derivatives(m, d, q, qd, both); }},
  };
}

// Each world-frame field after the algorithm: equal to the reference at the
// state (computed) or to what it held before (not computed); never anything else
// (velocities: at the state's q with the velocity the algorithm works at, qd or,
// for gravity's and the impact's partials, 0)
template <typename Get>
void expect_world(const std::string& what, const Data& after, const Data& reference, const Data& before, Get get,
                  int count, const Data* at_rest = nullptr) {
  for (int i = 0; i < count; ++i) {
    const auto a = get(after, i), r = get(reference, i), b = get(before, i);
    const double scale = 1.0 + r.norm();
    const bool computed = (a - r).norm() <= 1e-9 * scale || (at_rest && (a - get(*at_rest, i)).norm() <= 1e-9 * scale);
    const bool kept = (a - b).norm() == 0.0;
    EXPECT_TRUE(computed || kept) << what << "[" << i << "] is neither the world frame's at the state nor what it "
                                  << "was:\n" << a << "\nworld:\n" << r;
  }
}

Eigen::Matrix<double, 10, 1> inertia_vector(const BodyInertia<double>& I) {
  Eigen::Matrix<double, 10, 1> v;
  v << I.mass, I.first_moment, I.rotational(0, 0), I.rotational(1, 1), I.rotational(2, 2), I.rotational(0, 1),
      I.rotational(0, 2), I.rotational(1, 2);
  return v;
}

int models_with_frames = 0;

void check_model(const Model& model, std::mt19937& rng) {
  models_with_frames += !model.frame_name.empty();
  const Eigen::VectorXd q = test::random_configuration(rng, model);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd q_other = test::random_configuration(rng, model);
  const Eigen::VectorXd qd_other = test::random_vector(rng, model.nv);

  Data reference(model), at_rest(model);
  compute_velocities(model, reference, q, qd);
  compute_velocities(model, at_rest, q, Eigen::VectorXd::Zero(model.nv));
  // the composite inertias in the world, summed from the world's link inertias
  for (int i = model.nlink - 1; i >= 0; --i) reference.composite_I_W[i] = reference.link_I_W[i];
  for (int i = model.nlink - 1; i >= 0; --i) {
    if (model.link_parent[i] >= 0) reference.composite_I_W[model.link_parent[i]] += reference.composite_I_W[i];
  }

  for (const Algorithm& algorithm : public_algorithms()) {
    SCOPED_TRACE(algorithm.name);
    Data data(model);
    compute_velocities(model, data, q_other, qd_other);  // every world field at another state first
    const Data before = data;
    algorithm.run(model, data, q, qd);
    const auto R = [](const Data& d, int i) { return Eigen::VectorXd(d.link_R_WL[i].reshaped()); };
    const auto p = [](const Data& d, int i) { return Eigen::VectorXd(d.link_p_WL[i]); };
    const auto com = [](const Data& d, int i) { return Eigen::VectorXd(d.link_com_W[i]); };
    const auto I = [](const Data& d, int i) { return Eigen::VectorXd(inertia_vector(d.link_I_W[i])); };
    const auto Ic = [](const Data& d, int i) { return Eigen::VectorXd(inertia_vector(d.composite_I_W[i])); };
    const auto v = [](const Data& d, int i) { return Eigen::VectorXd(d.link_v_W[i]); };
    const auto S = [](const Data& d, int k) { return Eigen::VectorXd(d.joint_S_W.col(k)); };
    const auto dS = [](const Data& d, int k) { return Eigen::VectorXd(d.joint_dS_W.col(k)); };
    expect_world("link_R_WL", data, reference, before, R, model.nlink);
    expect_world("link_p_WL", data, reference, before, p, model.nlink);
    expect_world("link_com_W", data, reference, before, com, model.nlink);
    expect_world("link_I_W", data, reference, before, I, model.nlink);
    expect_world("composite_I_W", data, reference, before, Ic, model.nlink);
    expect_world("link_v_W", data, reference, before, v, model.nlink, &at_rest);
    expect_world("joint_S_W", data, reference, before, S, model.nv);
    expect_world("joint_dS_W", data, reference, before, dS, model.nv, &at_rest);
  }
}

// fixed links lumped (so that the model has frames), then a point contact on
// the last link, so that the contact algorithms run
Model with_contacts(const Model& tree, std::mt19937& rng) {
  Model model = lump_fixed_links(tree);
  add_contact(model, "c0", model.link_name[model.nlink - 1], test::random_vector(rng, 3, 0.3), ContactType::kPoint);
  return model;
}

// whether the contact's three rows are independent (a random tree may hold
// its last link's point in some direction already)
bool contact_has_full_rank(const Model& model) {
  Data data(model);
  compute_contact_kinematics(model, data, neutral_configuration(model), Eigen::VectorXd::Zero(model.nv));
  return Eigen::FullPivLU<Eigen::MatrixXd>(data.contact_J).rank() == 3;
}

TEST(WorldFrame, EveryAlgorithmLeavesWorldFieldsInTheWorldOnFixedTrees) {
  std::mt19937 rng(2701);
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 6; ++trial) {
    const Model model = with_contacts(test::random_model(rng, 6 + trial % 6), rng);
    if (!contact_has_full_rank(model)) continue;
    check_model(model, rng);
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

TEST(WorldFrame, EveryAlgorithmLeavesWorldFieldsInTheWorldOnFloatingTrees) {
  std::mt19937 rng(2702);
  for (int trial = 0; trial < 6; ++trial) {
    check_model(with_contacts(test::random_floating_model(rng, 3 + trial), rng), rng);
  }
  EXPECT_GT(models_with_frames, 2);  // compute_frame_jacobian ran
}

// the acceptance line: after the mass matrix alone, the link poses are forward kinematics'
TEST(WorldFrame, LinkPosesAfterTheMassMatrixAreForwardKinematics) {
  std::mt19937 rng(2703);
  const Model model = test::random_floating_model(rng, 8);
  const Eigen::VectorXd q = test::random_configuration(rng, model);
  Data fk(model), crba(model);
  compute_forward_kinematics(model, fk, q);
  compute_mass_matrix(model, crba, q);
  for (int i = 0; i < model.nlink; ++i) {
    EXPECT_LT((crba.link_R_WL[i] - fk.link_R_WL[i]).norm(), 1e-14) << model.link_name[i];
    EXPECT_LT((crba.link_p_WL[i] - fk.link_p_WL[i]).norm(), 1e-14) << model.link_name[i];
  }
}

}  // namespace
}  // namespace eom
