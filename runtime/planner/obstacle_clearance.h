// Whether a plan keeps clear of obstacles (docs/planner.md, "Obstacles"): pure functions of the
// footprints, the swing segments and the pelvis path, so that any plan can be checked however it
// was made (a plan from rest, or one that starts mid-step). No allocation.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>

#include "runtime/core/ground_pose.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/obstacle_geometry.h"
#include "runtime/planner/obstacles.h"
#include "runtime/planner/plan.h"

namespace holostep::runtime {

enum class ClearancePart : std::uint8_t { kNone = 0, kFootprint = 1, kSwing = 2, kPelvis = 3 };
// "footprint", "swing", "pelvis" ("" for kNone).
const char* to_string(ClearancePart part);

// What one obstacle asks of each part of a plan, metres: the clearances (ObstacleClearances in
// body heights; a footprint at least half a foot length), each lowered to what the start itself
// keeps less start_slack_m when the start stands nearer (the plan never comes nearer than that).
struct ObstacleMargins {
  float footprint_m = 0.0f;
  float swing_m = 0.0f;
  float pelvis_m = 0.0f;
};
// The millimetre a start that stands nearer than a clearance keeps: the start's own distance
// less this is what the plan must keep, so the pelvis curve leaving the start can be shown clear.
inline constexpr float kStartSlack_m = 0.001f;

// Distances of the start from one obstacle: both feet's reference points and the pelvis.
struct StartDistances {
  float feet_m = 0.0f;  // the nearer foot
  float pelvis_m = 0.0f;
};
StartDistances start_distances(const Obstacle& obstacle, const RestPose& start);

ObstacleMargins obstacle_margins(const StartDistances& start, const ObstacleClearances& clearances,
                                 float body_height_m, float foot_length_m);

// An obstacle set ready for checks in one frame: each obstacle in that frame with its margins
// and bounding circle. `pad_m` is added to every margin when checking (the planner keeps 0.1 mm
// inside, so that a check in another frame or in double precision still passes).
struct PreparedObstacles {
  int count = 0;
  std::array<Obstacle, kMaxObstacles> items{};
  std::array<ObstacleMargins, kMaxObstacles> margins{};
  std::array<BoundingCircle, kMaxObstacles> bounds{};
  float pad_m = 0.0f;
};

// `obstacles` (world frame) expressed in `frame` (the world itself: GroundPose{}), with the
// margins for a plan of body height `body_height_m` that starts at `start_world`.
void prepare_obstacles(const ObstacleSet& obstacles, const RestPose& start_world,
                       const ObstacleClearances& clearances, float body_height_m,
                       float foot_length_m, const GroundPose& frame, float pad_m,
                       PreparedObstacles& out);

// The worst place a plan comes too near an obstacle (the largest deficit), or none.
struct ClearanceBreach {
  int obstacle = -1;  // index in the set; -1: clear
  ClearancePart part = ClearancePart::kNone;
  int element = -1;         // the footprint (footprint, swing) or pelvis curve span
  float distance_m = 0.0f;  // for the pelvis a lower bound (the curve's distance is at least)
  float required_m = 0.0f;  // the margin (plus pad)
  bool clear() const { return obstacle < 0; }
  float deficit_m() const { return required_m - distance_m; }
};

// Each check keeps in `worst` the larger deficit of what it finds and what `worst` held.
void check_footprint(const PreparedObstacles& obstacles, glm::vec2 reference_point, int element,
                     ClearanceBreach& worst);
void check_swing(const PreparedObstacles& obstacles, glm::vec2 from, glm::vec2 to, int element,
                 ClearanceBreach& worst);
// Every time of the curve (a C1 piecewise cubic Hermite, plan.h). Each span's distance is
// bounded below by its chord's less the chord's largest deviation (span length squared over 8
// times the largest acceleration, which on a cubic is at an end), halving the span where that
// bound does not decide; where halving 10 times does not decide either, it counts as a breach.
void check_pelvis(const PreparedObstacles& obstacles, const PelvisCurve& curve,
                  ClearanceBreach& worst);

// Every footprint, every swing segment (from the foot's place before the move: its start, or
// its previous footprint) and the pelvis curve of `plan`, against obstacles prepared in the
// plan's frame (GroundPose{}) for its start.
ClearanceBreach plan_clearance(const Plan& plan, const PreparedObstacles& obstacles);
// The same from the request's obstacles and clearances (foot length from the limits).
ClearanceBreach plan_clearance(const Plan& plan, const ObstacleSet& obstacles,
                               const ObstacleClearances& clearances, const HumanLimits& limits);

}  // namespace holostep::runtime
