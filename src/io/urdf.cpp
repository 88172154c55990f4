// URDF -> ModelDescription. urdfdom parses; this file maps its model onto eom's and
// turns urdfdom's console messages into one located error line.
#include "eom/io/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cstring>
#include <cmath>
#include <set>
#include <sstream>

#include "eom/io/text_file.hpp"
#include "eom/spatial/rotation.hpp"
#include "urdf_document.hpp"

namespace eom {
namespace {

// Collects urdfdom's messages instead of letting them reach stderr.
class Capture : public console_bridge::OutputHandler {
 public:
  Capture() { console_bridge::useOutputHandler(this); }
  ~Capture() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

// The line of the link or joint that urdfdom's message names ("link [x]",
// "joint 'x'"), or 0.
int line_named_in(const std::string& message, const UrdfLines& lines) {
  for (const auto& [kind, table] : {std::pair{"link", &lines.link}, std::pair{"joint", &lines.joint}}) {
    for (std::size_t at = message.find(kind); at != std::string::npos; at = message.find(kind, at + 1)) {
      std::size_t open = at + std::strlen(kind);
      while (open < message.size() && message[open] == ' ') ++open;
      if (open >= message.size() || (message[open] != '[' && message[open] != '\'' && message[open] != '"')) continue;
      const char close = message[open] == '[' ? ']' : message[open];
      const std::size_t end = message.find(close, open + 1);
      if (end == std::string::npos) continue;
      const auto it = table->find(message.substr(open + 1, end - open - 1));
      if (it != table->end()) return it->second;
    }
  }
  return 0;
}

Mat3<double> rotation(const urdf::Rotation& r) {
  double x, y, z, w;
  r.getQuaternion(x, y, z, w);
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

}  // namespace

ModelDescription read_urdf(const std::string& path, std::vector<std::string>* warnings) {
  return read_urdf_string(read_text_file(path, "URDF file"), path, warnings);
}

ModelDescription read_urdf_string(const std::string& text, const std::string& path, std::vector<std::string>* warnings) {
  const auto warn = [&](int line, const std::string& message) {
    if (warnings) warnings->push_back(SourceLocation{path, line}.str() + ": warning: " + message);
  };

  check_text(text, path);
  const UrdfLines lines = check_urdf_document(text, path);
  const auto line_of = [&](const char* kind, const std::string& name) {
    const auto& table = std::string(kind) == "link" ? lines.link : lines.joint;
    const auto it = table.find(name);
    return it != table.end() ? it->second : 0;
  };
  urdf::ModelInterfaceSharedPtr urdf;
  {
    Capture capture;
    urdf = urdf::parseURDF(text);
    if (!urdf) {
      std::string message = capture.first_error.empty() ? "malformed URDF" : capture.first_error;
      message = message.substr(0, message.find('\n'));
      // point at the element the message names, when it names one
      const int line = line_named_in(message, lines);
      // the first sentence says what is wrong
      const auto stop = message.find(".  ");
      if (stop != std::string::npos) message = message.substr(0, stop + 1);
      throw InputError({path, line}, "malformed URDF: " + message);
    }
  }

  ModelDescription spec;
  spec.file = path;
  spec.name = urdf->getName();
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  const bool world_root = root->name == "world";
  // links in tree order from the root; the root hangs from the world by a fixed joint
  std::vector<urdf::LinkConstSharedPtr> stack = {root};
  std::set<std::string> visited;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (!visited.insert(link->name).second) {
      throw InputError({path, line_of("link", link->name)},
                       "link '" + link->name + "' is reached twice from the root: the joints form a closed loop, which a tree cannot hold");
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
    if (link == root && world_root) {
      if (link->inertial && link->inertial->mass > 0) warn(line_of("link", link->name), "the root link 'world' has a mass; it is ignored (it stands for the world)");
      continue;
    }
    LinkDescription l;
    l.name = link->name;
    l.where = {path, line_of("link", link->name)};
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      l.parent = "world";
      l.joint_type = JointType::kFixed;
      l.joint_where = l.where;
    } else {
      l.parent = joint->parent_link_name == "world" && world_root ? "world" : joint->parent_link_name;
      l.joint_where = {path, line_of("joint", joint->name)};
      l.parent_where = l.joint_where;
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: l.joint_type = JointType::kRevolute; break;
        case urdf::Joint::PRISMATIC: l.joint_type = JointType::kPrismatic; break;
        case urdf::Joint::FIXED: l.joint_type = JointType::kFixed; break;
        case urdf::Joint::FLOATING: l.joint_type = JointType::kFree; break;
        default:
          throw InputError(l.joint_where, "joint '" + joint->name + "' is " +
                                              (joint->type == urdf::Joint::PLANAR ? "planar" : "of unknown type") +
                                              "; eom supports revolute, continuous, prismatic, fixed and floating joints");
      }
      l.joint_name = joint->name;
      if (l.joint_type != JointType::kFixed) l.coordinate = joint->name;
      if (l.joint_type == JointType::kRevolute || l.joint_type == JointType::kPrismatic) {
        l.axis = {joint->axis.x, joint->axis.y, joint->axis.z};
      }
      if (const auto rpy = lines.joint_rpy.find(joint->name); rpy != lines.joint_rpy.end()) {
        l.rpy_words = rpy->second.words;
        l.rpy_where = {path, rpy->second.line};
      }
      const urdf::Pose& X = joint->parent_to_joint_origin_transform;
      l.placement = {rotation(X.rotation), Vec3<double>(X.position.x, X.position.y, X.position.z)};
      if (joint->limits) {
        // continuous joints carry <limit> for effort and velocity only
        if (joint->type != urdf::Joint::CONTINUOUS && joint->limits->lower < joint->limits->upper) {
          l.lower = joint->limits->lower;
          l.upper = joint->limits->upper;
        }
        if (joint->limits->velocity > 0) l.velocity_limit = joint->limits->velocity;
        if (joint->limits->effort > 0) l.effort_limit = joint->limits->effort;
      }
      if (joint->mimic) warn(l.joint_where.line, "joint '" + joint->name + "' mimics '" + joint->mimic->joint_name + "'; eom ignores <mimic> and keeps it an independent coordinate");
    }
    if (link->inertial && link->inertial->mass != 0) {
      const urdf::Inertial& I = *link->inertial;
      l.has_mass = true;
      l.mass = I.mass;
      l.mass_where = l.where;
      l.inertia_where = l.where;
      l.com = {I.origin.position.x, I.origin.position.y, I.origin.position.z};
      // the tensor is given in the inertial frame: rotate it into the link frame
      Mat3<double> tensor;
      tensor << I.ixx, I.ixy, I.ixz, I.ixy, I.iyy, I.iyz, I.ixz, I.iyz, I.izz;
      const Mat3<double> R = rotation(I.origin.rotation);
      l.inertia = R * tensor * R.transpose();
      l.inertia_as_written = tensor;
      if (const auto rpy = lines.inertial_rpy.find(link->name); rpy != lines.inertial_rpy.end()) {
        l.inertial_rpy_words = rpy->second.words;
        l.inertial_rpy_where = {path, rpy->second.line};
      }
    }
    spec.links.push_back(l);
  }
  // every movable joint is actuated, in tree order
  for (const LinkDescription& l : spec.links) {
    if (l.coordinate.empty() || l.joint_type == JointType::kFree) continue;
    spec.inputs.push_back({l.coordinate, {{l.coordinate, 1.0}}, l.joint_where});
  }
  spec.degenerate_inertia_is_warning = true;
  return spec;
}

}  // namespace eom
