// Numbers of a file as exact values. A double read from a decimal is the
// decimal it was written as: the shortest one that reads back as the same
// double (0.13585 stays 13585/100000, not 0.135849999999999992...).
//
// URDF files write right angles as decimals (1.5708, 3.14159, 1.570796327):
// taken literally, cos(1.57079632679) = 4.9e-12 becomes a round-off term in
// every closed form. An angle that is a multiple of pi/4 to the precision it
// is written with is that multiple, exactly.
#pragma once

#include <optional>
#include <string>

#include <ginac/ginac.h>

namespace eom {

/// The shortest decimal that round-trips to `c`, as an exact rational; an
/// integer below 1e15 exactly. `c` must be finite.
GiNaC::numeric exact_decimal(double c);

/// The double's own value (m 2^e) as an exact rational. GiNaC adds
/// floating-point numbers in an order that changes from run to run; with
/// exact rationals the sum, and the double it rounds to, does not.
GiNaC::numeric exact_double(double c);

/// The tolerance an angle written as `word` is snapped with: half a unit of
/// its last written digit (5e-5 for "1.5708", 5e-12 for "1.57079632679"),
/// plus 1e-15 for the double that holds it, and never more than 1e-4 rad.
double snap_tolerance(const std::string& word);

/// k pi/4 (exact: 0, Pi/2, -Pi, 3*Pi/4, ...) when the value `word` writes is
/// within snap_tolerance(word) of it; nothing otherwise or when `word` is no
/// number.
std::optional<GiNaC::ex> snap_angle(const std::string& word);

/// "pi/2", "-pi", "3*pi/4", "0": how a note names the exact angle.
std::string angle_name(const GiNaC::ex& exact);

}  // namespace eom
