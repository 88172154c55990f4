// Contacts and impacts from the command line: the three acceptance
// commands (the biped's impact with relabelling, the HW2 contact Jacobian as
// a MATLAB function, solo12 landing on four feet), the closed forms run as
// Python against the numeric commands, and bad input, one line and exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/bad_run.hpp"
#include "support/robots.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kFeetBiped = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";
// both feet on the ground: stance foot 1 at the origin at rest, foot 2 coming down
const std::string kStrikeState = "--q \"0.2955 0.9553 3.3416 2.7416 0.1\" --qd \"0.7643 -0.2364 0.7 -0.4 0.1\"";

nlohmann::json parsed_json(const test::CommandResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(ImpactCli, BipedStrikesRelabelsAndLosesEnergy) {
  const test::CommandResult text = test::run_eom("impact " + kFeetBiped + " --contact foot2 --release foot1 " + kStrikeState + " --relabel");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("kinetic energy: 6.1385 J before, 3.4863 J after, 2.6522 J lost (43.2%)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("foot1 at (0.5910, 0.0000) m, velocity (0.0000, 0.0000) m/s"), std::string::npos) << text.out;
  EXPECT_EQ(text.err, "");  // the assumptions hold: no warning

  const nlohmann::json j = parsed_json(test::run_eom("impact " + kFeetBiped + " --contact foot2 --release foot1 " + kStrikeState +
                                                 " --relabel --mu 0.7 --format json"));
  const auto& before = j["kinetic_energy"];
  EXPECT_GT(before["lost"].get<double>(), 0);
  EXPECT_NEAR(before["before"].get<double>() - before["after"].get<double>(), before["lost"].get<double>(), 1e-12);
  // the new stance foot (foot 1 after relabelling) is at rest where foot 2 struck
  const auto& after = j["relabelled"]["contacts"][0];
  EXPECT_EQ(after["name"], "foot1");
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(after["velocity"][k].get<double>(), 0, 1e-12);
    EXPECT_NEAR(after["position"][k].get<double>(), j["contacts"][1]["position"][k].get<double>(), 1e-12);
  }
  // relabelling swaps q1 and q2
  EXPECT_DOUBLE_EQ(j["relabelled"]["q"][2].get<double>(), j["q"][3].get<double>());
  EXPECT_DOUBLE_EQ(j["relabelled"]["qd"][3].get<double>(), j["qd_plus"][2].get<double>());
  // the released foot lifts off; the striking foot's impulse pushes up, inside the cone
  EXPECT_EQ(j["contacts"][0]["role"], "released");
  EXPECT_GT(j["contacts"][0]["normal_velocity_after"].get<double>(), 0);
  EXPECT_GT(j["contacts"][1]["normal_impulse"].get<double>(), 0);
  EXPECT_LT(j["contacts"][1]["tangential_normal_ratio"].get<double>(), 0.7);
  EXPECT_TRUE(j["warnings"].empty());
}

TEST(ImpactCli, WarnsWhenAssumptionsFail) {
  // a tight friction cone, and foot 1 pushed into the ground
  const test::CommandResult r = test::run_eom("impact " + kFeetBiped + " --contact foot2 --release foot1 " +
                                              "--q \"0.2955 0.9553 3.3416 2.7416 0.1\" --qd \"0.7643 -3.2364 0.7 -0.4 0.1\" --mu 0.01");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("eom impact: warning: contact 'foot2': the impulse leaves the friction cone"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eom impact: warning: contact 'foot1': released, but it moves into the ground"), std::string::npos) << r.err;
}

TEST(ImpactCli, Solo12LandsOnFourFeet) {
  if (!std::filesystem::exists(test::robots_dir() + "/solo12.urdf")) GTEST_SKIP() << "no shared robots at " << test::robots_dir();
  const std::string q = "--q \"0 0 0.3 0 0 0 1 0 0.8 -1.6 0 0.8 -1.6 0 -0.8 1.6 0 -0.8 1.6\" --qd \"0.1 0 -1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\"";
  const nlohmann::json j = parsed_json(test::run_eom("impact " + test::robots_dir() + "/solo12.urdf --floating-base " +
                                                 "--contact FL=FL_FOOT,FR=FR_FOOT --contact HL=HL_FOOT --contact HR=HR_FOOT " + q +
                                                 " --mu 1 --format json"));
  ASSERT_EQ(j["contacts"].size(), 4u);
  for (const auto& c : j["contacts"]) {
    EXPECT_EQ(c["role"], "strikes");
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c["velocity_after"][k].get<double>(), 0, 1e-10) << c["name"];
    EXPECT_GT(c["normal_impulse"].get<double>(), 0) << c["name"];
  }
  EXPECT_GT(j["kinetic_energy"]["lost"].get<double>(), 0);
  // the same feet from a contact file
  const std::string file = test::write_temp_file("solo_feet.yaml",
                                                 "contacts:\n  - {name: FL, link: FL_FOOT}\n  - {name: FR, link: FR_FOOT}\n"
                                                 "  - {name: HL, link: HL_FOOT}\n  - {name: HR, link: HR_FOOT}\n");
  const nlohmann::json k = parsed_json(test::run_eom("impact " + test::robots_dir() + "/solo12.urdf --floating-base --contacts " + file +
                                                 " --contact FL,FR,HL,HR " + q + " --mu 1 --format json"));
  EXPECT_EQ(k["qd_plus"], j["qd_plus"]);
}

TEST(ImpactCli, ICubLandsOnOneFootThenTwo) {
  if (!std::filesystem::exists(test::robots_dir() + "/icub.urdf")) GTEST_SKIP() << "no shared robots at " << test::robots_dir();
  std::string q = "0 0 0.6 0 0 0 1", qd = "0 0 -0.5 0 0 0";
  for (int k = 0; k < 29; ++k) {
    q += " 0.1";
    qd += " 0";
  }
  for (const std::string feet : {"l=l_sole", "l=l_sole,r=r_sole"}) {
    const nlohmann::json j = parsed_json(test::run_eom("impact " + test::robots_dir() + "/icub.urdf --floating-base --contact " + feet +
                                                       " --q \"" + q + "\" --qd \"" + qd + "\" --format json"));
    for (const auto& c : j["contacts"]) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c["velocity_after"][k].get<double>(), 0, 1e-10) << feet;
      EXPECT_GT(c["normal_impulse"].get<double>(), 0) << feet;
    }
    EXPECT_GT(j["kinetic_energy"]["lost"].get<double>(), 0) << feet;
  }
}

