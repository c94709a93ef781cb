// What a caller asks the planner: where the character stands, where its pelvis must end, and the
// options (docs/planner.md). Plain values: a request can be built, copied and stored anywhere.
//
// Frame: the caller's ground frame (the take frame of the CLI): metres, x to the right, y
// forward, heading counter-clockwise from +y in radians (a left turn is positive).
#pragma once

#include <cstdint>

#include "runtime/core/ground_pose.h"
#include "runtime/core/stepping_types.h"
#include "runtime/planner/obstacles.h"
#include "runtime/planner/plan.h"

namespace holostep::runtime {

enum class FootOption : std::uint8_t { kAuto = 0, kLeft = 1, kRight = 2 };
enum class StrategyOption : std::uint8_t { kAuto = 0, kLineOfSight = 1, kShortestPath = 2 };
// kAuto: the model's exemplars where one is near the request, the rule-based placement elsewhere;
// kRule: the rule-based placement only (the model still makes the choices).
enum class PlacementOption : std::uint8_t { kAuto = 0, kRule = 1 };
// How `PlanRequest::goal` is given: in the frame of the start pelvis (x right, y forward of the
// character at the start, heading relative to its start heading), or in the world frame.
enum class GoalFrame : std::uint8_t { kStartPelvis = 0, kWorld = 1 };

inline constexpr int kAutoStepCount = -1;
// The subject sub-model to use (runtime/model/model_queries.h find_subject), or the population.
inline constexpr int kPopulationSubject = -1;

struct PlanOptions {
  FootOption starting_foot = FootOption::kAuto;
  int step_count = kAutoStepCount;  // kAutoStepCount, or a forced count 0 .. kMaxFootprints
  StrategyOption strategy = StrategyOption::kAuto;
  PlacementOption placement = PlacementOption::kAuto;
  int subject = kPopulationSubject;  // a subject index of the model, or kPopulationSubject
  std::uint64_t seed = 0;
  // 0: the most likely choices and median timing; 1: every choice and duration drawn from the
  // model's distributions (a crowd with one seed each shows the model's probabilities).
  float variability = 0.0f;
};

struct PlanRequest {
  // Pelvis and both feet at rest, world frame. A foot's pose is its reference point (the ground
  // projection of the midpoint between ankle and ball) and the yaw of ankle -> ball.
  RestPose start;
  float body_height_m = 1.75f;
  GroundPose goal;  // pelvis at the end, in `goal_frame`
  GoalFrame goal_frame = GoalFrame::kStartPelvis;
  PlanOptions options;
  // On the ground in the same frame as `start`; the plan keeps `clearances` from each
  // (docs/planner.md, "Obstacles"). None: the plan of an empty floor.
  ObstacleSet obstacles;
  ObstacleClearances clearances;
};

}  // namespace holostep::runtime
