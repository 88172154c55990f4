#include "eom/algorithm/frames.hpp"

#include <string>

#include "eom/core/check.hpp"
#include "eom/algorithm/jacobian.hpp"

namespace eom {
namespace {

void check_frame(const char* function, const Model& model, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frame_name.size())) {
    throw ArgumentError(std::string(function) + ": frame index " + std::to_string(frame) +
                        " is out of range, the model has " + std::to_string(model.frame_name.size()) + " frames");
  }
}

}  // namespace

Transform<double> frame_pose(const Model& model, const Data& data, int frame) {
  check_frame("frame_pose", model, frame);
  const int link = model.frame_link[frame];
  const Transform<double>& X = model.frame_placement[frame];
  if (link < 0) return X;
  return Transform<double>{data.link_R_WL[link], data.link_p_WL[link]} * X;
}

const Mat6X<double>& compute_frame_jacobian(const Model& model, Data& data, const VecRef<double>& q, int frame) {
  check_frame("compute_frame_jacobian", model, frame);
  const int link = model.frame_link[frame];
  if (link < 0) {
    compute_forward_kinematics(model, data, q);
    data.J.setZero();
    return data.J;
  }
  return compute_point_jacobian(model, data, q, link, model.frame_placement[frame].p);
}

}  // namespace eom