TEST(DeriveContactCli, MatlabFunctionGivesTheContactJacobian) {
  const test::CommandResult r = test::run_eom("derive " + kFeetBiped + " --contact foot2 --format matlab");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("function [p_foot2, J_foot2, Jdqd_foot2, Delta, Lambda] = three_link_biped_dynamics(q, qd)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("J_foot2 = zeros(2, 5);"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("J_foot2(1,1) = 1;"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Delta = zeros(5, 5);"), std::string::npos) << r.out;
}

TEST(DeriveContactCli, PythonClosedFormsMatchEvalAndImpact) {
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 with numpy not installed";
  const std::string module = test::write_temp_file("biped_contact.py", "");
  ASSERT_EQ(test::run_eom("derive " + kFeetBiped + " --contact foot2 --format python -o " + module).status, 0);
  const std::string out = module + ".out";
  const std::string cmd = "cd $(dirname " + module + ") && /usr/bin/python3 -c 'import json, numpy as np, biped_contact as m; "
                          "q = np.array([0.2955, 0.9553, 3.3416, 2.7416, 0.1]); qd = np.array([0.7643, -0.2364, 0.7, -0.4, 0.1]); "
                          "print(json.dumps({\"J\": m.J_foot2(q, qd, None).tolist(), \"b\": m.Jdqd_foot2(q, qd, None).tolist(), "
                          "\"qd_plus\": (m.Delta(q, qd, None) @ qd).tolist()}))' > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << out;
  std::ifstream in(out);
  const nlohmann::json py = nlohmann::json::parse(in);
  const nlohmann::json eval = parsed_json(test::run_eom("eval " + kFeetBiped + " " + kStrikeState + " --contact foot2 --format json"));
  const nlohmann::json impact = parsed_json(test::run_eom("impact " + kFeetBiped + " --contact foot2 " + kStrikeState + " --format json"));
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(py["J"][r][c].get<double>(), eval["contact_J"][r][c].get<double>(), 1e-12);
    EXPECT_NEAR(py["b"][r].get<double>(), eval["contact_Jdqd"][r].get<double>(), 1e-12);
  }
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(py["qd_plus"][k].get<double>(), impact["qd_plus"][k].get<double>(), 1e-12);
}

