// BVH files do not state their length unit. A human leg (hip to ankle, thigh + shank) is 0.5-1.2 m
// long, so its length in file units tells metres, centimetres, millimetres and CMU's
// (1/0.45) inch units apart: the ranges those give do not overlap.
#pragma once

#include <optional>
#include <string>

#include "analysis/io/bvh_hierarchy.h"

namespace holostep::io::bvh {

inline constexpr double kCmuMetresPerUnit = (1.0 / 0.45) * 2.54 / 100.0;  // 0.056444...

struct UnitGuess {
  double metres_per_unit = 1.0;
  std::string unit;     // "m", "cm", "mm", "cmu", or "unknown" when nothing fitted
  std::string warning;  // always filled: which guess was made and from what
};

// Thigh + shank length in file units: |OFFSET| of the first ankle/foot joint plus |OFFSET| of its
// parent (the knee). nullopt when no joint is named like an ankle or foot.
std::optional<double> leg_length_units(const Hierarchy& hierarchy);

UnitGuess guess_units(const Hierarchy& hierarchy);

// Unit label for a factor the caller chose ("cm" for 0.01...), or "x<factor> m".
std::string unit_name(double metres_per_unit);

}  // namespace holostep::io::bvh
