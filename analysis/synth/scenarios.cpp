#include "analysis/synth/scenarios.h"

namespace holostep::synth {
namespace {

using F = Foot;

// Targets are in the initial body frame (x right, y forward, heading counter-clockwise from
// forward, degrees); a foot at rest stands 0.1 m either side of the body centre. Every scenario
// starts somewhere else in the lab, facing somewhere else, so lab-frame slips show up.

StepScript turn135_left50() {
  StepScript s;
  s.name = "turn135-left50";
  s.pelvis_start = {0.35, -0.20, deg_to_rad(30.0)};
  // End: body 0.5 m to the left, facing 135 deg to the left (feet at -0.5 +- R(135)(0.1, 0)).
  s.steps = {step_to(F::kLeft, 0.80, 0.50, -0.29, -0.09, 70.0),
             step_to(F::kRight, 1.45, 0.55, -0.21, 0.09, 65.0),
             step_to(F::kLeft, 2.15, 0.45, -0.5 + 0.0707107, -0.0707107, 135.0),
             step_to(F::kRight, 2.75, 0.55, -0.5 - 0.0707107, 0.0707107, 135.0)};
  return s;
}

StepScript side_step_right() {
  StepScript s;
  s.name = "side-step-right";
  s.pelvis_start = {-0.40, 0.60, deg_to_rad(-90.0)};
  s.steps = {step_to(F::kRight, 0.70, 0.50, 0.40, 0.0, 0.0),
             step_to(F::kLeft, 1.40, 0.50, 0.20, 0.0, 0.0)};
  return s;
}

StepScript back_step() {
  StepScript s;
  s.name = "back-step";
  s.pelvis_start = {0.10, 0.25, deg_to_rad(180.0)};
  s.steps = {step_to(F::kLeft, 0.90, 0.50, -0.10, -0.30, 0.0),
             step_to(F::kRight, 1.60, 0.55, 0.10, -0.55, 0.0),
             step_to(F::kLeft, 2.35, 0.50, -0.10, -0.55, 0.0)};
  return s;
}

StepScript pivot_turn_180() {
  StepScript s;
  s.name = "pivot-turn-180";
  s.pelvis_start = {-0.15, -0.35, deg_to_rad(45.0)};
  // Right heel pivot to face right, left foot brought round, right ball pivot to face back,
  // left foot closes: a half turn to the right on the spot.
  s.steps = {pivot_on(F::kRight, PivotPoint::kHeel, 0.80, 0.45, -90.0),
             step_to(F::kLeft, 1.40, 0.55, 0.22, 0.16, -90.0),
             pivot_on(F::kRight, PivotPoint::kBall, 2.15, 0.45, -180.0),
             step_to(F::kLeft, 2.75, 0.55, 0.48, -0.04, -180.0)};
  return s;
}

StepScript forward_3_steps() {
  StepScript s;
  s.name = "forward-3-steps";
  s.pelvis_start = {0.0, 0.0, 0.0};
  s.steps = {step_to(F::kRight, 0.75, 0.50, 0.10, 0.30, 0.0),
             step_to(F::kLeft, 1.40, 0.55, -0.10, 0.65, 0.0),
             step_to(F::kRight, 2.10, 0.50, 0.10, 0.65, 0.0)};
  return s;
}

StepScript micro_adjust_end() {
  StepScript s;
  s.name = "micro-adjust-end";
  s.pelvis_start = {0.50, 0.10, deg_to_rad(-120.0)};
  s.steps = {step_to(F::kLeft, 0.80, 0.50, -0.20, 0.30, 25.0),
             step_to(F::kRight, 1.45, 0.55, 0.02, 0.40, 25.0),
             // The shuffle: 2 cm and 4 deg, a quick low slide the analysis must merge away.
             step_to(F::kLeft, 2.40, 0.22, -0.20 + 0.0, 0.30 + 0.02, 29.0)};
  s.steps.back().lift_height_m = 0.01;
  s.steps.back().pitch_deg = 0.0;
  return s;
}

struct Entry {
  ScenarioInfo info;
  StepScript (*make)();
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> kEntries = {
      {{"turn135-left50", "4 steps, left first: end 0.5 m to the left, turned 135 deg left"},
       turn135_left50},
      {{"side-step-right", "2 steps, right first: 0.3 m side step to the right"}, side_step_right},
      {{"back-step", "3 steps, left first: 0.55 m backwards"}, back_step},
      {{"pivot-turn-180", "4 steps, right first: half turn right with a heel and a ball pivot"},
       pivot_turn_180},
      {{"forward-3-steps", "3 steps, right first: 0.65 m forwards"}, forward_3_steps},
      {{"micro-adjust-end", "2 steps, left first, then a 2 cm / 4 deg left-foot shuffle (merged)"},
       micro_adjust_end},
  };
  return kEntries;
}

}  // namespace

const std::vector<ScenarioInfo>& scenario_list() {
  static const std::vector<ScenarioInfo> kList = [] {
    std::vector<ScenarioInfo> list;
    for (const Entry& e : entries()) list.push_back(e.info);
    return list;
  }();
  return kList;
}

io::Result<StepScript> make_scenario(const std::string& name) {
  for (const Entry& e : entries()) {
    if (e.info.name == name) return e.make();
  }
  std::string known;
  for (const Entry& e : entries()) known += (known.empty() ? "" : ", ") + e.info.name;
  return io::ReadError{"scenario '" + name + "'", "", "unknown scenario; known: " + known};
}

}  // namespace holostep::synth
