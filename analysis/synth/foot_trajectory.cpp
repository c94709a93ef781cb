#include "analysis/synth/foot_trajectory.h"

#include <cmath>

#include "analysis/synth/min_jerk.h"

namespace holostep::synth {
namespace {

// Pose of the foot whose sole point `pivot_local` sits at `pivot_world` with heading `heading`.
PlanarPose pose_about(Vec2 pivot_world, Vec2 pivot_local, double heading) {
  const Vec2 d = rotate(pivot_local, heading);
  return {pivot_world.x - d.x, pivot_world.y - d.y, heading};
}

Vec2 pivot_world_at(const FootSwing& s, double blend) {
  const Vec2 p0 = [&] {
    const Vec2 d = rotate(s.pivot_local, s.from.heading_rad);
    return Vec2{s.from.x_m + d.x, s.from.y_m + d.y};
  }();
  return {p0.x + s.pivot_slide_world.x * blend, p0.y + s.pivot_slide_world.y * blend};
}

}  // namespace

const FootSwing& FootTrajectory::add_step(double start_s, double end_s, const PlanarPose& target,
                                          double lift_height_m, double pitch_rad) {
  FootSwing s;
  s.kind = StepKind::kStep;
  s.start_s = start_s;
  s.end_s = end_s;
  s.from = last_pose();
  s.to = target;
  s.lift_height_m = lift_height_m;
  s.pitch_rad = pitch_rad;
  swings_.push_back(s);
  return swings_.back();
}

const FootSwing& FootTrajectory::add_pivot(double start_s, double end_s, double target_heading_rad,
                                           Vec2 pivot_local, Vec2 pivot_slide_world,
                                           double lift_height_m) {
  FootSwing s;
  s.kind = StepKind::kPivot;
  s.start_s = start_s;
  s.end_s = end_s;
  s.from = last_pose();
  s.lift_height_m = lift_height_m;
  s.pivot_local = pivot_local;
  s.pivot_slide_world = pivot_slide_world;
  s.to = pose_about(pivot_world_at(s, 1.0), pivot_local, target_heading_rad);
  swings_.push_back(s);
  return swings_.back();
}

FootState swing_state(const FootSwing& s, double u) {
  const double blend = min_jerk(u);
  const double bump = std::sin(kPi * u);
  FootState st;
  st.in_stance = false;
  st.lift_m = s.lift_height_m * bump * bump;
  const double heading = s.from.heading_rad + (s.to.heading_rad - s.from.heading_rad) * blend;
  if (s.kind == StepKind::kPivot) {
    st.ground = pose_about(pivot_world_at(s, blend), s.pivot_local, heading);
    st.pitch_rad = 0.0;
  } else {
    st.ground = {s.from.x_m + (s.to.x_m - s.from.x_m) * blend,
                 s.from.y_m + (s.to.y_m - s.from.y_m) * blend, heading};
    // Toe down while the heel rises, heel down before landing; sin^2 keeps the pitch rate zero
    // at lift-off and landing so the foot leaves and joins its stance without a kink.
    st.pitch_rad = s.pitch_rad * std::sin(2.0 * kPi * u) * bump * bump;
  }
  return st;
}

FootState FootTrajectory::at(double t_s) const {
  PlanarPose stance = rest_;
  for (const FootSwing& s : swings_) {
    if (t_s <= s.start_s) break;
    if (t_s < s.end_s) return swing_state(s, progress(t_s, s.start_s, s.end_s));
    stance = s.to;
  }
  FootState st;
  st.ground = stance;
  return st;
}

}  // namespace holostep::synth
