#include "runtime/planner/obstacle_nudge.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

// Footprints before each foot's last move may move.
bool movable(const MoveSequence& seq, int j) { return j >= 0 && j < seq.count - 2; }

// The footprint of the same foot before move j (-1: the foot's start).
int previous_of_foot(int j) { return j - 2; }

// The moves whose footprints stand at stance s (after move s - 1): that move's and the other
// foot's latest before it (-1: a foot still at its start).
std::array<int, 2> stance_moves(int s) { return {s - 1, s - 2}; }

}  // namespace

bool nudge(const PlanContext& ctx, const PreparedObstacles& obs, const ClearanceBreach& b,
           float slack_m, MoveSequence& seq) {
  if (b.clear()) return false;
  const Obstacle& o = obs.items[b.obstacle];
  const float push = std::max(b.deficit_m(), 0.0f) + slack_m;
  if (b.part == ClearancePart::kFootprint) {
    const int j = b.element;
    if (!movable(seq, j)) return false;
    seq.pose[j].position += obstacle_normal(o, seq.pose[j].position) * push;
    return true;
  }
  if (b.part == ClearancePart::kSwing) {
    const int j = b.element;
    const int prev = previous_of_foot(j);
    const bool move_to = movable(seq, j);
    const bool move_from = movable(seq, prev);
    if (!move_to && !move_from) return false;
    const glm::vec2 from =
        prev >= 0 ? seq.pose[prev].position : ctx.start[index(foot_of_move(seq.first, j))].position;
    const glm::vec2 to = seq.pose[j].position;
    const float t = nearest_on_segment(o, from, to);
    const glm::vec2 n = obstacle_normal(o, from + t * (to - from));
    // Moving an end by x moves the nearest point by x times its weight there (1 - t at `from`,
    // t at `to`); both ends move together when both can. At most twice the push an end.
    if (move_to && move_from) {
      seq.pose[j].position += n * push;
      seq.pose[prev].position += n * push;
    } else if (move_to) {
      seq.pose[j].position += n * (push / std::max(t, 0.5f));
    } else {
      seq.pose[prev].position += n * (push / std::max(1.0f - t, 0.5f));
    }
    return true;
  }
  // The pelvis: the stance (not the start's, not the goal's) whose pelvis is nearest.
  std::array<GroundPose, kMaxFootprints + 1> pelvis{};
  stance_pelvises(ctx, seq, pelvis);
  int best = -1;
  float best_d = INFINITY;
  for (int s = 1; s < seq.count; ++s) {
    const std::array<int, 2> moves = stance_moves(s);
    if (!movable(seq, moves[0]) && !movable(seq, moves[1])) continue;
    const float d = obstacle_distance_m(o, pelvis[s].position);
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  if (best < 0) return false;
  const glm::vec2 n = obstacle_normal(o, pelvis[best].position);
  for (const int j : stance_moves(best)) {
    if (movable(seq, j)) seq.pose[j].position += n * push;
  }
  return true;
}

}  // namespace holostep::runtime::detail
