// A step script resolved into world-space motion: both foot trajectories and the pelvis, as
// functions of continuous time. Resolving checks the script, so a bad scenario is an error value
// naming the step, never a silently odd take.
#pragma once

#include <utility>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/synth/foot_trajectory.h"
#include "analysis/synth/pelvis_trajectory.h"
#include "analysis/synth/step_script.h"

namespace holostep::synth {

// What a script must respect so that its truth is unambiguous for the stance analysis (whose
// automaton confirms stances after 50/480 s and merges stances closer than 0.07 body heights
// and 10 degrees).
struct ScriptLimits {
  double min_rest_s = 0.6;            // still at the start (before the first lift-off) and end
  double min_double_support_s = 0.1;  // both feet down between two swings
  double min_stance_s = 0.3;          // a foot's stance between two of its own swings
  double min_swing_s = 0.15;
  double max_swing_s = 2.0;
  double micro_max_dist_m = 0.03;  // below both: a micro-adjustment, merged by the analysis
  double micro_max_angle_deg = 5.0;
  double clear_step_dist_bh = 0.09;  // above either: a clear step, kept by the analysis
  double clear_step_angle_deg = 15.0;
  double min_feet_distance_m = 0.12;  // foot centres at every landing
};

struct ResolvedStep {
  Foot foot = Foot::kLeft;
  StepKind kind = StepKind::kStep;
  double start_s = 0.0;
  double end_s = 0.0;
  PlanarPose from;     // world, before
  PlanarPose to;       // world, after
  bool micro = false;  // a micro-adjustment: the stance it lands in is merged into the previous one
};

struct BodyState {
  FootState left;
  FootState right;
  PlanarPose pelvis;  // ground projection of the pelvis markers' centre, pelvis heading
};

class StepMotion {
 public:
  // Errors name the script (ReadError::file), the step ("step 3") and the broken rule.
  static io::Result<StepMotion> resolve(const StepScript& script, const ScriptLimits& limits = {});

  FootState foot(Foot f, double t_s) const { return track(f).at(t_s); }
  PlanarPose pelvis(double t_s) const { return pelvis_.at(t_s); }
  BodyState at(double t_s) const {
    return {foot(Foot::kLeft, t_s), foot(Foot::kRight, t_s), pelvis(t_s)};
  }

  // Whole take: a multiple of 1/20 s so 60, 120, 240 and 480 Hz samplings all end on it.
  double duration_s() const { return duration_s_; }
  const std::vector<ResolvedStep>& steps() const { return steps_; }
  const FootTrajectory& track(Foot f) const { return f == Foot::kLeft ? left_ : right_; }
  const PelvisTrajectory& pelvis_track() const { return pelvis_; }
  const StepScript& script() const { return script_; }

 private:
  StepMotion(StepScript script, PlanarPose left, PlanarPose right)
      : script_(std::move(script)), left_(left), right_(right), pelvis_(script_.pelvis_start) {}

  StepScript script_;
  FootTrajectory left_;
  FootTrajectory right_;
  PelvisTrajectory pelvis_;
  std::vector<ResolvedStep> steps_;
  double duration_s_ = 0.0;
};

// The body frame of two standing feet: midpoint, mean (unwrapped) heading.
PlanarPose support_frame(const PlanarPose& left, const PlanarPose& right);

}  // namespace holostep::synth
