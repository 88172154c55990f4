// sin and cos of many angles in one call: the kinematics' only transcendental
// functions, taken out of its loop.
#pragma once

namespace eom {

/// On return s[k] = sin(x[k]) and c[k] = cos(x[k]) for k < n, with x read from s
/// (in place). Two at a time by SLEEF's vector sincos (1 ulp, as glibc's):
/// less than half glibc's time per angle, and one call for all joints instead
/// of one per joint, whose every call spills the loop's registers.
/// An odd n's last angle goes to libm: padding n to even keeps every pair in SLEEF.
void sin_cos_in_place(double* s, double* c, int n);

}  // namespace eom
