// A motion as a self-contained HTML page (no network): the robot drawn from
// its link frames, centres of mass and contact points on a canvas, over time,
// with play/pause, a time slider and the ground. Opens in any browser.
#pragma once

#include <string>
#include <vector>

#include "eom/model/model.hpp"

namespace eom {

struct AnimationScene {
  std::string title;
  /// The ground plane, drawn as a line (a normal of zero: no ground).
  Vec3<double> ground_point = Vec3<double>::Zero(), ground_normal = Vec3<double>::Zero();
  std::vector<double> events;  // impact times, marked on the slider
  /// Per frame (empty: none), the contact forces on the robot as stacked
  /// contact rows (HybridTrajectory::contact_force): drawn as arrows at the
  /// points, the largest a third of the robot's height long.
  std::vector<Eigen::VectorXd> contact_force;
};

/// The page for configurations q[k] at times t[k]. The view is the plane of
/// the model's up direction (against gravity) and world x (or y when gravity
/// lies along x): planar walkers appear as they are drawn on paper.
std::string html_animation(const Model& model, const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                           const AnimationScene& scene);

}  // namespace eom
