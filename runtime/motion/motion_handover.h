// Handing a character over from one agent to another mid-motion (a re-target: the engine moves
// the character onto the agent of the chained plan at time `now`). The plan's curves and feet are
// the same up to the switch (runtime/planner/retarget_plan.h), but the motion's additions look
// ahead: the weight shift runs toward the next swing's stance, the pelvis height schedule lowers
// up to half a second before a wide stance, and the trunk and head take the heading the curve has
// later; a changed future moves them at `now` (by up to 14.4 mm on the test rig). The new agent
// therefore starts with the old agent's additions minus its own at `now` (value and rate), and
// that difference eases out over MotionSettings::handover_blend_s by a cubic Hermite (C1 at both
// ends): the pose at `now` is the old agent's, its velocity too, and after the blend the new
// plan's own motion. Plain data; a plan started by start_plan has none (blend_s = 0).
#pragma once

#include <glm/vec2.hpp>

namespace holostep::runtime {

// The quantities of the motion layer a handover carries (what depends on the plan's future).
struct LayerValues {
  glm::vec2 sway_m{0.0f, 0.0f};  // the pelvis's horizontal placement (ground frame)
  float height_m = 0.0f;         // the pelvis height before the per-frame reach limits
  float trunk_rad = 0.0f;        // the trunk's yaw lead
  float head_rad = 0.0f;         // the head's yaw lead
};

struct MotionHandover {
  float start_s = 0.0f;  // the agent time of the swap
  float blend_s = 0.0f;  // how long the difference takes to ease out; 0: no handover
  LayerValues offset;    // old agent's layer minus this agent's own, at start_s
  LayerValues rate;      // its time derivative there (per second)
};

// The offset to add to the agent's own layer at t_s: `offset` up to start_s, then the Hermite
// ease to zero with the starting slope `rate`, zero from start_s + blend_s on.
LayerValues handover_offset(const MotionHandover& handover, float t_s);

}  // namespace holostep::runtime
