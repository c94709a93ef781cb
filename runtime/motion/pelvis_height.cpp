#include "runtime/motion/pelvis_height.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/foot_motion.h"
#include "runtime/motion/pelvis_motion.h"

namespace holostep::runtime {
namespace {
constexpr float kPi = 3.14159265358979323846f;
}  // namespace

float pelvis_height_limit(const ModelTransform& pelvis, const LegRig& rig,
                          const glm::vec3& ankle_target, float reach) {
  return pelvis_height_limit(pelvis, pelvis.scale * (pelvis.rotation * rig.hip_in_pelvis), rig,
                             ankle_target, reach);
}

float pelvis_height_limit(const ModelTransform& pelvis, const glm::vec3& o, const LegRig& rig,
                          const glm::vec3& ankle_target, float reach) {
  const float dx = pelvis.translation.x + o.x - ankle_target.x;
  const float dz = pelvis.translation.z + o.z - ankle_target.z;
  const float r = reach * (rig.thigh_length_m + rig.shin_length_m);
  const float horizontal2 = dx * dx + dz * dz;
  const float vertical = horizontal2 < r * r ? std::sqrt(r * r - horizontal2) : 0.0f;
  return ankle_target.y - o.y + vertical;
}

void build_height_schedule(const Character& c, const Plan& plan, const PlanTimeline& timeline,
                           const MotionSettings& settings, HeightSchedule* out) {
  HeightSchedule s;
  const float duration = timeline.duration_s;
  const float bh = c.rest_height_m;
  if (!(duration > 0.0f) || !(settings.height_window_s > 0.0f)) {
    *out = s;
    return;
  }
  // Samples at most 1/60 s apart, fewer for a plan longer than the array holds at that rate.
  s.count = kHeightScheduleSamples;
  s.dt_s = duration / static_cast<float>(kHeightScheduleSamples - 1);
  if (s.dt_s < 1.0f / 60.0f) {
    s.count = std::max(2, static_cast<int>(std::ceil(duration * 60.0f)) + 1);
    s.dt_s = duration / static_cast<float>(s.count - 1);
  }
  std::array<float, kHeightScheduleSamples> limit{};
  for (int i = 0; i < s.count; ++i) {
    const float t = std::min(duration, static_cast<float>(i) * s.dt_s);
    const PelvisMotion pm = sample_pelvis(plan, timeline, t, settings, bh);
    const ModelTransform pelvis = compose(ground_placement(pm.swayed), c.pelvis_in_placement);
    float lowest = 1e30f;
    for (int side = 0; side < 2; ++side) {
      const LegRig& rig = c.legs[static_cast<std::size_t>(side)];
      const FootSample foot =
          sample_foot(rig, timeline.feet[static_cast<std::size_t>(side)], t, settings, bh);
      lowest = std::min(lowest, pelvis_height_limit(pelvis, rig, foot.ankle.translation,
                                                    settings.stance_reach_fraction));
    }
    // One blend width below the limit, so that the per-frame smooth minimum against the exact
    // limits (evaluate_pose.cpp) leaves the schedule as it is.
    limit[static_cast<std::size_t>(i)] = lowest - settings.reach_blend_bh * bh;
  }
  // Minimum over the window, then a raised-cosine average over the same window: each output
  // averages minima whose windows all contain its own time, so it never exceeds the limit there.
  const int w = std::max(1, static_cast<int>(std::lround(settings.height_window_s / s.dt_s)));
  std::array<float, kHeightScheduleSamples> lowest{};
  for (int i = 0; i < s.count; ++i) {
    float m = limit[static_cast<std::size_t>(i)];
    for (int k = std::max(0, i - w); k <= std::min(s.count - 1, i + w); ++k) {
      m = std::min(m, limit[static_cast<std::size_t>(k)]);
    }
    lowest[static_cast<std::size_t>(i)] = m;
  }
  for (int i = 0; i < s.count; ++i) {
    float sum = 0.0f;
    float weight = 0.0f;
    for (int k = -w; k <= w; ++k) {
      const int at = std::clamp(i + k, 0, s.count - 1);  // held at the ends (the plan rests)
      const float g =
          0.5f + 0.5f * std::cos(kPi * static_cast<float>(k) / static_cast<float>(w + 1));
      sum += g * lowest[static_cast<std::size_t>(at)];
      weight += g;
    }
    s.limit_m[static_cast<std::size_t>(i)] = sum / weight;
  }
  *out = s;
}

float schedule_at(const HeightSchedule& s, float t_s) {
  if (s.count < 2) return s.count == 1 ? s.limit_m[0] : 1e30f;
  const float f = std::clamp(t_s / s.dt_s, 0.0f, static_cast<float>(s.count - 1));
  const int i = std::min(static_cast<int>(f), s.count - 2);
  const float u = f - static_cast<float>(i);
  const auto at = [&s](int k) {
    return s.limit_m[static_cast<std::size_t>(std::clamp(k, 0, s.count - 1))];
  };
  const float p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  // Catmull-Rom: C1 through every sample.
  const float m1 = 0.5f * (p2 - p0);
  const float m2 = 0.5f * (p3 - p1);
  const float u2 = u * u;
  const float u3 = u2 * u;
  return (2.0f * u3 - 3.0f * u2 + 1.0f) * p1 + (u3 - 2.0f * u2 + u) * m1 +
         (-2.0f * u3 + 3.0f * u2) * p2 + (u3 - u2) * m2;
}

}  // namespace holostep::runtime
