// Body height normalises the criterion and the micro-step distance, so it must come from somewhere
// stated: the user, the preset (the seed normalised every subject by 1.86 m), the head-top marker
// or joint at calibration, or the leg. The leg uses the hip height of Winter's segment-length
// table (Winter, "Biomechanics and Motor Control of Human Movement", 4th ed. 2009, Fig. 4.1,
// after Drillis and Contini 1966: the hip joint at 0.530 of the body height). A gait capture
// often has no head markers (BTS/CAMARC, Helen Hayes sets) and its lab origin need not lie on the
// floor, so the leg is measured over the floor the feet stand on:
// - the lab floor (0) while the feet come down to it: the pelvis markers' height at calibration
//   / 0.53 (the estimate the analysis always made; it reads a little tall, the markers sit above
//   the hip joint);
// - else the hip joint's height over the floor found from the feet / 0.53, the hip joint 0.30 of
//   the inter-ASIS distance below the two ASIS markers (Bell, Pedersen and Brand, J. Biomech.
//   23(6), 1990), or the pelvis markers' when no two markers are labelled ASIS; medians over the
//   take. The source says which, with the floor.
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

// The floor in the lab's vertical coordinate: 0 (the lab floor) when the lowest foot marker comes
// within floor_tolerance_m of it, else foot_marker_clearance_m below the level the lowest foot
// marker comes down to (its 2nd percentile over the take). from_feet says which.
struct Floor {
  double level_m = 0.0;
  bool from_feet = false;
  bool known = false;  // false: no usable foot marker
};
Floor floor_under_the_feet(const BodyMarkers& body, const BodyHeightSettings& settings);

// Returns metres = 0 (and source = the reason) when nothing gives a plausible height (0.5-2.5 m).
BodyHeight estimate_body_height(const BodyMarkers& body, const CalibrationWindow& calibration,
                                const std::string& preset, const BodyHeightSettings& settings);

}  // namespace holostep::stance
