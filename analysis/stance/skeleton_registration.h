// Registration for skeleton captures (BVH): the foot and hip joints are positions of rigid bones,
// so each foot's heading is read off its ankle->toe bone and the pelvis heading off its hip joints
// directly, with no fit of a marker cloud. The marker registration (registration.h) fits a 3D
// rigid body to the ankle, toe and toe end site; those points are nearly collinear (and in some
// rigs the end site coincides with the toe joint), so the fitted roll about the foot's long axis is
// undetermined and swings the projected heading by tens of degrees (docs/validation.md, BVH).
#pragma once

#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/calibration_pose.h"
#include "analysis/stance/registration.h"

namespace holostep::stance {

// True when `label` is one of the skeleton's end sites (a rig's bone-end stub, not a joint).
bool is_end_site(const io::Skeleton& skeleton, const std::string& label);

// Per frame: foot centre = ground projection of the mean of its joints (end sites excluded when
// the foot has a joint besides the ankle), foot heading = yaw of back joint -> mean of the other
// joints; heading 0 = the feet's mean heading over the calibration window (as the marker
// registration); pelvis = mean of its joints, heading = front yaw + the yaw-only (2D) fit of its
// joints' ground projections onto their calibration layout, which stays well posed when the hip
// joints lie on one line; in frames without usable pelvis joints the feet's midpoint and circular
// mean heading stand in (counted in a warning). Fails (false + error) when a foot has no back joint
// or no joint in front of it, or a foot joint is unusable.
bool register_skeleton(const BodyMarkers& body, const io::Skeleton& skeleton,
                       const CalibrationWindow& calibration, RegisteredBody& out,
                       std::string& error, std::vector<std::string>* warnings = nullptr);

}  // namespace holostep::stance
