#include "analysis/synth/step_motion.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace holostep::synth {
namespace {

// Sole points a pivot turns about, in the foot frame (the heel contact and the ball of the foot).
constexpr Vec2 kHeelPoint{0.0, -0.10};
constexpr Vec2 kBallPoint{0.0, 0.06};
// Durations are rounded up to this grid so common capture rates share the last sample time.
constexpr double kDurationGridHz = 20.0;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

io::ReadError script_error(const StepScript& script, std::string where, std::string reason) {
  return io::ReadError{"scenario '" + script.name + "'", std::move(where), std::move(reason)};
}

bool finite_pose(const PlanarPose& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad);
}

}  // namespace

PlanarPose support_frame(const PlanarPose& left, const PlanarPose& right) {
  return {(left.x_m + right.x_m) / 2.0, (left.y_m + right.y_m) / 2.0,
          (left.heading_rad + right.heading_rad) / 2.0};
}

io::Result<StepMotion> StepMotion::resolve(const StepScript& script, const ScriptLimits& limits) {
  if (!finite_pose(script.pelvis_start) || !(script.stance_width_m > 0.0) ||
      !(script.body_height_m > 0.5 && script.body_height_m < 2.5)) {
    return script_error(
        script, "initial pose",
        "needs a finite pelvis pose, stance width > 0 and body height in (0.5, 2.5) m");
  }
  if (!(script.final_rest_s >= limits.min_rest_s) || !(script.pelvis_lead_in_s >= 0.0) ||
      !(script.pelvis_settle_s >= 0.0)) {
    return script_error(script, "timing",
                        "final rest must be >= " + fmt(limits.min_rest_s) +
                            " s and the pelvis lead-in and settle times >= 0");
  }
  const PlanarPose start = script.pelvis_start;
  const double half = script.stance_width_m / 2.0;
  StepMotion m(script, compose(start, {-half, 0.0, 0.0}), compose(start, {half, 0.0, 0.0}));

  double previous_end = -1.0;
  double last_end[2] = {-1.0, -1.0};
  double activity_end = 0.0;
  for (std::size_t i = 0; i < script.steps.size(); ++i) {
    const Step& st = script.steps[i];
    const std::string where = "step " + std::to_string(i + 1);
    const int side = st.foot == Foot::kLeft ? 0 : 1;
    FootTrajectory& mover = st.foot == Foot::kLeft ? m.left_ : m.right_;
    const FootTrajectory& planted = st.foot == Foot::kLeft ? m.right_ : m.left_;

    if (!finite_pose(st.target) || !std::isfinite(st.start_s) || !std::isfinite(st.swing_s) ||
        !std::isfinite(st.lift_height_m) || !std::isfinite(st.pitch_deg) ||
        !std::isfinite(st.pivot_slide_m.x) || !std::isfinite(st.pivot_slide_m.y)) {
      return script_error(script, where, "has a non-finite value");
    }
    if (st.swing_s < limits.min_swing_s || st.swing_s > limits.max_swing_s) {
      return script_error(script, where,
                          "swing of " + fmt(st.swing_s) + " s is outside [" +
                              fmt(limits.min_swing_s) + ", " + fmt(limits.max_swing_s) + "] s");
    }
    if (i == 0 && st.start_s < limits.min_rest_s) {
      return script_error(script, where,
                          "lifts off at " + fmt(st.start_s) + " s; the body must rest for " +
                              fmt(limits.min_rest_s) + " s first");
    }
    if (i > 0 && st.start_s < previous_end + limits.min_double_support_s) {
      return script_error(script, where,
                          "lifts off at " + fmt(st.start_s) + " s, less than " +
                              fmt(limits.min_double_support_s) +
                              " s after the previous landing at " + fmt(previous_end) + " s");
    }
    if (last_end[side] >= 0.0 && st.start_s < last_end[side] + limits.min_stance_s) {
      return script_error(script, where,
                          std::string("the ") + to_string(st.foot) + " foot stands only " +
                              fmt(st.start_s - last_end[side]) + " s; a stance needs " +
                              fmt(limits.min_stance_s) + " s");
    }
    if (st.lift_height_m < 0.0 || st.lift_height_m > 0.3) {
      return script_error(script, where, "lift height must be within [0, 0.3] m");
    }

    const PlanarPose frame = st.frame == TargetFrame::kWorld ? PlanarPose{}
                             : st.frame == TargetFrame::kInitial
                                 ? start
                                 : support_frame(m.left_.last_pose(), m.right_.last_pose());
    const double end_s = st.start_s + st.swing_s;
    const PlanarPose from = mover.last_pose();
    const FootSwing* swing = nullptr;
    if (st.kind == StepKind::kPivot) {
      const Vec2 point = st.pivot == PivotPoint::kHeel ? kHeelPoint : kBallPoint;
      const Vec2 slide = rotate(st.pivot_slide_m, from.heading_rad);
      swing = &mover.add_pivot(st.start_s, end_s, frame.heading_rad + st.target.heading_rad, point,
                               slide, st.lift_height_m);
    } else {
      swing = &mover.add_step(st.start_s, end_s, compose(frame, st.target), st.lift_height_m,
                              deg_to_rad(st.pitch_deg));
    }
    const PlanarPose to = swing->to;

    const double dist = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
    const double turn_deg = std::abs(rad_to_deg(to.heading_rad - from.heading_rad));
    const bool micro = dist < limits.micro_max_dist_m && turn_deg < limits.micro_max_angle_deg;
    const bool clear = dist >= limits.clear_step_dist_bh * script.body_height_m ||
                       turn_deg >= limits.clear_step_angle_deg;
    if (!micro && !clear) {
      return script_error(script, where,
                          "moves the foot " + fmt(dist) + " m and " + fmt(turn_deg) +
                              " deg: ambiguous for the analysis; make it a micro-adjustment (< " +
                              fmt(limits.micro_max_dist_m) + " m and < " +
                              fmt(limits.micro_max_angle_deg) +
                              " deg) or a clear step (>= " + fmt(limits.clear_step_dist_bh) +
                              " body heights or >= " + fmt(limits.clear_step_angle_deg) + " deg)");
    }
    if (turn_deg > 150.0) {
      return script_error(script, where, "turns the foot " + fmt(turn_deg) + " deg (max 150)");
    }
    const PlanarPose other_pose = planted.last_pose();
    const double gap = std::hypot(to.x_m - other_pose.x_m, to.y_m - other_pose.y_m);
    if (gap < limits.min_feet_distance_m) {
      return script_error(script, where,
                          "lands " + fmt(gap) + " m from the other foot (min " +
                              fmt(limits.min_feet_distance_m) + " m)");
    }

    // The support frame moves by half the foot's motion; the pelvis follows it with a lag.
    PelvisRamp ramp;
    ramp.start_s = st.start_s + script.pelvis_lead_in_s;
    ramp.end_s = end_s + script.pelvis_settle_s;
    ramp.delta = {(to.x_m - from.x_m) / 2.0, (to.y_m - from.y_m) / 2.0,
                  (to.heading_rad - from.heading_rad) / 2.0};
    m.pelvis_.add_ramp(ramp);

    m.steps_.push_back({st.foot, st.kind, st.start_s, end_s, from, to, micro});
    previous_end = end_s;
    last_end[side] = end_s;
    activity_end = std::max(activity_end, std::max(end_s, ramp.end_s));
  }
  const double ticks = std::ceil((activity_end + script.final_rest_s) * kDurationGridHz - 1e-9);
  m.duration_s_ =
      std::max(ticks, std::ceil(2.0 * limits.min_rest_s * kDurationGridHz)) / kDurationGridHz;
  return m;
}

}  // namespace holostep::synth
