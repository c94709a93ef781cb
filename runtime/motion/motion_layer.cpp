#include "runtime/motion/motion_layer.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/pelvis_height.h"

namespace holostep::runtime {
namespace {

// Smooth minimum never above min(a, b) (polynomial, width k): C1, equal to min(a, b) once the
// two differ by more than k.
float smooth_min(float a, float b, float k) {
  if (!(k > 0.0f)) return std::min(a, b);
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - 0.25f * h * h * k;
}

float clamped_time(const MotionAgent& a, float t_s) {
  return std::isfinite(t_s) ? std::clamp(t_s, 0.0f, a.timeline.duration_s) : 0.0f;
}

// The layer's quantities that a handover carries, as the agent shows them at t_s.
LayerValues layer_values(const Character& c, const MotionAgent& a, float t_s) {
  const MotionLayer l = sample_motion_layer(c, a, clamped_time(a, t_s));
  return {l.pelvis.swayed.position, l.nominal_height_m, l.lead.trunk_rad, l.lead.head_rad};
}

LayerValues difference(const LayerValues& a, const LayerValues& b) {
  return {a.sway_m - b.sway_m, a.height_m - b.height_m, a.trunk_rad - b.trunk_rad,
          a.head_rad - b.head_rad};
}

}  // namespace

MotionLayer sample_motion_layer(const Character& c, const MotionAgent& a, float t_s) {
  const MotionSettings& settings = a.settings;
  const float bh = c.rest_height_m;
  MotionLayer l;
  l.pelvis = sample_pelvis(*a.plan, a.timeline, t_s, settings, bh);
  // The nominal height under the plan's smooth schedule (the exact limits come after, in the pose
  // job: they depend on the feet and the pelvis's placement only).
  float height = c.pelvis_in_placement.translation.y + l.pelvis.height_offset_m;
  if (a.height.count > 0) {
    height = smooth_min(height, schedule_at(a.height, t_s), settings.reach_blend_bh * bh);
  }
  l.nominal_height_m = height;
  l.lead = sample_yaw_lead(*a.plan, t_s, l.pelvis.trajectory.heading_rad, settings);
  if (a.handover.blend_s > 0.0f) {
    const LayerValues o = handover_offset(a.handover, t_s);
    l.pelvis.swayed.position += o.sway_m;
    l.nominal_height_m += o.height_m;
    l.lead.trunk_rad += o.trunk_rad;
    l.lead.head_rad += o.head_rad;
  }
  return l;
}

std::string hand_over(const Character& c, const MotionAgent& from, float now_s, MotionAgent* to) {
  if (to == nullptr) return "no agent to hand over to";
  if (from.plan == nullptr || to->plan == nullptr) return "an agent has no plan";
  if (!std::isfinite(now_s)) return "now_s is not finite";
  to->handover = {};
  // Value and rate of the difference at now_s (a central difference, one-sided at t = 0; both
  // layers are C1, so 2 ms is well inside float precision for metre-sized values).
  constexpr float kRateStepS = 2e-3f;
  const float t0 = std::max(now_s, 0.0f);
  const float ta = std::max(t0 - kRateStepS, 0.0f);
  const float tb = t0 + kRateStepS;
  const LayerValues at = difference(layer_values(c, from, t0), layer_values(c, *to, t0));
  const LayerValues before = difference(layer_values(c, from, ta), layer_values(c, *to, ta));
  const LayerValues after = difference(layer_values(c, from, tb), layer_values(c, *to, tb));
  const float inv = 1.0f / (tb - ta);
  MotionHandover h;
  h.start_s = t0;
  h.blend_s = std::max(to->settings.handover_blend_s, 0.0f);
  h.offset = at;
  h.rate = {(after.sway_m - before.sway_m) * inv, (after.height_m - before.height_m) * inv,
            (after.trunk_rad - before.trunk_rad) * inv, (after.head_rad - before.head_rad) * inv};
  to->handover = h;
  to->time_s = now_s;
  return "";
}

}  // namespace holostep::runtime
