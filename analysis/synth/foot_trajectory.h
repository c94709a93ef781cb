// Motion of one foot as a function of continuous time: exactly fixed poses in stance, analytic
// swings between them, so any sampling rate sees the same curve.
#pragma once

#include <vector>

#include "analysis/synth/planar_pose.h"
#include "analysis/synth/step_script.h"

namespace holostep::synth {

// One swing of a foot, resolved to world coordinates.
struct FootSwing {
  StepKind kind = StepKind::kStep;
  double start_s = 0.0;  // lift-off (last instant of the previous stance)
  double end_s = 0.0;    // landing (first instant of the next stance)
  PlanarPose from;       // stance pose before
  PlanarPose to;         // stance pose after (for a pivot: where the pivot motion ends)
  double lift_height_m = 0.0;
  double pitch_rad = 0.0;  // amplitude; positive = toe down (toe-off), then heel down
  // Pivots: the sole point that stays put, in the foot frame, and its drift in the world.
  Vec2 pivot_local;
  Vec2 pivot_slide_world;
};

struct FootState {
  PlanarPose ground;    // centre of the foot's markers projected on the floor, heading
  double lift_m = 0.0;  // height of the foot frame above the floor
  double pitch_rad = 0.0;
  bool in_stance = true;  // the pose is exactly the stance pose (bit for bit)
};

class FootTrajectory {
 public:
  explicit FootTrajectory(PlanarPose rest) : rest_(rest) {}

  // Builds a swing from the current last stance pose; the caller has checked the timing.
  // For a pivot, `target_heading_rad` is the final heading and the landing pose follows from the
  // pivot point; for a step, `target` is the landing pose.
  const FootSwing& add_step(double start_s, double end_s, const PlanarPose& target,
                            double lift_height_m, double pitch_rad);
  const FootSwing& add_pivot(double start_s, double end_s, double target_heading_rad,
                             Vec2 pivot_local, Vec2 pivot_slide_world, double lift_height_m);

  FootState at(double t_s) const;
  const PlanarPose& last_pose() const { return swings_.empty() ? rest_ : swings_.back().to; }
  const PlanarPose& rest_pose() const { return rest_; }
  const std::vector<FootSwing>& swings() const { return swings_; }

 private:
  PlanarPose rest_;
  std::vector<FootSwing> swings_;
};

// Evaluates a swing at progress u in (0, 1).
FootState swing_state(const FootSwing& swing, double u);

}  // namespace holostep::synth
