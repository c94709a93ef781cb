#include "analysis/stance/skeleton_body_height.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace holostep::stance {
namespace {

double offset_length(const io::Skeleton& s, std::size_t joint) {
  const float* o = &s.offsets[3 * joint];
  return std::sqrt(static_cast<double>(o[0]) * o[0] + static_cast<double>(o[1]) * o[1] +
                   static_cast<double>(o[2]) * o[2]);
}

// Thigh + shank of the leg whose ankle joint is `ankle`; 0 when the chain is missing.
double leg_length_m(const io::Skeleton& s, const std::string& ankle) {
  for (std::size_t j = 0; j < s.joints(); ++j) {
    if (s.joint_names[j] != ankle) continue;
    const int knee = s.parents[j];
    if (knee < 0 || 3 * s.joints() > s.offsets.size()) return 0.0;
    return offset_length(s, j) + offset_length(s, static_cast<std::size_t>(knee));
  }
  return 0.0;
}

}  // namespace

BodyHeight skeleton_body_height(const BodyMarkers& body, const io::Skeleton& skeleton,
                                const BodyHeightSettings& settings) {
  if (settings.body_height_m > 0.0) return {settings.body_height_m, "user"};
  double sum = 0.0;
  int legs = 0;
  for (const Segment* foot : {&body.left, &body.right}) {
    if (foot->back < 0) continue;
    const double leg =
        leg_length_m(skeleton, foot->markers[static_cast<std::size_t>(foot->back)].label);
    if (leg > 0.0) {
      sum += leg;
      ++legs;
    }
  }
  if (legs == 0) {
    return {0.0, "no ankle joint with a knee above it gives a leg length; pass --body-height"};
  }
  const double leg = sum / legs;
  const double h = leg / kLegPerBodyHeight;
  char buf[96];
  std::snprintf(buf, sizeof buf, "skeleton leg length (thigh + shank %.3f m / 0.491)", leg);
  if (!(h > 0.5 && h < 2.5)) {
    return {0.0, std::string(buf) + " gives an implausible height; pass --body-height"};
  }
  return {h, buf};
}

}  // namespace holostep::stance
