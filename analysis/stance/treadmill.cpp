#include "analysis/stance/treadmill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace holostep::stance {
namespace {

constexpr double kLowBand_m = 0.015;    // "at its lowest": within 1.5 cm of the lowest height
constexpr double kBeltSpeed_mps = 0.4;  // slower than this, a low foot is just a foot at rest
constexpr double kSteadiness = 0.7;     // |mean velocity| / mean speed for one belt direction

// Lowest marker height of the foot per frame.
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

}  // namespace

TreadmillCheck check_treadmill(const BodyMarkers& body, const RegisteredBody& reg, double rate_hz) {
  double sum_a = 0.0;
  double sum_b = 0.0;
  double sum_speed = 0.0;
  std::vector<double> speeds;
  for (const auto* pair : {&body.left, &body.right}) {
    const PoseTrack& t = pair == &body.left ? reg.left : reg.right;
    const std::vector<double> h = foot_height(*pair, body.axes.up, body.frames);
    std::vector<double> sorted(h);
    sorted.erase(
        std::remove_if(sorted.begin(), sorted.end(), [](double v) { return std::isnan(v); }),
        sorted.end());
    if (sorted.size() < 3) continue;
    const auto k = static_cast<std::ptrdiff_t>(sorted.size() / 50);
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    const double lowest = sorted[static_cast<std::size_t>(k)];
    for (std::size_t f = 1; f + 1 < body.frames; ++f) {
      if (!(h[f] < lowest + kLowBand_m)) continue;
      const double va = (t.a[f + 1] - t.a[f - 1]) * 0.5 * rate_hz;
      const double vb = (t.b[f + 1] - t.b[f - 1]) * 0.5 * rate_hz;
      const double s = std::hypot(va, vb);
      sum_a += va;
      sum_b += vb;
      sum_speed += s;
      speeds.push_back(s);
    }
  }
  TreadmillCheck out;
  if (speeds.empty()) return out;
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2),
                   speeds.end());
  const double median = speeds[speeds.size() / 2];
  const double n = static_cast<double>(speeds.size());
  const double mean_a = sum_a / n;
  const double mean_b = sum_b / n;
  const double steadiness = std::hypot(mean_a, mean_b) / (sum_speed / n);
  if (median > kBeltSpeed_mps && steadiness > kSteadiness) {
    out.suspected = true;
    out.belt_a_mps = mean_a;
    out.belt_b_mps = mean_b;
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "treadmill suspected: while at their lowest the feet move at %.2f m/s in one "
                  "direction (lab ground velocity %.2f, %.2f m/s); a lab-frame speed criterion "
                  "cannot see stances on a moving belt, so the stances of this take are not "
                  "trustworthy",
                  std::hypot(mean_a, mean_b), mean_a, mean_b);
    out.message = buf;
  }
  return out;
}

}  // namespace holostep::stance
