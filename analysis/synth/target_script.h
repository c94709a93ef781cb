// A step script that reaches a requested target: the goal pelvis (dx, dy in the initial body
// frame, metres; re-orientation gamma) in a given number of foot moves, starting with a given
// foot. It is how a synthetic corpus covers the seed's design (many targets and turns, each
// with a known starting foot and step count) without a hand-written scenario per target.
//
// The rule: the pelvis goes straight from start to goal while turning evenly (the seed's
// "shortest path"); move k of n (feet alternating from `first_foot`) sets its foot beside the
// pelvis pose at a fraction t_k of the way, its heading that pose's, and the last move of each
// foot sets it beside the goal. Two gaits place the fractions:
//   walk:  t_k = k / (n - 1) (the feet pass each other: forward, back, turning);
//   pairs: t_k = ceil(k / 2) / (n / 2), n even (the second foot joins the first: side steps).
// StepMotion::resolve then refuses what a person could not do (a foot turned more than 150
// degrees at once, feet landing too close, a move too small to be a clear step): the caller
// tries another move count or gait.
#pragma once

#include <string>

#include "analysis/synth/step_script.h"

namespace holostep::synth {

enum class TargetGait { kWalk, kPairs };

struct TargetRequest {
  double dx_m = 0.0;  // goal pelvis in the initial body frame: x right, y forward
  double dy_m = 0.0;
  double gamma_deg = 0.0;  // counter-clockwise (a left turn is positive)
  Foot first_foot = Foot::kLeft;
  int moves = 2;  // foot moves, >= 2: the take's step count
  TargetGait gait = TargetGait::kWalk;
  double first_lift_s = 0.8;  // rest before the first lift-off
  double swing_s = 0.5;
  double step_period_s = 0.65;  // lift-off to the next lift-off
  PlanarPose pelvis_start;      // where in the lab the body starts (any pose)
};

// The script, named "target(dx,dy,gamma)"; `moves` below 2 is clamped to 2, an odd count with
// kPairs rounded up.
StepScript target_script(const TargetRequest& request);

// "dx,dy,gamma" (metres, metres, degrees) -> request fields; false when it is not three numbers.
bool parse_target(const std::string& text, TargetRequest& request);

}  // namespace holostep::synth
