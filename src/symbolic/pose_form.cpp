// Closed forms of frames: link poses and Jacobians, each on the chain from
// the root.
#include "eom/symbolic/derive.hpp"

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/energy.hpp"
#include "eom/algorithm/gravity.hpp"
#include "eom/algorithm/jacobian.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/symbolic/build_model.hpp"
#include "eom/model/data.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <functional>
#include <map>
#include <random>

#include <fmt/format.h>

#include "derive_support.hpp"

namespace eom {

using namespace detail;

Equations derive_poses(const SymbolicModel& sm, const std::vector<FrameRequest>& frames) {
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  compute_forward_kinematics(model, data, q);
  for (const FrameRequest& f : frames) {
    const auto at = std::find(model.link_name.begin(), model.link_name.end(), f.link);
    if (at == model.link_name.end()) {
      throw InputError({"--frame", 0}, "unknown link '" + f.link + "'" + did_you_mean(f.link, model.link_name));
    }
    const auto i = static_cast<std::size_t>(at - model.link_name.begin());
    MatX<Sym> T = MatX<Sym>::Zero(4, 4);
    T.topLeftCorner<3, 3>() = data.link_R_WL[i];
    T.topRightCorner<3, 1>() = f.at_com ? data.link_com_W[i] : data.link_p_WL[i];
    T(3, 3) = 1;
    add_term(eq, f.term(), f.description(), to_ex(T));
  }
  return std::move(eq);
}

namespace {

// The links from the root to each of `links`, as a model of their own with
// the full q and v: a link's pose needs no other branch, and expanding the
// whole tree's kinematics costs what its longest chain does. `index` maps
// the full model's link numbers to the chain's (-1: not in it).
SymModel chain_model(const SymModel& m, const std::vector<int>& links, std::vector<int>& index) {
  std::vector<char> keep(static_cast<std::size_t>(m.nlink), 0);
  for (int l : links)
    for (int i = l; i >= 0; i = m.link_parent[static_cast<std::size_t>(i)]) keep[static_cast<std::size_t>(i)] = 1;
  SymModel c;
  c.name = m.name;
  c.nq = m.nq, c.nv = m.nv, c.nu = 0;
  c.coordinate_name = m.coordinate_name;
  c.velocity_name = m.velocity_name;
  c.gravity = m.gravity;
  c.input_matrix = MatX<Sym>::Zero(m.nv, 0);
  index.assign(static_cast<std::size_t>(m.nlink), -1);
  for (int i = 0; i < m.nlink; ++i) {  // parents come first
    const auto k = static_cast<std::size_t>(i);
    if (!keep[k]) continue;
    index[k] = c.nlink++;
    c.link_name.push_back(m.link_name[k]);
    c.link_parent.push_back(m.link_parent[k] < 0 ? -1 : index[static_cast<std::size_t>(m.link_parent[k])]);
    c.joint_type.push_back(m.joint_type[k]);
    c.joint_name.push_back(m.joint_name[k]);
    c.joint_q_index.push_back(m.joint_q_index[k]);
    c.joint_v_index.push_back(m.joint_v_index[k]);
    c.joint_placement.push_back(m.joint_placement[k]);
    c.joint_axis.push_back(m.joint_axis[k]);
    c.link_mass.push_back(m.link_mass[k]);
    c.link_com.push_back(m.link_com[k]);
    c.link_inertia.push_back(m.link_inertia[k]);
    if (m.link_mass[k] != Sym(0)) c.body_link.push_back(index[k]);
  }
  return c;
}

}  // namespace

Equations derive_jacobian(const SymbolicModel& full, int link, bool at_com, int frame) {
  std::vector<int> index;
  SymbolicModel sm = full;  // symbols, parameters and flags; the model becomes the chain
  {
    const AngleScope scope(*full.angles);
    std::vector<int> links = {link};
    if (frame >= 0) links.push_back(frame);
    sm.model = chain_model(full.model, links, index);
  }
  link = index[static_cast<std::size_t>(link)];
  if (frame >= 0) frame = index[static_cast<std::size_t>(frame)];
  Derivation d(sm);
  auto& [scope, roundoff, model, eq, data, q, qd] = d;
  eq.bodies.clear();
  Mat6X<Sym> J = at_com ? compute_com_jacobian(model, data, q, link) : compute_link_jacobian(model, data, q, link);
  if (frame >= 0) {
    const Mat3<Sym> R = data.link_R_WL[static_cast<std::size_t>(frame)].transpose();
    const Mat3X<Sym> v = R * J.topRows<3>(), w = R * J.bottomRows<3>();
    J.topRows<3>() = v;
    J.bottomRows<3>() = w;
  }
  add_term(eq, "Jv", "linear velocity", to_ex(J.topRows<3>()));
  add_term(eq, "Jw", "angular velocity", to_ex(J.bottomRows<3>()));
  return std::move(eq);
}


}  // namespace eom
