#include "analysis/stance/calibration_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace holostep::stance {
namespace {

// True when every usable marker of `seg` stays within `range` over [f, f + w).
bool segment_still(const Segment& seg, std::size_t f, std::size_t w, double range) {
  for (const MarkerTrack& m : seg.markers) {
    for (int axis = 0; axis < 3; ++axis) {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (std::size_t i = f; i < f + w; ++i) {
        const double v = m.at(i, axis);
        if (std::isnan(v)) return false;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (hi - lo > range) return false;
    }
  }
  return true;
}

bool all_usable(const Segment& seg, std::size_t f) {
  return std::all_of(seg.markers.begin(), seg.markers.end(),
                     [f](const MarkerTrack& m) { return m.usable(f); });
}

}  // namespace

bool find_calibration_window(const BodyMarkers& body, const CalibrationSettings& settings,
                             CalibrationWindow& out, std::vector<std::string>& warnings,
                             std::string& error) {
  if (settings.user_first_frame >= 0) {
    const auto first = static_cast<std::size_t>(settings.user_first_frame);
    const auto last =
        static_cast<std::size_t>(std::max(settings.user_last_frame, settings.user_first_frame));
    if (last >= body.frames) {
      error = "calibration frames " + std::to_string(first) + ":" + std::to_string(last) +
              " lie outside the take's " + std::to_string(body.frames) + " frames";
      return false;
    }
    out = {first, last, false, true};
    return true;
  }
  const auto w =
      static_cast<std::size_t>(std::max(1.0, std::round(settings.still_window_s * body.rate_hz)));
  if (body.frames >= w) {
    for (std::size_t f = 0; f + w <= body.frames; ++f) {
      if (segment_still(body.left, f, w, settings.still_range_m) &&
          segment_still(body.right, f, w, settings.still_range_m) &&
          segment_still(body.pelvis, f, w, settings.pelvis_still_range_m)) {
        out = {f, f + w - 1, true, false};
        return true;
      }
    }
  }
  for (std::size_t f = 0; f < body.frames; ++f) {
    if (all_usable(body.left, f) && all_usable(body.right, f)) {
      out = {f, f, false, false};
      warnings.push_back("no still window of " + std::to_string(settings.still_window_s) +
                         " s (take starts in motion?): calibration falls back to frame " +
                         std::to_string(f) + ", the first with every foot marker visible");
      return true;
    }
  }
  error = "no frame has every foot marker visible, so no calibration pose exists";
  return false;
}

}  // namespace holostep::stance
