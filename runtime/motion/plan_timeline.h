// A plan as the pose evaluation reads it: per foot, its stances in time order (the start stance,
// then one per footprint) and the swings between them; and the windows of the weight shift
// toward each stance foot. Built once when an agent starts a plan (no allocation), so that a
// frame only scans a few fixed arrays.
#pragma once

#include <array>
#include <string>

#include <glm/vec2.hpp>

#include "runtime/motion/motion_settings.h"
#include "runtime/planner/plan.h"

namespace holostep::runtime {

// One stance of a foot, and the swing that ends it (if the foot moves again).
struct FootStance {
  GroundPose pose;                  // the foot's reference point and heading (plan ground frame)
  float begin_s = 0.0f;             // land_s of its footprint (the start stance: -infinity)
  float end_s = 0.0f;               // lift_s of the next footprint of this foot, or +infinity
  Pivot next_pivot = Pivot::kNone;  // how the swing after this stance moves
};
struct FootTimeline {
  int stance_count = 0;
  std::array<FootStance, kMaxFootprints + 1> stances{};
};

// The weight shift the motion adds to the plan's curve, per swing: at its fullest (`sway_m`) in
// the middle of the swing, where the pelvis is farthest over the stance foot and at rest
// sideways. Between consecutive swings it moves by smoothstep (C1, no velocity step at any lift or
// land); it rises from zero at PlanTimeline::sway_begin_s and falls back to zero at sway_end_s.
struct SwingSway {
  float lift_s = 0.0f;
  float land_s = 0.0f;
  float peak_s = 0.0f;           // middle of the swing
  glm::vec2 sway_m{0.0f, 0.0f};  // offset of the pelvis at the peak (plan ground frame)
};

struct PlanTimeline {
  std::array<FootTimeline, 2> feet{};  // index = Foot value
  int swing_count = 0;                 // swings in lift order
  std::array<SwingSway, kMaxFootprints> swings{};
  // The stepping (the sway and the knees' crouch) begins `weight_shift_s` before the first lift
  // (at t = 0 at the earliest) and ends as long after the last land (at the end at the latest).
  float sway_begin_s = 0.0f;
  float sway_end_s = 0.0f;
  float duration_s = 0.0f;  // plan duration (at least the last land_s)
};

// Checks `plan` (finite values, lift before land, a foot's moves in sequence, never both feet in
// the air) and fills `out`. `body_height_m` scales the sway cap. Returns "" or the reason.
std::string build_timeline(const Plan& plan, const MotionSettings& settings, float body_height_m,
                           PlanTimeline* out);

}  // namespace holostep::runtime
