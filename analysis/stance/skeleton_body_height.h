// Body height of a skeleton capture (BVH) from its leg bones. A rig's bone lengths are constants
// of the file, so the estimate depends neither on the pose at calibration (several BVH takes start
// mid-stride) nor on end sites, which are rig stubs: Bandai's Head_End coincides with the Head
// joint, so "highest head point" read a head joint (~0.9 body height) as the top of the head.
// Thigh + shank = 0.245 + 0.246 = 0.491 body height (Winter, "Biomechanics and Motor Control of
// Human Movement", segment lengths as fractions of height).
#pragma once

#include "analysis/io/capture.h"
#include "analysis/stance/body_height.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

inline constexpr double kLegPerBodyHeight = 0.491;

// The user's height when given; else the mean over both legs of |ankle offset| + |knee offset|
// (the ankle = each foot's back joint) / 0.491. metres = 0 with the reason when the legs are
// missing or the result is implausible (outside 0.5-2.5 m).
BodyHeight skeleton_body_height(const BodyMarkers& body, const io::Skeleton& skeleton,
                                const BodyHeightSettings& settings);

}  // namespace holostep::stance
