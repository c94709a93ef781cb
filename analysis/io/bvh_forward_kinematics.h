// Forward kinematics for a parsed BVH: world position and rotation of every joint, every frame.
//
// Conventions (the de-facto BVH ones):
// - A joint's local rotation is the product of its rotation channels in the order CHANNELS lists
//   them, R = R_c1 * R_c2 * R_c3 (intrinsic rotations, degrees, right-handed).
// - Its local translation is OFFSET, except that position channels, when present, replace the
//   matching OFFSET component: files with 6 channels on every joint (Bandai) store the full local
//   translation there, and adding OFFSET would count it twice.
// - world = parent_world * Translate(local translation) * R.
#pragma once

#include <array>
#include <cstddef>

#include "analysis/io/bvh_hierarchy.h"
#include "analysis/io/bvh_motion.h"
#include "analysis/io/capture.h"

namespace holostep::io::bvh {

// Unit quaternion, Hamilton convention, stored x, y, z, w like Skeleton::world_rotation.
struct Quat {
  double x = 0, y = 0, z = 0, w = 1;
};

Quat multiply(const Quat& a, const Quat& b);
std::array<double, 3> rotate(const Quat& q, const std::array<double, 3>& v);
// Rotation of `degrees` about the x (0), y (1) or z (2) axis.
Quat axis_rotation(int axis, double degrees);

// Fills joint_names, parents, offsets (scaled), end_sites, world_position (scaled) and
// world_rotation of `out` for all motion frames. Positions are multiplied by metres_per_unit.
// `needed` (one flag per joint; empty: all) limits the world poses computed to those joints,
// which must include every ancestor of a needed joint; the others stay zero.
void forward_kinematics(const Hierarchy& hierarchy, const Motion& motion, double metres_per_unit,
                        Skeleton& out, const std::vector<char>& needed = {});

}  // namespace holostep::io::bvh
