#include "analysis/stance/body_height.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace holostep::stance {
namespace {

bool plausible(double h) { return h > 0.5 && h < 2.5; }

// Mean height of the highest usable marker of `seg` over the calibration window; NaN if none.
double highest(const Segment& seg, const CalibrationWindow& cal, int up) {
  double best = std::nan("");
  for (const MarkerTrack& m : seg.markers) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t f = cal.first; f <= cal.last; ++f) {
      if (m.usable(f)) {
        sum += m.at(f, up);
        ++n;
      }
    }
    if (n > 0 && !(sum / n <= best)) best = sum / n;
  }
  return best;
}

double mean_height(const Segment& seg, const CalibrationWindow& cal, int up) {
  double sum = 0.0;
  int n = 0;
  for (const MarkerTrack& m : seg.markers) {
    for (std::size_t f = cal.first; f <= cal.last; ++f) {
      if (m.usable(f)) {
        sum += m.at(f, up);
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace

BodyHeight estimate_body_height(const BodyMarkers& body, const CalibrationWindow& calibration,
                                const std::string& preset, const BodyHeightSettings& settings) {
  if (settings.body_height_m > 0.0) return {settings.body_height_m, "user"};
  if (preset == "phasespace-epfl") {
    return {settings.seed_normalisation_m,
            "preset phasespace-epfl: the seed's normalisation height for every subject"};
  }
  // Heights are taken from the lab floor (0), where labs and the BVH files here put it.
  const int up = body.axes.up;
  const double head = highest(body.head, calibration, up);
  if (!std::isnan(head)) {
    // A head joint sits near eye level (~0.93 body height); a head-top marker or end site at the
    // top.
    const bool joint_only =
        body.from_skeleton &&
        std::none_of(body.head.markers.begin(), body.head.markers.end(), [](const MarkerTrack& m) {
          return m.label.size() > 4 && m.label.compare(m.label.size() - 4, 4, "_End") == 0;
        });
    const double h = joint_only ? head / 0.93 : head;
    if (plausible(h)) return {h, joint_only ? "head joint / 0.93" : "head-top marker"};
  }
  const double pelvis = mean_height(body.pelvis, calibration, up);
  if (!std::isnan(pelvis)) {
    const double h = pelvis / settings.pelvis_height_ratio;
    if (plausible(h)) return {h, "leg length (pelvis height / 0.53)"};
  }
  return {0.0,
          "no head or pelvis marker gives a plausible body height (0.5-2.5 m); "
          "pass --body-height"};
}

}  // namespace holostep::stance
