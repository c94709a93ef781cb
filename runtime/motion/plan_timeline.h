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

// The pelvis sways toward the stance foot while the other foot swings: ramps in over
// [rise_begin_s, rise_end_s] (normally ending at lift_s), holds, ramps out over
// [fall_begin_s, fall_end_s] (normally starting at land_s). When the plan leaves (almost) no
// double support, neighbouring ramps cross-fade around the hand-over instead of jumping.
struct SwayWindow {
  float rise_begin_s = 0.0f;
  float rise_end_s = 0.0f;
  float lift_s = 0.0f;
  float land_s = 0.0f;
  float fall_begin_s = 0.0f;
  float fall_end_s = 0.0f;
  glm::vec2 sway_m{0.0f, 0.0f};  // offset of the pelvis at full weight shift (plan ground frame)
};

struct PlanTimeline {
  std::array<FootTimeline, 2> feet{};  // index = Foot value
  int window_count = 0;
  std::array<SwayWindow, kMaxFootprints> windows{};
  float duration_s = 0.0f;  // plan duration (at least the last land_s)
};

// Checks `plan` (finite values, lift before land, a foot's moves in sequence, never both feet in
// the air) and fills `out`. `body_height_m` scales the sway cap. Returns "" or the reason.
std::string build_timeline(const Plan& plan, const MotionSettings& settings, float body_height_m,
                           PlanTimeline* out);

}  // namespace holostep::runtime
