// Internal: the member definitions of ModelTpl, for explicit instantiation
// (double in src/model, the symbolic scalar in src/symbolic).
#pragma once

#include "eom/core/check.hpp"
#include "eom/core/error.hpp"
#include "eom/model/model.hpp"

namespace eom {

template <typename Scalar>
int ModelTpl<Scalar>::link_index(const std::string& n) const {
  for (int i = 0; i < nlink; ++i) {
    if (link_name[i] == n) return i;
  }
  return -1;
}

template <typename Scalar>
JointRef ModelTpl<Scalar>::joint(const std::string& n) const {
  for (int i = 0; i < nlink; ++i) {
    if (static_cast<std::size_t>(i) < joint_name.size() && joint_name[i] == n) {
      const bool moves = joint_q_index[i] >= 0;
      return {i, joint_q_index[i], moves ? joint_nq(joint_type[i]) : 0, joint_v_index[i], moves ? joint_nv(joint_type[i]) : 0};
    }
  }
  throw ArgumentError("no joint '" + n + "' in model '" + name + "'" + did_you_mean(n, joint_name));
}

template <typename Scalar>
int ModelTpl<Scalar>::coordinate_index(const std::string& n) const {
  for (int k = 0; k < nq; ++k) {
    if (coordinate_name[k] == n) return k;
  }
  return -1;
}

template <typename Scalar>
int ModelTpl<Scalar>::contact_index(const std::string& n) const {
  for (int c = 0; c < ncontact; ++c) {
    if (contact_name[c] == n) return c;
  }
  return -1;
}

template <typename Scalar>
ContactSet ModelTpl<Scalar>::contacts(const std::vector<std::string>& names) const {
  ContactSet set;
  for (const std::string& n : names) {
    const int c = contact_index(n);
    if (c < 0) {
      throw ArgumentError("no contact '" + n + "' in model '" + name + "'" +
                          (ncontact == 0 ? std::string(" (it has no contacts)") : did_you_mean(n, contact_name)));
    }
    set.insert(c);
  }
  return set;
}

template <typename Scalar>
int ModelTpl<Scalar>::frame_index(const std::string& n) const {
  for (std::size_t k = 0; k < frame_name.size(); ++k) {
    if (frame_name[k] == n) return static_cast<int>(k);
  }
  return -1;
}

template <typename Scalar>
int ModelTpl<Scalar>::velocity_index(const std::string& n) const {
  for (int k = 0; k < nv; ++k) {
    if (velocity_name[k] == n) return k;
  }
  return -1;
}

template <typename Scalar>
int ModelTpl<Scalar>::free_joint_count() const {
  int count = 0;
  for (JointType t : joint_type) count += t == JointType::kFree ? 1 : 0;
  return count;
}

template <typename Scalar>
Scalar ModelTpl<Scalar>::total_mass() const {
  Scalar m = Scalar(world_welded_mass);
  for (const Scalar& mi : link_mass) m += mi;
  return m;
}

}  // namespace eom
