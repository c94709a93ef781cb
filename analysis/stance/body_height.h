// Body height normalises the criterion and the micro-step distance, so it must come from somewhere
// stated: the user, the preset (the seed normalised every subject by 1.86 m), the head-top marker
// or joint at calibration, or the leg length (pelvis height / 0.53).
#pragma once

#include <string>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/calibration_pose.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

struct BodyHeight {
  double metres = 0.0;
  std::string source;  // "user", "preset phasespace-epfl (seed normalisation)", "head marker", ...
};

// Returns metres = 0 (and source = the reason) when nothing gives a plausible height (0.5-2.5 m).
BodyHeight estimate_body_height(const BodyMarkers& body, const CalibrationWindow& calibration,
                                const std::string& preset, const BodyHeightSettings& settings);

}  // namespace holostep::stance
