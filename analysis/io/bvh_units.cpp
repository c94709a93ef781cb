#include "analysis/io/bvh_units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/io/ascii_case.h"

namespace holostep::io::bvh {
namespace {

struct KnownUnit {
  double metres_per_unit;
  const char* name;
  const char* description;
};

constexpr KnownUnit kUnits[] = {{1.0, "m", "metres"},
                                {0.01, "cm", "centimetres"},
                                {0.001, "mm", "millimetres"},
                                {kCmuMetresPerUnit, "cmu", "CMU units (x 0.056444)"}};

constexpr double kShortestLegM = 0.5;
constexpr double kLongestLegM = 1.2;

// Ankle names across the skeletons we meet: CMU/100STYLE "LeftAnkle", Mixamo "LeftFoot", Bandai
// "Foot_L", Blender "foot.L". Toe and end joints are excluded: "LeftFootToe", "Foot_L_End".
bool looks_like_ankle(const Joint& j) {
  if (j.end_site) return false;
  const std::string n = ascii_lower(j.name);
  if (n.find("toe") != std::string::npos || n.find("end") != std::string::npos) return false;
  return n.find("ankle") != std::string::npos || n.find("foot") != std::string::npos;
}

double length(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::optional<double> leg_length_units(const Hierarchy& hierarchy) {
  for (const Joint& j : hierarchy.joints) {
    if (!looks_like_ankle(j) || j.parent < 0) continue;
    const Joint& knee = hierarchy.joints[static_cast<std::size_t>(j.parent)];
    return length(j.offset) + length(knee.offset);
  }
  return std::nullopt;
}

UnitGuess guess_units(const Hierarchy& hierarchy) {
  const auto leg = leg_length_units(hierarchy);
  if (!leg) {
    return {1.0, "unknown",
            "BVH units: no ankle/foot joint to measure the leg; assuming metres (set "
            "BvhReadOptions::metres_per_unit to override)"};
  }
  for (const KnownUnit& u : kUnits) {
    const double metres = *leg * u.metres_per_unit;
    if (metres >= kShortestLegM && metres <= kLongestLegM) {
      return {u.metres_per_unit, u.name,
              std::string("BVH units guessed as ") + u.description + ": hip-to-ankle leg is " +
                  format(*leg) + " units = " + format(metres) + " m"};
    }
  }
  return {1.0, "unknown",
          "BVH units: hip-to-ankle leg is " + format(*leg) +
              " units, which fits no known unit (m, cm, mm, CMU); assuming metres"};
}

std::string unit_name(double metres_per_unit) {
  for (const KnownUnit& u : kUnits) {
    if (std::abs(metres_per_unit - u.metres_per_unit) <= 1e-9 * u.metres_per_unit) return u.name;
  }
  // Appending (not "x" + string) sidesteps a GCC 12 -Wrestrict false positive.
  std::string out = "x";
  out += format(metres_per_unit);
  out += " m";
  return out;
}

}  // namespace holostep::io::bvh
