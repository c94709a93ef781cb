#include "runtime/motion/pelvis_motion.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/foot_motion.h"
#include "runtime/planner/pelvis_curve.h"

namespace holostep::runtime {
namespace {
constexpr float kPi = 3.14159265358979323846f;
}  // namespace

float smooth_ramp(float t, float a, float b) {
  if (!(b > a)) return t >= b ? 1.0f : 0.0f;
  const float u = std::clamp((t - a) / (b - a), 0.0f, 1.0f);
  return u * u * (3.0f - 2.0f * u);
}

PelvisMotion sample_pelvis(const Plan& plan, const PlanTimeline& timeline, float t_s,
                           const MotionSettings& settings, float body_height_m) {
  PelvisMotion m;
  m.trajectory = evaluate_pelvis(plan.pelvis, t_s).pose;
  glm::vec2 sway{0.0f, 0.0f};
  float activity = 0.0f;
  float bob = 0.0f;
  for (int k = 0; k < timeline.window_count; ++k) {
    const SwayWindow& w = timeline.windows[static_cast<std::size_t>(k)];
    if (t_s <= w.rise_begin_s || t_s >= w.fall_end_s) continue;
    const float e = t_s < w.rise_end_s      ? smooth_ramp(t_s, w.rise_begin_s, w.rise_end_s)
                    : t_s <= w.fall_begin_s ? 1.0f
                                            : 1.0f - smooth_ramp(t_s, w.fall_begin_s, w.fall_end_s);
    sway += e * w.sway_m;
    activity += e;
    if (t_s > w.lift_s && t_s < w.land_s) {
      // Highest in mid single support, lowest in double support (inverted pendulum); sin^2 so
      // the vertical velocity is continuous at lift and land.
      const float s = std::sin(kPi * (t_s - w.lift_s) / (w.land_s - w.lift_s));
      bob += s * s;
    }
  }
  m.swayed = {m.trajectory.position + sway, m.trajectory.heading_rad};
  m.height_offset_m = body_height_m * (settings.bob_height_bh * bob -
                                       settings.stepping_crouch_bh * std::min(activity, 1.0f));
  return m;
}

}  // namespace holostep::runtime
