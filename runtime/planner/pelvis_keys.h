// The knots of a plan's pelvis curve (plan.h), built from the stance pelvises the feet imply and
// the moves' times, so that the pelvis moves like a person's: no velocity step anywhere, and
// accelerations of the order people show (docs/planner.md, "Pelvis curve"). Internal to the
// planner; plan_assembly.cpp calls it once the footprints are timed.
#pragma once

#include <array>

#include "runtime/core/ground_pose.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

// What the pelvis curve is built from, all in the start pelvis frame (metres, radians).
struct PelvisKeyInput {
  int count = 0;  // moves
  // stance[j]: the pelvis the feet imply before move j (stance[0] the start, stance[count] the
  // goal), heading unwrapped along the plan.
  std::array<GroundPose, kMaxFootprints + 1> stance{};
  // The weight shift of move j at its fullest: the pelvis's offset toward the stance foot.
  std::array<glm::vec2, kMaxFootprints> shift{};
  std::array<float, kMaxFootprints> lift_s{};
  std::array<float, kMaxFootprints> land_s{};
  float duration_s = 0.0f;
};

// The two parts the curve is the sum of (each C1, each exactly a piecewise cubic):
//  * progression: through stance[0] at t = 0 (at rest), stance[j + 1] at the middle of the double
//    support after move j, and stance[count] at the end (at rest), with monotone
//    (Fritsch-Butland) slopes: it never overshoots a stance;
//  * weight shift: shift[j] at the middle of move j's swing (at rest there: the pelvis is at its
//    farthest over the stance foot), smoothstep between consecutive swings, from zero at t = 0 and
//    back to zero at the end.
// Knots: t = 0, every mid-swing, every mid-double-support, the end (2 count + 1 <= kMaxPelvisKeys),
// each with the sum's value and slope, so the plan's Hermite curve is the sum exactly. `origin` is
// the start pelvis in the world. With no move: one knot at rest.
void build_pelvis_keys(const PelvisKeyInput& in, const GroundPose& origin, PelvisCurve& out);

// The plan's curve: the inputs above from the chosen moves (the weight shift of move j is
// `weight_shift_fraction` of the way from stance pelvis j toward the stance foot, across the
// pelvis's front only) and the footprints' times already in `plan`.
void plan_pelvis_curve(const PlanContext& ctx, const MoveSequence& seq,
                       const std::array<GroundPose, kMaxFootprints + 1>& pelvis,
                       const GroundPose& origin, float duration_s, Plan& plan);

}  // namespace holostep::runtime::detail
