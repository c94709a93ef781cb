// Planar geometry of two feet on the ground: clearance between their outlines, which side each is
// on, their yaw difference, and the pelvis pose two feet imply. Internal to the planner.
#pragma once

#include <glm/vec2.hpp>

#include "runtime/core/ground_pose.h"
#include "runtime/core/support_pose.h"

namespace holostep::runtime::detail {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kDegPerRad = 180.0f / kPi;

// Unit vector a heading faces (heading 0 faces +y, counter-clockwise positive).
glm::vec2 facing(float heading_rad);
glm::vec2 rotate(glm::vec2 v, float heading_rad);

// The support-pose measures of runtime/core/support_pose.h, in metres: clearance between the two
// foot outlines (negative when they overlap) and how far the right foot lies right of the left
// one across their mean heading (negative when crossed). feet_yaw_rad is the core's.
float feet_gap_m(const GroundPose& left, const GroundPose& right, float length_m, float width_m);
float feet_lateral_m(const GroundPose& left, const GroundPose& right);
using runtime::feet_yaw_rad;

// The pelvis pose whose rest offsets (left_offset, right_offset: each foot in the pelvis frame)
// best fit two feet: heading the mean of the feet's headings less their offsets, position the
// mean of the two implied positions. `near_heading` picks the turn (the result's heading lies
// within pi of it, unwrapped).
GroundPose pelvis_from_feet(const GroundPose& left, const GroundPose& right,
                            const GroundPose& left_offset, const GroundPose& right_offset,
                            float near_heading);

}  // namespace holostep::runtime::detail
