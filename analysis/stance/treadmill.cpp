#include "analysis/stance/treadmill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/stance/order_statistic.h"

namespace holostep::stance {
namespace {

constexpr double kLowBand_m = 0.015;    // "at its lowest": within 1.5 cm of the lowest height
constexpr double kBeltSpeed_mps = 0.4;  // slower than this, a low foot is just a foot at rest
constexpr double kSteadiness = 0.7;     // |mean velocity| / mean speed for one belt direction

}  // namespace

std::vector<double> foot_height(const Segment& foot, int up, std::size_t frames) {
  std::vector<double> h(frames, std::nan(""));
  for (std::size_t f = 0; f < frames; ++f) {
    for (const MarkerTrack& m : foot.markers) {
      const double z = m.at(f, up);
      if (!std::isnan(z) && !(z >= h[f])) h[f] = z;
    }
  }
  return h;
}

double low_foot_limit(const std::vector<double>& height) {
  const Extent e = extent_not_nan(height);
  if (e.count < 3) return std::nan("");
  std::vector<double> scratch;
  return kth_smallest_in(height, e, e.count / 50, scratch) + kLowBand_m;
}

LowFeet low_feet(const BodyMarkers& body) {
  LowFeet low;
  for (int side = 0; side < 2; ++side) {
    low.height[side] = foot_height(side == 0 ? body.left : body.right, body.axes.up, body.frames);
    low.limit[side] = low_foot_limit(low.height[side]);
  }
  return low;
}

bool LowFootMotion::looks_like_belt(double& median_speed_mps, double& steadiness) const {
  median_speed_mps = 0.0;
  steadiness = 0.0;
  if (va.empty()) return false;
  std::vector<double> speeds(va.size());
  double sum_a = 0.0;
  double sum_b = 0.0;
  double sum_speed = 0.0;
  for (std::size_t i = 0; i < va.size(); ++i) {
    speeds[i] = std::sqrt(va[i] * va[i] + vb[i] * vb[i]);  // hypot's overflow care costs 3x
    sum_a += va[i];
    sum_b += vb[i];
    sum_speed += speeds[i];
  }
  std::vector<double> scratch;
  median_speed_mps = kth_smallest(speeds, speeds.size() / 2, scratch);
  steadiness = std::hypot(sum_a, sum_b) / sum_speed;
  return median_speed_mps > kBeltSpeed_mps && steadiness > kSteadiness;
}

TreadmillCheck check_treadmill(const BodyMarkers& body, const RegisteredBody& reg, double rate_hz,
                               const LowFeet& low) {
  LowFootMotion motion;
  for (int side = 0; side < 2; ++side) {
    const PoseTrack& t = side == 0 ? reg.left : reg.right;
    const std::vector<double>& h = low.height[side];
    const double limit = low.limit[side];
    if (std::isnan(limit)) continue;
    for (std::size_t f = 1; f + 1 < body.frames; ++f) {
      if (!(h[f] < limit)) continue;
      motion.va.push_back((t.a[f + 1] - t.a[f - 1]) * 0.5 * rate_hz);
      motion.vb.push_back((t.b[f + 1] - t.b[f - 1]) * 0.5 * rate_hz);
    }
  }
  TreadmillCheck out;
  double median = 0.0;
  double steadiness = 0.0;
  if (!motion.looks_like_belt(median, steadiness)) return out;
  double sum_a = 0.0;
  double sum_b = 0.0;
  for (std::size_t i = 0; i < motion.va.size(); ++i) {
    sum_a += motion.va[i];
    sum_b += motion.vb[i];
  }
  const double n = static_cast<double>(motion.va.size());
  out.suspected = true;
  out.belt_a_mps = sum_a / n;
  out.belt_b_mps = sum_b / n;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "treadmill suspected: while at their lowest the feet move at %.2f m/s in one "
                "direction (lab ground velocity %.2f, %.2f m/s); a lab-frame speed criterion "
                "cannot see stances on a moving belt, so the stances of this take are not "
                "trustworthy",
                std::hypot(out.belt_a_mps, out.belt_b_mps), out.belt_a_mps, out.belt_b_mps);
  out.message = buf;
  return out;
}

}  // namespace holostep::stance
