#include "runtime/planner/plan_assembly.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"
#include "runtime/planner/pelvis_keys.h"

namespace holostep::runtime::detail {
namespace {

// Heel and toe moves closer than this (metres) are a tie (classify_move).
constexpr float kPivotEndTie_m = 1e-5f;

// The last knot is the goal as the caller gave it (composing the local goal back into the world
// would round it).
void end_at_goal(const GroundPose& goal_world, Plan& plan) {
  PelvisKey& last = plan.pelvis.keys[plan.pelvis.key_count - 1];
  last.pose.position = goal_world.position;
  last.pose.heading_rad += wrap_angle(goal_world.heading_rad - last.pose.heading_rad);
}

}  // namespace

StepKind classify_move(const PlannerSettings& settings, float body_height_m, float foot_length_m,
                       const GroundPose& from, const GroundPose& to, const GroundPose& other,
                       Pivot& pivot) {
  pivot = Pivot::kNone;
  const glm::vec2 d = rotate(to.position - from.position, -feet_frame(from, other).heading_rad);
  if (glm::length(d) < settings.pivot_max_move_bh * body_height_m) {
    // Turns about whichever end of the foot moves less.
    const float half = 0.5f * foot_length_m;
    const glm::vec2 heel0 = from.position - half * facing(from.heading_rad);
    const glm::vec2 heel1 = to.position - half * facing(to.heading_rad);
    const glm::vec2 toe0 = from.position + half * facing(from.heading_rad);
    const glm::vec2 toe1 = to.position + half * facing(to.heading_rad);
    // A foot turned about its middle moves both ends alike: within kPivotEndTie_m it is the
    // heel, so the choice never hangs on the C library's last bit (glibc natively, musl in the
    // WebAssembly module: docs/viewer.md, "Same request, same plan").
    pivot = glm::length(heel1 - heel0) <= glm::length(toe1 - toe0) + kPivotEndTie_m ? Pivot::kHeel
                                                                                    : Pivot::kToe;
    return StepKind::kPivot;
  }
  if (std::abs(d.y) >= std::abs(d.x)) return d.y >= 0.0f ? StepKind::kForward : StepKind::kBack;
  return StepKind::kSide;
}

void assemble_plan(const PlanContext& ctx, const MoveSequence& seq, const RestPose& start_world,
                   const GroundPose& goal_world, const HumanLimits& limits,
                   const TimingSource& timing, Plan& plan) {
  const GroundPose& origin = start_world.pelvis;
  plan.body_height_m = ctx.body_height_m;
  plan.start = start_world;
  plan.footprint_count = seq.count;
  float settle_s = 0.0f;
  move_times(ctx, seq, limits, timing, plan, settle_s);

  std::array<GroundPose, kMaxFootprints + 1> pelvis{};
  stance_pelvises(ctx, seq, pelvis);
  // The end is the goal exactly (the fit of the final feet equals it up to rounding), with the
  // heading unwrapped the way the plan turned.
  pelvis[seq.count].position = ctx.goal.position;
  pelvis[seq.count].heading_rad = pelvis[seq.count].heading_rad +
                                  wrap_angle(ctx.goal.heading_rad - pelvis[seq.count].heading_rad);

  std::array<GroundPose, 2> feet = ctx.start;
  for (int j = 0; j < seq.count; ++j) {
    Footprint& fp = plan.footprints[j];
    fp.foot = foot_of_move(seq.first, j);
    const int i = index(fp.foot);
    fp.kind = classify_move(*ctx.settings, ctx.body_height_m, ctx.limits.foot_length_m, feet[i],
                            seq.pose[j], feet[1 - i], fp.pivot);
    fp.pose = compose(origin, seq.pose[j]);
    feet[i] = seq.pose[j];
  }
  for (int j = seq.count; j < kMaxFootprints; ++j) plan.footprints[j] = Footprint{};

  plan.duration_s = seq.count > 0 ? plan.footprints[seq.count - 1].land_s + settle_s : 0.0f;
  plan_pelvis_curve(ctx, seq, pelvis, origin, plan.duration_s, plan);
  if (seq.count > 0) end_at_goal(goal_world, plan);

  plan.final_pose.pelvis = goal_world;
  plan.final_pose.left = compose(origin, ctx.final_pose[0]);
  plan.final_pose.right = compose(origin, ctx.final_pose[1]);
}

}  // namespace holostep::runtime::detail
