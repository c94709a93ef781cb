// Leading a placed sequence of moves round an obstacle (docs/planner.md, "Obstacles"): the
// moves before each foot's last are shifted sideways off the straight way from the start stance
// to the goal stance, fully where the obstacle lies along that way and less toward either end,
// so that the feet and the pelvis (which follows the feet) pass beside it; the last move of each
// foot stays the goal's. The foot on the side of the shift leads out and the other leads back,
// so the feet never come nearer each other than the placement had them. Headings are kept.
// Internal to the planner.
#pragma once

#include <array>

#include <glm/vec2.hpp>

#include "runtime/planner/obstacles.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

// The straight way of a request: from the centre of the start feet to the centre of the goal
// feet (start pelvis frame). Shorter than kMinDetourWayBh body heights there is no way to go
// round (a turn on the spot): the shift is then away from the obstacle at every move.
inline constexpr float kMinDetourWayBh = 0.05f;

struct DetourWay {
  glm::vec2 from{0.0f, 0.0f};
  glm::vec2 along{0.0f, 1.0f};  // unit, from -> to
  glm::vec2 left{-1.0f, 0.0f};  // unit, along turned a quarter counter-clockwise
  float length_m = 0.0f;
  bool has_way = false;
};
DetourWay detour_way(const PlanContext& ctx);

// Where an obstacle lies across and along the way: its extent to either side (metres, + left)
// and along it (progress 0 .. 1 at the start and goal stances, may lie outside).
struct ObstacleSpan {
  float left_m = 0.0f;   // the largest lateral coordinate of the obstacle
  float right_m = 0.0f;  // the smallest
  float from_s = 0.0f;   // the least progress
  float to_s = 0.0f;     // the most
};
ObstacleSpan obstacle_span(const DetourWay& way, const Obstacle& obstacle);

// One detour: the sideways shift at the plateau (metres, + to the left of the way), and the
// stretch of progress [plateau_from_s, plateau_to_s] where it is whole; it falls linearly to 0
// at the start (progress 0) and at the goal (progress 1). Without a way, `away` is the
// direction of the shift and every move but the last two takes it whole.
struct Detour {
  float shift_m = 0.0f;
  float plateau_from_s = 0.0f;
  float plateau_to_s = 0.0f;
  glm::vec2 away{0.0f, 0.0f};
  // Each footprint its share by progress alone (false), or the shares ordered so that the foot
  // on the side of the shift leads out and the other leads back (true: see apply_detour).
  bool ordered = false;
};

// `placed` with the detour applied into `out` (the same first foot, count and times). `start`
// holds each foot at the start (index(Foot)). Each footprint takes the share of the shift its
// progress along the way gives it; `ordered` limits the shares so that at every stance the foot
// on the side of the shift is shifted at least as far as the other (the other follows no
// farther than it, and when the shift side's foot makes the first of the closing moves, the
// other foot's last move before them comes back to the way), which keeps the feet apart where
// the plain shares would bring them together.
void apply_detour(const DetourWay& way, const Detour& detour,
                  const std::array<GroundPose, 2>& start, const MoveSequence& placed,
                  MoveSequence& out);

}  // namespace holostep::runtime::detail
