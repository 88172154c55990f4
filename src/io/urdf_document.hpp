// Internal: a first pass over a URDF with TinyXML (the XML reader behind
// urdfdom), before urdfdom maps it. urdfdom reports no lines and accepts some
// inputs that would silently change the model; this pass gives every error a
// line and refuses those inputs. Linear in the size of the file.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace eom {

/// An <origin>'s rpy as the file writes it: each angle's text (for its
/// precision: snapping to right angles) and the element's line.
struct UrdfRpy {
  std::vector<std::string> words;
  int line = 0;
};

/// Lines of the file's links and joints, by name, and the rpy of joint
/// origins and of inertial origins.
struct UrdfLines {
  std::map<std::string, int> link;
  std::map<std::string, int> joint;
  std::map<std::string, UrdfRpy> joint_rpy;     // by joint name
  std::map<std::string, UrdfRpy> inertial_rpy;  // by link name
  int robot = 0;
};

/// Checks the XML (nesting depth, syntax) and what urdfdom would read
/// without a word: numeric attributes that are not finite numbers, <mass>
/// without a value, a joint whose parent is its child, inverted limits, an
/// element given twice where URDF allows one. Throws InputError at the line.
/// Returns the lines of links and joints.
UrdfLines check_urdf_document(const std::string& text, const std::string& path);

}  // namespace eom
