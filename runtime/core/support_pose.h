// The measures of a support pose (two feet on the ground) and of one foot move that the human
// limits bound (docs/planner.md "Human limits"): one definition, used by the planner's limit
// check and by the fit that measures the limits on captured stances (analysis/model
// limits_fit.cpp). Unit-free: positions in metres give metres, in body heights body heights.
#pragma once

#include "runtime/core/ground_pose.h"

namespace holostep::runtime {

// Clearance between two foot outlines: capsules `length` long and `width` wide, centred on each
// reference point along its heading. Negative when they overlap.
float feet_gap(const GroundPose& left, const GroundPose& right, float length, float width);
// How far the right foot's reference point lies right of the left foot's, across the feet's mean
// heading (the body frame). Negative when the feet are crossed; 0 when they face opposite ways
// (no body frame).
float feet_lateral(const GroundPose& left, const GroundPose& right);
// left heading - right heading, wrapped to (-pi, pi]: positive with the toes turned apart,
// negative with them turned in.
float feet_yaw_rad(const GroundPose& left, const GroundPose& right);

// The frame of two feet on the ground: origin at their midpoint, heading their mean heading (the
// frame in which a move's length and width are measured, docs/model-format.md).
GroundPose feet_frame(const GroundPose& a, const GroundPose& b);

// A move of one foot from `from` to `to` while the other stands at `other`, in the frame of both
// feet before the lift: `along` its forward part (negative backward), `across` its part to the
// right of that frame, `turn_rad` the foot's heading change (wrapped, counter-clockwise positive).
struct MoveMeasures {
  float along = 0.0f;
  float across = 0.0f;
  float displacement = 0.0f;  // |(along, across)|
  float turn_rad = 0.0f;
};
MoveMeasures measure_move(const GroundPose& from, const GroundPose& to, const GroundPose& other);

}  // namespace holostep::runtime
