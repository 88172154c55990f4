// Energy files (docs/model-format.md, "Energy files"): the seed's energy
// route, T(q, qd), U(q) and the actuated quantities as expressions.
#pragma once

#include <string>

#include "eom/symbolic/lagrange.hpp"

namespace eom {

/// Reads an energy file. Throws InputError at the line of: malformed YAML,
/// unknown keys, an unparsable expression (with its column), an unknown
/// symbol, a coordinate named twice, a velocity in U or in an actuated
/// quantity, a T that is not a quadratic form in the velocities.
EnergySpec read_energy_yaml(const std::string& path);
EnergySpec read_energy_yaml_string(const std::string& text, const std::string& file);

/// True if the YAML file at `path` is an energy file (has `kinetic_energy`).
bool is_energy_file(const std::string& path);

}  // namespace eom
