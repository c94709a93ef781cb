#include "analysis/stance/body_height.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

// The usable heights of a marker over the whole take.
std::vector<double> heights(const MarkerTrack& m, std::size_t frames, int up) {
  std::vector<double> v;
  v.reserve(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    if (m.usable(f)) v.push_back(m.at(f, up));
  }
  return v;
}

double quantile(std::vector<double> v, double q) {
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// Mean over the pelvis markers of each one's median height over the take (a pelvis marker the
// calibration window does not see, as at the start of many gait trials); NaN if none.
double take_median_height(const Segment& seg, std::size_t frames, int up) {
  double sum = 0.0;
  int n = 0;
  for (const MarkerTrack& m : seg.markers) {
    const std::vector<double> v = heights(m, frames, up);
    if (v.empty()) continue;
    sum += quantile(v, 0.5);
    ++n;
  }
  return n > 0 ? sum / n : std::nan("");
}

std::string metres_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

bool is_asis(const std::string& label) {
  std::string l;
  for (char c : label) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return l.find("asi") != std::string::npos || l.find("eias") != std::string::npos;
}

struct LegEstimate {
  bool found = false;
  double hip_m = 0.0;  // the hip joint's (or the pelvis markers') height over the floor
  std::string source;
};

// With the two ASIS markers: the hip joint lies 0.30 of the inter-ASIS distance below them (Bell,
// Pedersen and Brand, J. Biomech. 23(6), 1990), the height Winter's 0.530 stands for. Without
// them: the pelvis markers' height (which reads the body taller: they sit above the hip joint).
LegEstimate hip_over_the_floor(const BodyMarkers& body, const Floor& floor,
                               const BodyHeightSettings& settings) {
  const int up = body.axes.up;
  LegEstimate leg;
  std::vector<const MarkerTrack*> asis;
  for (const MarkerTrack& m : body.pelvis.markers) {
    if (is_asis(m.label)) asis.push_back(&m);
  }
  if (asis.size() == 2) {
    std::vector<double> level;
    std::vector<double> width;
    for (std::size_t f = 0; f < body.frames; ++f) {
      if (!asis[0]->usable(f) || !asis[1]->usable(f)) continue;
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = asis[0]->at(f, a) - asis[1]->at(f, a);
        d2 += d * d;
      }
      level.push_back(0.5 * (asis[0]->at(f, up) + asis[1]->at(f, up)));
      width.push_back(std::sqrt(d2));
    }
    if (!level.empty()) {
      const double w = quantile(width, 0.5);
      leg.found = true;
      leg.hip_m = quantile(level, 0.5) - settings.hip_below_asis_per_width * w - floor.level_m;
      leg.source = "leg length (hip joint height over the floor / 0.53; the hip joint " +
                   metres_text(settings.hip_below_asis_per_width * w) +
                   " m below the ASIS, 0.30 of their " + metres_text(w) + " m width)";
      return leg;
    }
  }
  const double pelvis = take_median_height(body.pelvis, body.frames, up);
  if (std::isnan(pelvis)) return leg;
  leg.found = true;
  leg.hip_m = pelvis - floor.level_m;
  leg.source = "leg length (pelvis height over the floor / 0.53)";
  return leg;
}

}  // namespace

Floor floor_under_the_feet(const BodyMarkers& body, const BodyHeightSettings& settings) {
  Floor floor;
  const int up = body.axes.up;
  double lowest = 0.0;
  for (const Segment* foot : {&body.left, &body.right}) {
    for (const MarkerTrack& m : foot->markers) {
      const std::vector<double> v = heights(m, body.frames, up);
      if (v.empty()) continue;
      const double low = quantile(v, settings.foot_low_quantile);
      lowest = floor.known ? std::min(lowest, low) : low;
      floor.known = true;
    }
  }
  if (floor.known && std::fabs(lowest) > settings.floor_tolerance_m) {
    floor.level_m = lowest - settings.foot_marker_clearance_m;
    floor.from_feet = true;
  }
  return floor;
}

BodyHeight estimate_body_height(const BodyMarkers& body, const CalibrationWindow& calibration,
                                const std::string& preset, const BodyHeightSettings& settings) {
  if (settings.body_height_m > 0.0) return {settings.body_height_m, "user"};
  if (preset == "phasespace-epfl") {
    return {settings.seed_normalisation_m,
            "preset phasespace-epfl: the seed's normalisation height for every subject"};
  }
  const int up = body.axes.up;
  const Floor floor = floor_under_the_feet(body, settings);
  const std::string floor_note = floor.from_feet
                                     ? "; the floor the feet stand on is " +
                                           metres_text(floor.level_m) + " m from the lab origin"
                                     : "";
  const double head = highest(body.head, calibration, up);
  if (!std::isnan(head)) {
    // A head joint sits near eye level (~0.93 body height); a head-top marker or end site at the
    // top.
    const bool joint_only =
        body.from_skeleton &&
        std::none_of(body.head.markers.begin(), body.head.markers.end(), [](const MarkerTrack& m) {
          return m.label.size() > 4 && m.label.compare(m.label.size() - 4, 4, "_End") == 0;
        });
    const double h = ((joint_only ? head / 0.93 : head) - floor.level_m);
    if (plausible(h)) {
      return {h, (joint_only ? "head joint / 0.93" : "head-top marker") + floor_note};
    }
  }
  if (floor.from_feet) {
    // The lab origin is off the floor: measure the leg over the floor the feet stand on, over
    // the whole take (a running or walking trial has no still calibration pose).
    const LegEstimate leg = hip_over_the_floor(body, floor, settings);
    if (leg.found) {
      const double h = leg.hip_m / settings.pelvis_height_ratio;
      if (plausible(h)) return {h, leg.source + floor_note};
    }
  } else {
    // The lab floor is the floor: the pelvis markers over it at calibration (else their medians
    // over the take) / 0.53.
    double pelvis = mean_height(body.pelvis, calibration, up);
    const bool over_take = std::isnan(pelvis);
    if (over_take) pelvis = take_median_height(body.pelvis, body.frames, up);
    if (!std::isnan(pelvis)) {
      const double h = pelvis / settings.pelvis_height_ratio;
      if (plausible(h)) {
        return {h, over_take ? "leg length (pelvis height / 0.53, median over the take: no pelvis "
                               "marker at calibration)"
                             : "leg length (pelvis height / 0.53)"};
      }
    }
  }
  return {0.0,
          "no head or pelvis marker gives a plausible body height (0.5-2.5 m); "
          "pass --body-height"};
}

}  // namespace holostep::stance
