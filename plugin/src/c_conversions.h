// Runtime values <-> the plain structs of holostep.h. The C structs have their own fixed layout
// (checked in c_conversions.cpp), so every value is copied field by field, never reinterpreted.
#pragma once

#include <cstddef>
#include <string>

#include "holostep/holostep.h"
#include "runtime/core/ground_pose.h"
#include "runtime/motion/transform.h"
#include "runtime/planner/obstacles.h"
#include "runtime/planner/plan.h"

namespace holostep::plugin {

holostep_ground_pose to_c(const runtime::GroundPose& p);
holostep_rest_pose to_c(const runtime::RestPose& p);
holostep_footprint to_c(const runtime::Footprint& f);
holostep_joint_transform to_c(const runtime::JointTransform& t);
// Column-major 4x4 of a model-space similarity into m[0..16).
void to_c_matrix(const runtime::ModelTransform& t, float* m);

runtime::GroundPose from_c(const holostep_ground_pose& p);
runtime::RestPose from_c(const holostep_rest_pose& p);
// The caller's obstacles, each member it uses checked (shape and vertex count in range, numbers
// finite: HOLOSTEP_ERROR_INVALID_ARGUMENT / _NON_FINITE naming "obstacles[i].member"); the
// geometry (a negative radius, crossing edges) is the planner's to refuse.
runtime::ObstacleSet obstacles_from_c(const holostep_obstacle* obstacles, std::size_t count);

// Fails with HOLOSTEP_ERROR_NON_FINITE naming `name`.x_m / .y_m / .heading_rad.
void require_finite(const holostep_ground_pose& p, const std::string& name);

}  // namespace holostep::plugin
