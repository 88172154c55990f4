// Random kinematic trees and states, for identity tests (Pinocchio's habit).
#pragma once

#include <random>

#include "eom/symbolic/model_spec.hpp"
#include "eom/model/model.hpp"

namespace eom::test {

/// A random tree of `nlink` links: revolute, prismatic and (some) fixed
/// joints about random axes, random placements, random physical inertias,
/// massless links only above massive ones (so D is definite), coordinates in a shuffled order, random gravity.
/// The spec goes through build_model like a file would.
ModelSpec random_model_spec(std::mt19937& rng, int nlink);
Model random_model(std::mt19937& rng, int nlink);

/// A random tree whose root link floats: a free-flyer joint (nq = nv + 1).
Model random_floating_model(std::mt19937& rng, int nlink);

/// A random q (one-dof coordinates in [-scale, scale], unit quaternions).
Eigen::VectorXd random_configuration(std::mt19937& rng, const Model& model, double scale = 3.0);

/// Uniform random vector in [-1, 1]^n (scaled).
Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale = 1.0);

}  // namespace eom::test
