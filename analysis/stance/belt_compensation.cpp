#include "analysis/stance/belt_compensation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/stance/treadmill.h"

namespace holostep::stance {
namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Mean central-difference velocity of the foot's markers usable at f - 1 and f + 1; false when
// none is.
bool foot_velocity(const Segment& foot, const GroundAxes& axes, std::size_t f, double rate_hz,
                   double& va, double& vb) {
  double sa = 0.0;
  double sb = 0.0;
  int n = 0;
  for (const MarkerTrack& m : foot.markers) {
    if (!m.usable(f - 1) || !m.usable(f + 1)) continue;
    sa += m.at(f + 1, axes.a) - m.at(f - 1, axes.a);
    sb += m.at(f + 1, axes.b) - m.at(f - 1, axes.b);
    ++n;
  }
  if (n == 0) return false;
  va = sa * 0.5 * rate_hz / n;
  vb = sb * 0.5 * rate_hz / n;
  return true;
}

}  // namespace

double BeltEstimate::speed_mps() const { return std::hypot(a_mps, b_mps); }

BeltEstimate estimate_belt(const BodyMarkers& body) { return estimate_belt(body, low_feet(body)); }

BeltEstimate estimate_belt(const BodyMarkers& body, const LowFeet& low) {
  LowFootMotion motion;
  for (int side = 0; side < 2; ++side) {
    const Segment* foot = side == 0 ? &body.left : &body.right;
    const std::vector<double>& h = low.height[side];
    const double limit = low.limit[side];
    if (std::isnan(limit)) continue;
    for (std::size_t f = 1; f + 1 < body.frames; ++f) {
      double va = 0.0;
      double vb = 0.0;
      if (!(h[f] < limit) || !foot_velocity(*foot, body.axes, f, body.rate_hz, va, vb)) continue;
      motion.va.push_back(va);
      motion.vb.push_back(vb);
    }
  }
  BeltEstimate out;
  out.samples = motion.va.size();
  out.detected = motion.looks_like_belt(out.median_speed_mps, out.steadiness);
  if (out.detected) {
    out.a_mps = median(motion.va);
    out.b_mps = median(motion.vb);
  }
  return out;
}

void compensate_belt(const BeltEstimate& belt, double t0_s, BodyMarkers& body) {
  const auto a = static_cast<std::size_t>(body.axes.a);
  const auto b = static_cast<std::size_t>(body.axes.b);
  for (Segment* segment : {&body.left, &body.right, &body.pelvis, &body.head}) {
    for (MarkerTrack& m : segment->markers) {
      for (std::size_t f = 0; f < body.frames; ++f) {
        const double t = t0_s + static_cast<double>(f) / body.rate_hz;
        m.xyz[3 * f + a] -= belt.a_mps * t;
        m.xyz[3 * f + b] -= belt.b_mps * t;
      }
    }
  }
}

BeltEstimate compensate_treadmill(double t0_s, BodyMarkers& body,
                                  std::vector<std::string>& warnings) {
  return compensate_treadmill(t0_s, body, low_feet(body), warnings);
}

BeltEstimate compensate_treadmill(double t0_s, BodyMarkers& body, const LowFeet& low,
                                  std::vector<std::string>& warnings) {
  const BeltEstimate belt = estimate_belt(body, low);
  if (!belt.detected) return belt;
  compensate_belt(belt, t0_s, body);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "treadmill trial: while at their lowest the feet move with a belt at %.3f m/s "
                "(lab ground velocity %.3f, %.3f m/s; median of %zu low-foot frames); the markers "
                "were compensated into the belt's frame before the analysis, so stances, contacts "
                "and the pelvis path are relative to the belt, not the lab",
                belt.speed_mps(), belt.a_mps, belt.b_mps, belt.samples);
  warnings.push_back(buf);
  return belt;
}

}  // namespace holostep::stance
