// The scenario description a synthetic take is generated from: a rest pose, then timed steps.
#pragma once

#include <string>
#include <vector>

#include "analysis/synth/planar_pose.h"

namespace holostep::synth {

enum class Foot { kLeft, kRight };
inline const char* to_string(Foot f) { return f == Foot::kLeft ? "left" : "right"; }
inline Foot other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

enum class StepKind {
  kStep,   // lift, carry, land: min-jerk position and heading, a lift bump and toe-off/heel-strike
           // pitch
  kPivot,  // the foot turns about a point of its sole (heel or ball) that stays (nearly) put
};

// What a step's target is expressed in. kSupport is the body frame of the stance the step starts
// from (midpoint of the two feet, mean heading), not the lagging pelvis, so a script means the
// same thing whatever the pelvis lag. kInitial is the body frame at rest before the first step,
// which lets a scenario name its end pose directly.
enum class TargetFrame { kWorld, kSupport, kInitial };

enum class PivotPoint { kHeel, kBall };

struct Step {
  Foot foot = Foot::kLeft;
  StepKind kind = StepKind::kStep;
  TargetFrame frame = TargetFrame::kSupport;
  // kStep: the landing pose of the foot (centre of its markers on the ground, heading).
  // kPivot: only target.heading_rad is used (final foot heading in `frame`).
  PlanarPose target;
  PivotPoint pivot = PivotPoint::kHeel;  // kPivot only
  Vec2 pivot_slide_m;           // kPivot only: drift of the pivot point, foot's start frame
  double start_s = 0.0;         // lift-off: the foot's stance ends here
  double swing_s = 0.5;         // lift-off to landing
  double lift_height_m = 0.06;  // apex of the lift bump (pivots: sole clearance)
  double pitch_deg = 12.0;      // toe-off / heel-strike pitch amplitude; 0 = flat foot
};

struct StepScript {
  std::string name;
  PlanarPose pelvis_start;         // world pose of the body at rest (feet side by side under it)
  double stance_width_m = 0.20;    // distance between the two foot centres at rest
  double body_height_m = 1.80;     // scales the head and trunk markers
  double pelvis_lead_in_s = 0.10;  // the pelvis starts shifting this long after a lift-off
  double pelvis_settle_s = 0.30;   // ... and settles this long after the landing
  double final_rest_s = 0.80;      // stillness of everything after the pelvis settles
  std::vector<Step> steps;         // in time order, one foot in the air at a time
};

// Convenience builders for scripts; targets in `frame` (default: the initial body frame).
Step step_to(Foot foot, double start_s, double swing_s, double x_m, double y_m, double heading_deg,
             TargetFrame frame = TargetFrame::kInitial);
Step pivot_on(Foot foot, PivotPoint point, double start_s, double swing_s, double heading_deg,
              TargetFrame frame = TargetFrame::kInitial);

}  // namespace holostep::synth
