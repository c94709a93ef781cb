// The markers the stance analysis uses, grouped by segment, as gap-filled double tracks. Built
// once per take from a Capture and a MarkerMatch; every later stage reads only this.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/marker_set.h"
#include "analysis/stance/ground_frame.h"

namespace holostep::stance {

struct MarkerTrack {
  std::string label;
  std::vector<double> xyz;  // frames * 3, lab metres; NaN = unusable (missing, gap too long)

  bool usable(std::size_t f) const { return !std::isnan(xyz[3 * f]); }
  double at(std::size_t f, int axis) const { return xyz[3 * f + static_cast<std::size_t>(axis)]; }
};

struct Segment {
  std::vector<MarkerTrack> markers;
  int back = -1;  // index in `markers` of the back-of-foot marker (feet), -1 if none
};

struct BodyMarkers {
  Segment left, right, pelvis, head;
  std::size_t frames = 0;
  double rate_hz = 0.0;
  GroundAxes axes;
  bool from_skeleton = false;  // joints, not skin markers (BVH)
};

// Copies the matched markers out of `capture` and fills each coordinate's gaps (cubic spline up to
// max_gap_samples, nearest value at the ends; longer gaps stay NaN). Every fill becomes a warning.
// Fails (false + error) when a marker cannot be filled at all (e.g. fewer than two valid samples).
bool build_body_markers(const io::Capture& capture, const io::MarkerMatch& match,
                        std::size_t max_gap_samples, BodyMarkers& out,
                        std::vector<std::string>& warnings, std::string& error);

// Frames [first, last] (inclusive) where both feet have at least two usable markers: the longest
// such run. Gait-lab trials often lose a foot's markers near the ends of the volume; the analysis
// then works on this range. Returns false when no frame qualifies.
bool longest_tracked_range(const BodyMarkers& body, std::size_t& first, std::size_t& last);
// Keeps frames [first, last] only.
void crop(BodyMarkers& body, std::size_t first, std::size_t last);

}  // namespace holostep::stance
