#include "runtime/motion/plan_timeline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "runtime/planner/pelvis_curve.h"

namespace holostep::runtime {
namespace {

// A swing shorter than this is a teleport, not a step.
constexpr float kMinSwingS = 0.01f;

bool finite(const GroundPose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.heading_rad);
}

std::string footprint_label(int i) { return "footprint " + std::to_string(i); }

const FootStance& stance_at(const FootTimeline& foot, float t_s) {
  int k = 0;
  while (k + 1 < foot.stance_count &&
         foot.stances[static_cast<std::size_t>(k) + 1].begin_s <= t_s) {
    ++k;
  }
  return foot.stances[static_cast<std::size_t>(k)];
}

}  // namespace

std::string build_timeline(const Plan& plan, const MotionSettings& settings, float body_height_m,
                           PlanTimeline* out) {
  const int n = plan.footprint_count;
  if (n < 0 || n > kMaxFootprints) {
    return "the plan has " + std::to_string(n) + " footprints (0.." +
           std::to_string(kMaxFootprints) + " allowed)";
  }
  if (!finite(plan.start.left) || !finite(plan.start.right) || !finite(plan.start.pelvis)) {
    return "the plan's start pose is not finite";
  }
  if (!std::isfinite(plan.duration_s) || plan.duration_s < 0.0f) {
    return "the plan's duration is not a finite non-negative number";
  }
  if (plan.pelvis.key_count < 1 || plan.pelvis.key_count > kMaxPelvisKeys) {
    return "the plan's pelvis curve has " + std::to_string(plan.pelvis.key_count) + " knots";
  }
  for (int k = 0; k < plan.pelvis.key_count; ++k) {
    const PelvisKey& key = plan.pelvis.keys[static_cast<std::size_t>(k)];
    if (!std::isfinite(key.t_s) || !finite(key.pose) || !std::isfinite(key.velocity_mps.x) ||
        !std::isfinite(key.velocity_mps.y) || !std::isfinite(key.yaw_rate_radps)) {
      return "pelvis knot " + std::to_string(k) + " is not finite";
    }
    if (k > 0 && !(key.t_s > plan.pelvis.keys[static_cast<std::size_t>(k - 1)].t_s)) {
      return "pelvis knot " + std::to_string(k) + " is not later than the one before";
    }
  }
  // Footprints by lift time (stable: equal lifts keep the plan's order).
  std::array<int, kMaxFootprints> order{};
  for (int i = 0; i < n; ++i) {
    const Footprint& f = plan.footprints[static_cast<std::size_t>(i)];
    if (f.foot != Foot::kLeft && f.foot != Foot::kRight) return footprint_label(i) + ": bad foot";
    if (!finite(f.pose) || !std::isfinite(f.lift_s) || !std::isfinite(f.land_s)) {
      return footprint_label(i) + " is not finite";
    }
    if (f.lift_s < 0.0f || !(f.land_s - f.lift_s >= kMinSwingS)) {
      return footprint_label(i) + ": lift_s " + std::to_string(f.lift_s) + " and land_s " +
             std::to_string(f.land_s) + " do not make a swing (lift >= 0, land after lift)";
    }
    if (f.pivot != Pivot::kNone && f.pivot != Pivot::kHeel && f.pivot != Pivot::kToe) {
      return footprint_label(i) + ": unknown pivot";
    }
    order[static_cast<std::size_t>(i)] = i;
  }
  std::stable_sort(order.begin(), order.begin() + n, [&plan](int a, int b) {
    return plan.footprints[static_cast<std::size_t>(a)].lift_s <
           plan.footprints[static_cast<std::size_t>(b)].lift_s;
  });
  // One foot on the ground at all times: each swing starts once the previous one has landed.
  for (int k = 1; k < n; ++k) {
    const Footprint& prev = plan.footprints[static_cast<std::size_t>(order[k - 1])];
    const Footprint& next = plan.footprints[static_cast<std::size_t>(order[k])];
    if (next.lift_s < prev.land_s) {
      return footprint_label(order[k]) + " lifts at " + std::to_string(next.lift_s) + " s before " +
             footprint_label(order[k - 1]) + " lands at " + std::to_string(prev.land_s) +
             " s: both feet would be off the ground";
    }
  }

  PlanTimeline t;
  const float inf = std::numeric_limits<float>::infinity();
  for (int side = 0; side < 2; ++side) {
    FootTimeline& foot = t.feet[static_cast<std::size_t>(side)];
    foot.stance_count = 1;
    foot.stances[0] = {side == 0 ? plan.start.left : plan.start.right, -inf, inf, Pivot::kNone};
  }
  float last_land = 0.0f;
  for (int k = 0; k < n; ++k) {
    const Footprint& f = plan.footprints[static_cast<std::size_t>(order[k])];
    FootTimeline& foot = t.feet[static_cast<std::size_t>(f.foot)];
    FootStance& prev = foot.stances[static_cast<std::size_t>(foot.stance_count - 1)];
    prev.end_s = f.lift_s;
    prev.next_pivot = f.pivot;
    foot.stances[static_cast<std::size_t>(foot.stance_count)] = {f.pose, f.land_s, inf,
                                                                 Pivot::kNone};
    ++foot.stance_count;
    last_land = std::max(last_land, f.land_s);
  }
  t.duration_s = std::max(plan.duration_s, last_land);

  // The weight shift toward each stance foot. Sideways (across the pelvis's heading), the weight
  // goes `sway_fraction` of the way from the feet's midpoint (at the lift) to the stance foot; a
  // plan whose curve already shifts toward it (the planner's does) gets only the rest, never a
  // push back. Forward and back travel is the curve's alone.
  t.swing_count = n;
  const float sway_cap = settings.sway_max_bh * body_height_m;
  const float ramp = std::max(settings.weight_shift_s, 0.0f);
  if (n > 0) {
    const Footprint& first = plan.footprints[static_cast<std::size_t>(order[0])];
    const Footprint& last = plan.footprints[static_cast<std::size_t>(order[n - 1])];
    t.sway_begin_s = std::max(0.0f, first.lift_s - ramp);
    t.sway_end_s = std::min(t.duration_s, last.land_s + ramp);
  }
  for (int k = 0; k < n; ++k) {
    const Footprint& f = plan.footprints[static_cast<std::size_t>(order[k])];
    SwingSway& w = t.swings[static_cast<std::size_t>(k)];
    w.lift_s = f.lift_s;
    w.land_s = f.land_s;
    w.peak_s = 0.5f * (f.lift_s + f.land_s);
    const FootStance& support =
        stance_at(t.feet[static_cast<std::size_t>(other(f.foot))], w.peak_s);
    const FootStance& leaving = stance_at(t.feet[static_cast<std::size_t>(f.foot)], f.lift_s);
    const GroundPose curve = evaluate_pelvis(plan.pelvis, w.peak_s).pose;
    const glm::vec2 right(std::cos(curve.heading_rad), std::sin(curve.heading_rad));
    const glm::vec2 feet_mid = 0.5f * (support.pose.position + leaving.pose.position);
    const float stance_side = glm::dot(support.pose.position - feet_mid, right);
    const float side = stance_side >= 0.0f ? 1.0f : -1.0f;
    const float missing =
        side * (settings.sway_fraction * stance_side - glm::dot(curve.position - feet_mid, right));
    w.sway_m = side * std::clamp(missing, 0.0f, sway_cap) * right;
  }
  *out = t;
  return "";
}

}  // namespace holostep::runtime