TEST(DeriveContactCli, ImpactPartialEqualsTheAnalyticOne) {
  // --only dqd_plus_dq: d(Delta(q) qd-)/dq in closed form = compute_impact_derivatives (eom impact --derivatives)
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 with numpy not installed";
  const std::string compass = std::string(EOM_SOURCE_DIR) + "/examples/compass_biped.yaml";
  const std::string module = test::write_temp_file("compass_impact.py", "");
  const test::CommandResult derived = test::run_eom("derive " + compass + " --contact foot2 --only dqd_plus_dq --format python -o " + module);
  ASSERT_EQ(derived.status, 0) << derived.err;
  const std::string out = module + ".out";
  const std::string cmd = "cd $(dirname " + module + ") && /usr/bin/python3 -c 'import json, numpy as np, compass_impact as m; "
                          "q = np.array([-0.19, 0.98, 0.3, -0.5]); qd = np.array([0.9, 0.3, -1.1, 0.6]); "
                          "print(json.dumps({\"d\": m.dqd_plus_dq(q, qd, None).tolist()}))' > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << out;
  std::ifstream in(out);
  const nlohmann::json py = nlohmann::json::parse(in);
  const nlohmann::json impact = parsed_json(test::run_eom(
      "impact " + compass + " --contact foot2 --q \"-0.19 0.98 0.3 -0.5\" --qd \"0.9 0.3 -1.1 0.6\" --derivatives --format json"));
  double largest = 0;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const double expected = impact["dqd_plus_dq"][r][c].get<double>();
      EXPECT_NEAR(py["d"][r][c].get<double>(), expected, 1e-10) << r << "," << c;
      largest = std::max(largest, std::abs(expected));
    }
  }
  EXPECT_GT(largest, 0.1);  // a state where the partial is not zero
  // without --contact it is refused
  const test::CommandResult alone = test::run_eom("derive " + compass + " --only dqd_plus_dq");
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--only: error: dqd_plus_dq is the impact map's partial: it goes with --contact"), std::string::npos)
      << alone.err;
}

std::string biped_model_with(const std::string& name, const std::string& extra);

TEST(DeriveContactCli, ImpactMapOnlyWhereItExists) {
  // two planar points at one place: J, but no impact map (the rows are dependent)
  const test::CommandResult twice = test::run_eom(
      "derive " + biped_model_with("heel.yaml", "contacts:\n  - {name: foot1, link: leg1, point: [0, l_leg, 0], type: planar_point}\n"
                                                "  - {name: heel, link: leg1, point: [0, l_leg, 0], type: planar_point}\n") +
      " --contact foot1,heel");
  ASSERT_EQ(twice.status, 0) << twice.err;
  EXPECT_NE(twice.out.find("J_heel[1,1] = 1"), std::string::npos) << twice.out;
  EXPECT_EQ(twice.out.find("Delta"), std::string::npos) << twice.out;
  EXPECT_NE(twice.err.find("eom derive: note: the impact map Delta is not printed: the contacts' rows are not independent"),
            std::string::npos) << twice.err;
  // a 3-D point: only the contact's kinematics, and a note
  const test::CommandResult point = test::run_eom("derive " + kFeetBiped + " --contact toe=leg1@0,1,0");
  ASSERT_EQ(point.status, 0) << point.err;
  EXPECT_NE(point.out.find("p_toe[3] = 0") == std::string::npos ? point.out.find("J_toe") : 0, std::string::npos);
  EXPECT_NE(point.err.find("it is printed for planar_point contacts of planar models"), std::string::npos) << point.err;
}

TEST(EvalContactCli, HeldFootDoesNotAccelerate) {
  const nlohmann::json j = parsed_json(test::run_eom("eval " + kFeetBiped + " " + kStrikeState + " --contact foot1 --u \"1 2\" --format json"));
  ASSERT_EQ(j["contact_rows"].size(), 2u);
  for (int r = 0; r < 2; ++r) {
    double a = j["contact_Jdqd"][r].get<double>();
    for (int c = 0; c < 5; ++c) a += j["contact_J"][r][c].get<double>() * j["constrained_qdd"][c].get<double>();
    EXPECT_NEAR(a, 0, 1e-10);
  }
  EXPECT_GT(j["contact_force"][1].get<double>(), 0);  // the ground carries the robot
}

class ContactBadInput : public ::testing::TestWithParam<test::BadRun> {};
TEST_P(ContactBadInput, OneLineExitTwo) { test::expect_clean_failure(GetParam()); }

