// The calibration pose: the frames whose marker cloud defines each foot's rigid shape and the
// body's front (heading 0). The seed's subjects start at rest, so the first still window is the
// natural choice; gait-lab trials start mid-walk and fall back to the first fully visible frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

struct CalibrationWindow {
  std::size_t first = 0;  // frames [first, last] inclusive
  std::size_t last = 0;
  bool still = false;  // a real still window (false = fallback)
  bool user_given = false;
};

// First window of still_window_s where every foot and pelvis marker stays within still_range_m
// (per coordinate, max - min). Fallback: the first frame where all markers of both feet are
// usable, with a warning appended. Returns false (and a reason) when no frame qualifies.
bool find_calibration_window(const BodyMarkers& body, const CalibrationSettings& settings,
                             CalibrationWindow& out, std::vector<std::string>& warnings,
                             std::string& error);

}  // namespace holostep::stance
