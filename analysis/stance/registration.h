// Registration: per frame, each foot's centre and heading on the ground and the pelvis pose, by a
// rigid fit of the calibration marker cloud onto the markers visible in that frame, so one
// occluded marker does not break the frame (the seed tracked 4 markers per foot for this reason).
#pragma once

#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/calibration_pose.h"
#include "analysis/stance/take.h"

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

// Registration of a marker take: register_foot_track for each foot (independent of each other, so
// the two may run on two threads), first_foot_error, then register_pelvis (it needs both feet).
// A foot fails when it has no back marker at calibration or fewer than two usable markers in some
// frame (the error names the frames). A pelvis frame without markers takes the feet's midpoint
// and mean heading, with a warning.
struct FootRegistration {
  bool has_heading = true;  // a back marker at calibration
  bool tracked = true;      // >= 2 usable markers in every frame
  std::string error;
};
FootRegistration register_foot_track(const BodyMarkers& body, Foot foot,
                                     const CalibrationWindow& calibration, PoseTrack& out);
// The error to report: a foot without a heading (left first), else a foot lost in
// some frames (left first). False when both feet registered.
bool first_foot_error(const FootRegistration& left, const FootRegistration& right,
                      std::string& error);
// Heading 0 (set_front_yaw), the pelvis track, and the take origin (set_take_origin).
void register_pelvis(const BodyMarkers& body, const CalibrationWindow& calibration,
                     RegisteredBody& out, std::vector<std::string>& warnings);

// Heading 0 of the take: the circular mean of both feet's headings over the calibration window.
void set_front_yaw(const CalibrationWindow& calibration, RegisteredBody& body);

// The take's ground origin: the pelvis's mean position over the calibration window.
void set_take_origin(const CalibrationWindow& calibration, RegisteredBody& body);

}  // namespace holostep::stance
