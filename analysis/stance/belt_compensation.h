// Treadmill compensation: on a belt, the stance foot travels with the belt, so the lab-frame
// criterion sees no stance. Expressing every marker in the belt's frame (undoing the belt's
// transport, x_belt = x_lab - v_belt * t) makes a stance foot still again, and the normal pipeline
// then finds stances and contacts as on the ground. The belt velocity comes from the feet
// themselves while they are low, with the treadmill rule of treadmill.h.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/treadmill.h"

namespace holostep::stance {

struct BeltEstimate {
  bool detected = false;  // the treadmill rule holds (treadmill.h)
  double a_mps = 0.0;     // belt velocity on the lab ground axes (GroundAxes a, b)
  double b_mps = 0.0;
  double median_speed_mps = 0.0;  // median low-foot speed, the rule's first test
  double steadiness = 0.0;        // |mean velocity| / mean speed, the rule's second test
  std::size_t samples = 0;        // low-foot frames of both feet that entered the estimate
  double speed_mps() const;
};

// The belt velocity is the component-wise median of the foot-centre velocity over the frames
// where a foot is at its lowest (treadmill.h). The median, not the mean: those frames include the
// strike and push-off transitions, where the foot still moves against the belt. The foot centre's
// velocity is the mean of its markers' central differences, each marker used only where it is
// usable on both sides, so a marker dropping out does not jump the centre.
BeltEstimate estimate_belt(const BodyMarkers& body, const LowFeet& low);
BeltEstimate estimate_belt(const BodyMarkers& body);

// Adds -v_belt * (t0_s + f / rate) to the ground coordinates of every marker of every segment
// (feet, pelvis, head), frame f; NaN stays NaN. t0_s is the time of body frame 0 in the file, so
// the belt frame coincides with the lab at the file's first frame whatever range is analysed.
void compensate_belt(const BeltEstimate& belt, double t0_s, BodyMarkers& body);

// Estimate, and compensate when a belt is detected, with a warning that names the take a
// treadmill trial and gives the belt velocity. Takes without a belt are left untouched.
BeltEstimate compensate_treadmill(double t0_s, BodyMarkers& body, const LowFeet& low,
                                  std::vector<std::string>& warnings);
BeltEstimate compensate_treadmill(double t0_s, BodyMarkers& body,
                                  std::vector<std::string>& warnings);

}  // namespace holostep::stance
