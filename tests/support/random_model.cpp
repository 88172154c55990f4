#include "support/random_model.hpp"

#include <algorithm>

#include "eom/algorithm/configuration.hpp"
#include "eom/files/load_model.hpp"
#include "eom/spatial/rotation.hpp"

namespace eom::test {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

GiNaC::ex num(double x) { return GiNaC::numeric(x); }

Expr3 random3(std::mt19937& rng, double lo, double hi) {
  return {num(uniform(rng, lo, hi)), num(uniform(rng, lo, hi)), num(uniform(rng, lo, hi))};
}

}  // namespace

Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = scale * uniform(rng, -1, 1);
  return v;
}

ModelSpec random_model_spec(std::mt19937& rng, int nlink) {
  ModelSpec spec;
  spec.file = "random";
  spec.name = "random_tree";
  spec.gravity = random3(rng, -10, 10);
  for (int i = 0; i < nlink; ++i) {
    LinkSpec link;
    link.name = "link" + std::to_string(i);
    link.parent = i == 0 ? "world" : "link" + std::to_string(std::uniform_int_distribution<int>(-1, i - 1)(rng));
    if (link.parent == "link-1") link.parent = "world";
    const double kind = uniform(rng, 0, 1);
    link.joint_type = kind < 0.6 ? JointType::kRevolute
                      : kind < 0.9 ? JointType::kPrismatic
                                   : JointType::kFixed;
    if (link.joint_type != JointType::kFixed) {
      link.coordinate = "q" + std::to_string(i);
      link.axis = random3(rng, -1, 1);
    }
    link.origin_xyz = random3(rng, -0.5, 0.5);
    link.origin_rpy = random3(rng, -3, 3);
    if (uniform(rng, 0, 1) < 0.85) {
      link.has_mass = true;
      link.mass = num(uniform(rng, 0.1, 5));
      link.com = random3(rng, -0.3, 0.3);
      // a physical inertia: R diag(a, b, c) R^T with principal moments from a box
      const double x = uniform(rng, 0.05, 1), y = uniform(rng, 0.05, 1), z = uniform(rng, 0.05, 1);
      const double m = GiNaC::ex_to<GiNaC::numeric>(link.mass).to_double();
      const Vec3<double> moments(m * (y * y + z * z) / 12, m * (x * x + z * z) / 12,
                                 m * (x * x + y * y) / 12);
      const Mat3<double> R = rpy_rotation(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
      const Mat3<double> I = R * moments.asDiagonal() * R.transpose();
      link.inertia = {num(I(0, 0)), num(I(1, 1)), num(I(2, 2)),
                      num(I(0, 1)), num(I(0, 2)), num(I(1, 2))};
    }
    spec.links.push_back(link);
  }
  // massless links only where something heavier hangs below: D stays definite
  for (int i = nlink - 1; i >= 0; --i) {
    LinkSpec& link = spec.links[i];
    bool has_child = false;
    for (const LinkSpec& other : spec.links) has_child = has_child || other.parent == link.name;
    if (!has_child && !link.has_mass) {
      link.has_mass = true;
      link.mass = num(1.0);
      link.inertia = {num(0.1), num(0.1), num(0.1), num(0), num(0), num(0)};
    }
  }
  // coordinates in a shuffled order, and every second one actuated
  for (const LinkSpec& link : spec.links) {
    if (link.coordinate.empty()) continue;
    spec.coordinates.push_back(link.coordinate);
    spec.coordinate_symbols.emplace(link.coordinate, GiNaC::symbol(link.coordinate));
  }
  std::shuffle(spec.coordinates.begin(), spec.coordinates.end(), rng);
  for (std::size_t k = 0; k < spec.coordinates.size(); k += 2) {
    spec.inputs.push_back({spec.coordinates[k], spec.coordinate_symbols.at(spec.coordinates[k]), {}});
  }
  return spec;
}

Model random_model(std::mt19937& rng, int nlink) { return build_model(random_model_spec(rng, nlink)); }

Model random_floating_model(std::mt19937& rng, int nlink) {
  ModelSpec spec = random_model_spec(rng, nlink);
  // one root, welded to the world, with mass; everything else hangs below it
  LinkSpec& root = spec.links.front();
  root.coordinate.clear();
  root.joint_type = JointType::kFixed;
  root.has_mass = true;
  root.mass = num(uniform(rng, 1, 5));
  root.com = random3(rng, -0.2, 0.2);
  root.inertia = {num(0.3), num(0.2), num(0.25), num(0.01), num(-0.02), num(0.03)};
  for (std::size_t i = 1; i < spec.links.size(); ++i) {
    if (spec.links[i].parent == "world") spec.links[i].parent = root.name;
  }
  const auto end = std::remove(spec.coordinates.begin(), spec.coordinates.end(), "q0");
  spec.coordinates.erase(end, spec.coordinates.end());
  spec.inputs.erase(std::remove_if(spec.inputs.begin(), spec.inputs.end(), [](const InputSpec& in) { return in.name == "q0"; }),
                    spec.inputs.end());
  add_floating_base(spec);
  return build_model(spec);
}

Eigen::VectorXd random_configuration(std::mt19937& rng, const Model& model, double scale) {
  Eigen::VectorXd q = random_vector(rng, model.nq, scale);
  normalize_configuration(model, q);
  return q;
}

}  // namespace eom::test
