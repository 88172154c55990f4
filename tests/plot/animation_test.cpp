// The animation page: self-contained (no network), its frames are eom's
// kinematics, and headless Chromium opens it, draws the robot (pixels on the
// canvas) and advances frames. Skips, saying so, where Chromium is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "eom/files/hybrid_file.hpp"
#include "eom/plot/animation.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

std::string walk_page(double t_final) {
  HybridFile h = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml");
  h.options.t_final = t_final;
  const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  AnimationScene scene;
  scene.title = "three-link walk </script> & test";
  scene.ground_point = h.system.ground.point;
  scene.ground_normal = h.system.ground.normal;
  return html_animation(h.system.model, traj.t, traj.q, scene);
}

TEST(Animation, PageIsSelfContained) {
  const std::string page = walk_page(1.0);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_NE(page.find("<canvas"), std::string::npos);
  // the title cannot close the data's script early
  EXPECT_EQ(page.find("walk </script>"), std::string::npos);
  EXPECT_NE(page.find("id=\"play\""), std::string::npos);
  EXPECT_NE(page.find("id=\"slider\""), std::string::npos);
}

struct Status {
  int frame = -1, frames_drawn = 0, pixels = 0;
};

Status status_of(const std::string& dom) {
  Status s;
  std::smatch m;
  if (std::regex_search(dom, m, std::regex("frame (\\d+) of \\d+, frames drawn (\\d+), pixels drawn (\\d+)"))) {
    s.frame = std::stoi(m[1]);
    s.frames_drawn = std::stoi(m[2]);
    s.pixels = std::stoi(m[3]);
  }
  return s;
}

TEST(Animation, ChromiumDrawsTheRobotAndAdvancesFrames) {
  const char* chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium)) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const std::string page = test::write_temp_file("walk.html", walk_page(2.0));
  const std::string flags = " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --user-data-dir=" +
                            std::filesystem::path(page).parent_path().string() + "/chromium-profile";
  // playing: after 2 s of the page's (virtual) time the frame has moved on.
  // Chromium spends part of the budget loading the page, more on a loaded
  // machine (CI seen at frame 3): a longer budget is tried before failing.
  test::CommandResult played;
  Status a;
  for (const int budget : {2000, 6000, 15000}) {
    played = test::run_shell(std::string(chromium) + flags + " --virtual-time-budget=" + std::to_string(budget) +
                             " --dump-dom file://" + page);
    ASSERT_EQ(played.status, 0) << played.err;
    a = status_of(played.out);
    if (a.frame > 10) break;
  }
  ASSERT_GE(a.frame, 0) << played.out.substr(0, 2000);
  EXPECT_GT(a.frames_drawn, 2);
  EXPECT_GT(a.frame, 10);
  // the robot is drawn: legs, torso, ground are thousands of pixels on the white canvas
  EXPECT_GT(a.pixels, 2000);
  // paused at t = 1.5 s through the address: that frame, drawn once
  const test::CommandResult paused =
      test::run_shell(std::string(chromium) + flags + " --virtual-time-budget=500 --dump-dom 'file://" + page + "#t=1.5'");
  const Status b = status_of(paused.out);
  EXPECT_EQ(b.frames_drawn, 1);
  EXPECT_NEAR(b.frame, 150, 3);  // samples every 0.01 s, plus the impacts' double samples
  EXPECT_GT(b.pixels, 2000);
  // and a screenshot to look at
  const std::string shot = std::filesystem::path(page).parent_path().string() + "/walk.png";
  const test::CommandResult s = test::run_shell(std::string(chromium) + flags + " --window-size=960,640 --screenshot=" + shot + " 'file://" + page + "#t=1.5'");
  EXPECT_EQ(s.status, 0) << s.err;
  ASSERT_TRUE(std::filesystem::exists(shot));
  EXPECT_GT(std::filesystem::file_size(shot), 10000u);
}

}  // namespace
}  // namespace eom
