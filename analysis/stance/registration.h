// Registration: per frame, each foot's centre and heading on the ground and the pelvis pose, by a
// rigid fit of the calibration marker cloud onto the markers visible in that frame, so one
// occluded marker does not break the frame (the seed tracked 4 markers per foot for this reason).
#pragma once

#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/calibration_pose.h"

namespace holostep::stance {

// One segment's pose per frame in lab ground coordinates (GroundAxes a, b), metres; heading in
// radians counter-clockwise from +a, unwrapped over time. NaN where the segment was not seen.
struct PoseTrack {
  std::vector<double> a, b, heading;
  std::size_t frames() const { return a.size(); }
};

struct RegisteredBody {
  PoseTrack left, right, pelvis;
  double front_yaw = 0.0;  // body front at calibration (lab yaw): heading 0 of the take
  double origin_a = 0.0;   // pelvis ground position at calibration: origin of the take frame
  double origin_b = 0.0;
};

// Fails (false + error naming the frames) when a foot has fewer than two usable markers in some
// frame. A pelvis frame without markers takes the feet's midpoint and mean heading, with a warning.
bool register_body(const BodyMarkers& body, const CalibrationWindow& calibration,
                   RegisteredBody& out, std::vector<std::string>& warnings, std::string& error);

// Heading 0 of the take: the circular mean of both feet's headings over the calibration window.
void set_front_yaw(const CalibrationWindow& calibration, RegisteredBody& body);

// The take's ground origin: the pelvis's mean position over the calibration window.
void set_take_origin(const CalibrationWindow& calibration, RegisteredBody& body);

}  // namespace holostep::stance
