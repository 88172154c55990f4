// The real robots of ../shared/robots (third-party files, read in place).
#pragma once

#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

namespace eom::test {

/// The folder of the shared URDFs: $EOM_ROBOTS_DIR, else the build's setting.
inline std::string robots_dir() {
  const char* env = std::getenv("EOM_ROBOTS_DIR");
  return env ? env : EOM_ROBOTS_DIR;
}

struct Robot {
  const char* file;
  int movable;  // movable joints, from ../shared/robots/README.md
  double mass;  // kg, from the same table
};

/// gtest prints a parameter by its file name.
inline void PrintTo(const Robot& r, std::ostream* os) { *os << r.file; }

/// Every robot of the README's table.
inline const std::vector<Robot>& shared_robots() {
  static const std::vector<Robot> robots = {
      {"double_pendulum.urdf", 2, 0.701}, {"ur5.urdf", 6, 20.99},     {"z1.urdf", 7, 5.22},
      {"panda.urdf", 9, 17.45},           {"solo12.urdf", 12, 2.50},  {"anymal_b.urdf", 12, 30.48},
      {"hyq.urdf", 12, 86.77},            {"icub.urdf", 29, 28.35}};
  return robots;
}

/// "panda.urdf" -> "panda", for test names.
inline std::string robot_name(const Robot& r) {
  const std::string n = r.file;
  return n.substr(0, n.find('.'));
}

}  // namespace eom::test
