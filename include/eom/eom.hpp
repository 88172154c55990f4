// Umbrella header: the numeric library, eom::dynamics (model, algorithms,
// URDF reading). C++17, no computer algebra. Model files with expressions
// (YAML) and closed forms are in eom::eom: eom/symbolic/build_model.hpp, eom/symbolic/.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/configuration.hpp"
#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/energy.hpp"
#include "eom/algorithm/forward_dynamics.hpp"
#include "eom/algorithm/frames.hpp"
#include "eom/algorithm/gravity.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/algorithm/jacobian.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/algorithm/rnea.hpp"
#include "eom/core/error.hpp"
#include "eom/io/load.hpp"
#include "eom/io/model_description.hpp"
#include "eom/io/urdf.hpp"
#include "eom/model/add_contact.hpp"
#include "eom/model/data.hpp"
#include "eom/model/lump_fixed_links.hpp"
#include "eom/model/model.hpp"
