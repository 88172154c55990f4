#include "eom/model/lump_fixed_links.hpp"

#include "eom/core/check.hpp"
#include "eom/spatial/body_inertia.hpp"

namespace eom {

Model lump_fixed_links(const Model& model) {
  Model out;
  out.name = model.name;
  out.world_welded_mass = model.world_welded_mass;
  out.nq = model.nq;
  out.nv = model.nv;
  out.nu = model.nu;
  out.gravity = model.gravity;
  out.coordinate_name = model.coordinate_name;
  out.velocity_name = model.velocity_name;
  out.input_name = model.input_name;
  out.input_matrix = model.input_matrix;
  out.position_lower = model.position_lower;
  out.position_upper = model.position_upper;
  out.velocity_limit = model.velocity_limit;
  out.effort_limit = model.effort_limit;

  // owner[i]: the kept link that original link i rides on (-1: the world),
  // X_owner[i]: link i's frame in the owner's frame
  std::vector<int> owner(model.nlink, -1);
  std::vector<Transform<double>> X_owner(model.nlink);
  std::vector<BodyInertia<double>> inertia;  // of each kept link, about its origin, in its frame
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    const int parent_owner = parent >= 0 ? owner[parent] : -1;
    const Transform<double> X_parent = parent >= 0 ? X_owner[parent] : Transform<double>{};
    const Transform<double> placement = X_parent * model.joint_placement[i];
    if (model.joint_type[i] == JointType::kFixed) {
      owner[i] = parent_owner;
      X_owner[i] = placement;
    } else {
      owner[i] = out.nlink++;
      X_owner[i] = Transform<double>{};
      out.link_name.push_back(model.link_name[i]);
      out.link_parent.push_back(parent_owner);
      out.joint_type.push_back(model.joint_type[i]);
      if (static_cast<std::size_t>(i) < model.joint_name.size()) out.joint_name.push_back(model.joint_name[i]);
      out.joint_q_index.push_back(model.joint_q_index[i]);
      out.joint_v_index.push_back(model.joint_v_index[i]);
      out.joint_placement.push_back(placement);
      out.joint_axis.push_back(model.joint_axis[i]);
      inertia.emplace_back();
    }
    // the link's mass joins its owner's, moved into the owner's frame; the world's is only weighed
    if (owner[i] < 0) out.world_welded_mass += model.link_mass[i];
    if (owner[i] >= 0 && model.link_mass[i] > 0) {
      const Transform<double>& X = X_owner[i];
      inertia[owner[i]] += BodyInertia<double>::from_com(model.link_mass[i], X.act(model.link_com[i]),
                                                         X.R * model.link_inertia[i] * X.R.transpose());
    }
    out.frame_name.push_back(model.link_name[i]);
    out.frame_link.push_back(owner[i]);
    out.frame_placement.push_back(X_owner[i]);
  }
  // back to mass, centre of mass and inertia about it
  for (int j = 0; j < out.nlink; ++j) {
    const BodyInertia<double>& I = inertia[j];
    const Vec3<double> c = I.mass > 0 ? Vec3<double>(I.first_moment / I.mass) : Vec3<double>::Zero();
    out.link_mass.push_back(I.mass);
    out.link_com.push_back(c);
    out.link_inertia.push_back(I.rotational - I.mass * (c.squaredNorm() * Mat3<double>::Identity() - c * c.transpose()));
  }
  // contacts ride on their link's owner; the relabel map is about coordinates
  for (int c = 0; c < model.ncontact; ++c) {
    const int link = model.contact_link[c];
    if (owner[link] < 0) {
      throw ArgumentError("contact '" + model.contact_name[c] + "' is on link '" + model.link_name[link] +
                          "', which is welded to the world, so it never moves");
    }
    out.contact_name.push_back(model.contact_name[c]);
    out.contact_link.push_back(owner[link]);
    out.contact_point.push_back(X_owner[link].act(model.contact_point[c]));
    out.contact_type.push_back(model.contact_type[c]);
    out.contact_row.push_back(model.contact_row[c]);
  }
  out.ncontact = model.ncontact;
  out.ncontact_row = model.ncontact_row;
  out.relabel = model.relabel;
  // bodies in the original's order (the columns of P stay where they were)
  std::vector<bool> listed(out.nlink, false);
  for (const int b : model.body_link) {
    const int j = owner[b];
    if (j >= 0 && !listed[j] && out.link_mass[j] > 0) {
      listed[j] = true;
      out.body_link.push_back(j);
    }
  }
  return out;
}

}  // namespace eom