std::string biped_model_with(const std::string& name, const std::string& extra) {
  std::ifstream in(kFeetBiped);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("\n# the feet"));
  return test::write_temp_file(name, text + "\n" + extra);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ContactBadInput,
    ::testing::Values(
        test::BadRun{"unknown_contact", "impact " + kFeetBiped + " --contact foot3 " + kStrikeState,
                     "--contact: error: no contact 'foot3' in model 'three_link_biped' (did you mean 'foot1'?)"},
        test::BadRun{"unknown_link", "impact " + kFeetBiped + " --contact toe=leg3@0,1,0 " + kStrikeState,
                     "--contact: error: contact 'toe': no link 'leg3' (did you mean 'leg1'?)"},
        test::BadRun{"point_needs_three", "impact " + kFeetBiped + " --contact toe=leg1@0,1 " + kStrikeState,
                     "--contact: error: expected 3 values (x y z), got 2"},
        test::BadRun{"redundant", "impact " + kFeetBiped + " --contact a=leg1@0,1,0x --contact foot2 " + kStrikeState,
                     "--contact: error: value 3 (z)"},
        test::BadRun{"redundant_named", "impact " + biped_model_with("twice.yaml", "contacts:\n  - {name: foot1, link: leg1, point: [0, l_leg, 0], type: planar_point}\n  - {name: heel, link: leg1, point: [0, l_leg, 0], type: planar_point}\n") +
                                            " --contact foot1,heel " + kStrikeState,
                     "contact 'heel' holds 2 of its 2 directions already held by 'foot1'"},
        test::BadRun{"point_in_plane", "impact " + kFeetBiped + " --contact toe=leg1@0,1,0 " + kStrikeState,
                     "in a planar model use type planar_point"},
        test::BadRun{"not_bijection", "info " + biped_model_with("relabel.yaml", "relabel:\n  q1: q2\n  q2: q2\n"),
                     "relabel.yaml:65: error: relabel is not a bijection of the coordinates: the new 'q2'"},
        test::BadRun{"relabel_unknown", "info " + biped_model_with("relabel2.yaml", "relabel:\n  q1: q2\n  q9: q1\n"),
                     "relabel2.yaml:65: error: relabel: 'q9' is no coordinate (did you mean 'q1'?)"},
        test::BadRun{"relabel_not_affine", "info " + biped_model_with("relabel3.yaml", "relabel:\n  q1: q2^2\n"),
                     "relabel3.yaml:64: error: relabel of 'q1' is not affine in the coordinates"},
        test::BadRun{"contact_type", "info " + biped_model_with("type.yaml", "contacts:\n  - {name: f, link: leg1, type: planar}\n"),
                     "type.yaml:64: error: unknown contact type 'planar'; the types are point"},
        test::BadRun{"contact_point_size", "info " + biped_model_with("size.yaml", "contacts:\n  - {name: f, link: leg1, point: [0, 1]}\n"),
                     "size.yaml:64: error: contact 'f' point must be a list of 3 values"},
        test::BadRun{"contact_link", "info " + biped_model_with("link.yaml", "contacts:\n  - {name: f, link: leg9}\n"),
                     "link.yaml:64: error: contact 'f': no link 'leg9' (did you mean 'leg1'?)"},
        test::BadRun{"contact_twice", "info " + biped_model_with("twice2.yaml", "contacts:\n  - {name: f, link: leg1}\n  - {name: f, link: leg2}\n"),
                     "twice2.yaml:65: error: contact 'f' is defined twice"},
        test::BadRun{"no_relabel_map", "impact " + std::string(EOM_SOURCE_DIR) + "/examples/three_link_pinned.yaml --contact foot2 --q \"3.4 0.3 -0.3\" --qd \"1 0 0\" --relabel",
                     "--relabel: error: model 'three_link_biped_pinned' has no relabel map"},
        test::BadRun{"restitution", "impact " + kFeetBiped + " --contact foot2 " + kStrikeState + " --restitution 1.5",
                     "--restitution: error: must be in [0, 1], got 1.5"},
        test::BadRun{"contact_in_two_roles", "impact " + kFeetBiped + " --contact foot2 --release foot2 " + kStrikeState,
                     "contact 'foot2' is in both --contact and --release"},
        test::BadRun{"contacts_file_missing", "impact " + kFeetBiped + " --contacts /nonexistent/feet.yaml --contact foot2 " + kStrikeState,
                     "/nonexistent/feet.yaml"},
        test::BadRun{"contacts_file_directory", "impact " + kFeetBiped + " --contacts /tmp --contact foot2 " + kStrikeState,
                     "/tmp: error: is a directory"},
        test::BadRun{"derive_unknown_contact", "derive " + kFeetBiped + " --contact foot9",
                     "--contact: error: no contact 'foot9' in model 'three_link_biped' (did you mean 'foot1'?)"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
