// Heading helpers. Headings come from atan2 of marker vectors and jump by 2π when the subject
// turns past ±180°; velocities (the criterion's ω) need the continuous, unwrapped signal, and
// heading *differences* (the micro-step filter) need the short way round. unwrap() follows
// numpy.unwrap exactly (period 2π, discont π, including its treatment of jumps of exactly π and
// that a NaN poisons every later sample), so results can be checked against numpy.
#pragma once

#include <span>
#include <vector>

namespace holostep::stance {

// numpy.unwrap(p): adds multiples of 2π so consecutive samples differ by at most π.
std::vector<double> unwrap(std::span<const double> radians);

// An angle in degrees mapped to [-180, 180).
double wrap_deg_180(double degrees);

// Radians <-> degrees with the same constant everywhere.
double to_degrees(double radians);
double to_radians(double degrees);

}  // namespace holostep::stance
