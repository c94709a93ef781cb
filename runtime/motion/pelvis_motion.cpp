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
  const int n = timeline.swing_count;
  glm::vec2 sway{0.0f, 0.0f};
  float bob = 0.0f;
  float crouch = 0.0f;
  if (n > 0 && t_s > timeline.sway_begin_s && t_s < timeline.sway_end_s) {
    const SwingSway* w = timeline.swings.data();
    // The span of the weight shift t falls in: [begin, first peak], [peak k, peak k + 1] or
    // [last peak, end], each a smoothstep between rest points.
    if (t_s <= w[0].peak_s) {
      sway = smooth_ramp(t_s, timeline.sway_begin_s, w[0].peak_s) * w[0].sway_m;
    } else if (t_s >= w[n - 1].peak_s) {
      sway = (1.0f - smooth_ramp(t_s, w[n - 1].peak_s, timeline.sway_end_s)) * w[n - 1].sway_m;
    } else {
      int k = 0;
      while (k + 2 < n && w[k + 1].peak_s <= t_s) ++k;
      const float e = smooth_ramp(t_s, w[k].peak_s, w[k + 1].peak_s);
      sway = w[k].sway_m + e * (w[k + 1].sway_m - w[k].sway_m);
    }
    // The knees soften before the first lift and straighten after the last land, once.
    crouch = t_s < w[0].lift_s ? smooth_ramp(t_s, timeline.sway_begin_s, w[0].lift_s)
             : t_s <= w[n - 1].land_s
                 ? 1.0f
                 : 1.0f - smooth_ramp(t_s, w[n - 1].land_s, timeline.sway_end_s);
    for (int k = 0; k < n; ++k) {
      if (t_s > w[k].lift_s && t_s < w[k].land_s) {
        // Highest in mid single support, lowest in double support (inverted pendulum); sin^2
        // so the vertical velocity is continuous at lift and land.
        const float s = std::sin(kPi * (t_s - w[k].lift_s) / (w[k].land_s - w[k].lift_s));
        bob = s * s;
        break;
      }
    }
  }
  m.swayed = {m.trajectory.position + sway, m.trajectory.heading_rad};
  m.height_offset_m =
      body_height_m * (settings.bob_height_bh * bob - settings.stepping_crouch_bh * crouch);
  return m;
}

}  // namespace holostep::runtime
