#include "runtime/motion/foot_motion.h"

#include <algorithm>
#include <cmath>

namespace holostep::runtime {
namespace {
constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
}  // namespace

float min_jerk(float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  return u * u * u * (10.0f + u * (-15.0f + 6.0f * u));
}

float smooth_bump(float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  const float v = u * (1.0f - u);
  return 64.0f * v * v * v;
}

FootSample sample_foot(const LegRig& rig, const FootTimeline& foot, float t_s,
                       const MotionSettings& settings, float body_height_m) {
  // The stance that began last (the start stance begins at -infinity).
  int k = 0;
  while (k + 1 < foot.stance_count &&
         foot.stances[static_cast<std::size_t>(k) + 1].begin_s <= t_s) {
    ++k;
  }
  const FootStance& from = foot.stances[static_cast<std::size_t>(k)];
  FootSample s;
  if (!(t_s > from.end_s) || k + 1 >= foot.stance_count) {
    // Pinned: the rest foot carried rigidly to the planned reference point and heading.
    s.ankle = compose(ground_placement(from.pose), rig.ankle_in_placement);
    s.yaw_rad = from.pose.heading_rad;
    s.stance = true;
    return s;
  }
  const FootStance& to = foot.stances[static_cast<std::size_t>(k) + 1];
  const float u = (t_s - from.end_s) / (to.begin_s - from.end_s);
  const float progress = min_jerk(u);
  const float turn = wrap_angle(to.pose.heading_rad - from.pose.heading_rad);
  const float yaw = from.pose.heading_rad + progress * turn;
  s.yaw_rad = yaw;
  if (from.next_pivot == Pivot::kNone) {
    const glm::vec2 p = from.pose.position + progress * (to.pose.position - from.pose.position);
    const float lift = settings.swing_height_bh * body_height_m * smooth_bump(u);
    s.ankle = compose(ground_placement({p, yaw}, lift), rig.ankle_in_placement);
    return s;
  }
  // Pivot: the heel (or toe) ground point travels from its old to its new place while the foot
  // turns about it, the other end raised a little (toes up on the heel, heel up on the toe).
  const bool heel = from.next_pivot == Pivot::kHeel;
  const glm::vec3 c = heel ? rig.heel_in_placement : rig.toe_in_placement;
  const GroundPose c_local{{-c.x, c.z}, 0.0f};
  const glm::vec2 c0 = compose(from.pose, c_local).position;
  const glm::vec2 c1 = compose(to.pose, c_local).position;
  const glm::vec2 p = c0 + progress * (c1 - c0);
  const float pitch = (heel ? -1.0f : 1.0f) * settings.pivot_pitch_deg * kDegToRad * smooth_bump(u);
  const ModelTransform about_pivot{glm::angleAxis(pitch, glm::vec3(1.0f, 0.0f, 0.0f)),
                                   glm::vec3(0.0f), 1.0f};
  const ModelTransform to_pivot{glm::quat(1.0f, 0.0f, 0.0f, 0.0f), -c, 1.0f};
  s.ankle = compose(compose(ground_placement({p, yaw}), about_pivot),
                    compose(to_pivot, rig.ankle_in_placement));
  return s;
}

}  // namespace holostep::runtime
