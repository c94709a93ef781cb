#include "analysis/stance/calibration_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace holostep::stance {
namespace {

// True when the segment's markers that are usable throughout [f, f + w) each stay within `range`,
// and at least `min_markers` of them are (an occluded marker neither proves nor breaks stillness).
bool segment_still(const Segment& seg, std::size_t f, std::size_t w, double range,
                   std::size_t min_markers) {
  std::size_t seen = 0;
  for (const MarkerTrack& m : seg.markers) {
    bool usable = true;
    for (std::size_t i = f; i < f + w && usable; ++i) usable = m.usable(i);
    if (!usable) continue;
    ++seen;
    for (int axis = 0; axis < 3; ++axis) {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (std::size_t i = f; i < f + w; ++i) {
        const double v = m.at(i, axis);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (hi - lo > range) return false;
    }
  }
  return seen >= min_markers;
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
    // Only near the start: a take's initial rest is its calibration pose; a still window found
    // later (the final rest) would make the initial pose equal the final one.
    const std::size_t last_start = std::min(
        body.frames - w, static_cast<std::size_t>(std::round(settings.search_s * body.rate_hz)));
    const std::size_t pelvis_min = body.pelvis.markers.empty() ? 0 : 1;
    for (std::size_t f = 0; f <= last_start; ++f) {
      if (segment_still(body.left, f, w, settings.still_range_m, 2) &&
          segment_still(body.right, f, w, settings.still_range_m, 2) &&
          segment_still(body.pelvis, f, w, settings.pelvis_still_range_m, pelvis_min)) {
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
