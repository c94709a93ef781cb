#include "runtime/planner/rule_placement.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

// The path of the stance centre (the midpoint of the feet's rest offsets, facing the start
// pelvis's heading) from its start to its place at the goal, by progress s in [0, 1]. Turning
// about the feet's centre, not the pelvis: the pelvis of a capture often stands some centimetres
// behind the feet, and people turn on their feet.
struct CentrePath {
  glm::vec2 from{0.0f, 0.0f};
  glm::vec2 to{0.0f, 0.0f};
  bool line_of_sight = false;
  float turn_rad = 0.0f;     // shortest_path: the whole turn
  float bearing_rad = 0.0f;  // line_of_sight: first turn (toward the bearing) ...
  float rest_rad = 0.0f;     // ... then the rest to the goal heading
  float head_share = 0.0f;   // line_of_sight: progress spent on the first turn ...
  float tail_share = 0.0f;   // ... and on the last (the walk has the rest)

  GroundPose at(float s) const {
    GroundPose p;
    if (!line_of_sight) {
      p.position = from + (to - from) * s;
      p.heading_rad = turn_rad * s;
      return p;
    }
    const float a = head_share;
    const float b = 1.0f - tail_share;
    p.heading_rad = s < a   ? bearing_rad * (s / a)
                    : s < b ? bearing_rad
                            : bearing_rad + rest_rad * std::min((s - b) / tail_share, 1.0f);
    // Walking starts halfway through the first turn and ends halfway through the last (the
    // divisor is at least the walk's share, which los_min_distance_bh keeps above zero).
    const float t = std::clamp((s - 0.5f * a) / (1.0f - 0.5f * (a + tail_share)), 0.0f, 1.0f);
    p.position = from + (to - from) * t;
    return p;
  }
};

struct Centre {
  GroundPose start;                  // the stance centre at the start (start pelvis frame)
  std::array<GroundPose, 2> foot{};  // each foot in the centre's frame
};

Centre stance_centre(const PlanContext& ctx) {
  Centre c;
  c.start.position = 0.5f * (ctx.offset[0].position + ctx.offset[1].position);
  for (int f = 0; f < 2; ++f) c.foot[f] = relative(c.start, ctx.offset[f]);
  return c;
}

CentrePath make_path(const PlanContext& ctx, const Centre& centre, Foot first, Strategy strategy) {
  CentrePath path;
  path.from = centre.start.position;
  path.to = compose(ctx.goal, centre.start).position;
  path.turn_rad = planned_turn_rad(ctx, first);
  const glm::vec2 d = path.to - path.from;
  const float walk_m = glm::length(d);
  if (strategy != Strategy::kLineOfSight ||
      walk_m < ctx.settings->los_min_distance_bh * ctx.body_height_m) {
    return path;
  }
  path.line_of_sight = true;
  // A bearing wider than wide_turn_deg goes round on the starting foot's side, as a wide turn
  // does (planned_turn_rad). This also settles a target straight behind, whose atan2 sign is
  // only the sign of a zero: turning away from the starting foot's side, that foot must toe in
  // to turn at all and the turn took three times the moves.
  const float wide = ctx.settings->wide_turn_deg / kDegPerRad;
  float bearing = std::atan2(-d.x, d.y);
  if (std::abs(bearing) > wide) {
    if (first == Foot::kLeft && bearing < 0.0f) bearing += 2.0f * kPi;
    if (first == Foot::kRight && bearing > 0.0f) bearing -= 2.0f * kPi;
  }
  // The rest the short way; a near half turn goes the way that brings the whole turn nearest
  // the one shortest_path would make (unwinding the first turn rather than going on round).
  float rest = wrap_angle(ctx.goal.heading_rad - bearing);
  if (std::abs(rest) > wide) {
    const float flipped = rest > 0.0f ? rest - 2.0f * kPi : rest + 2.0f * kPi;
    if (std::abs(bearing + flipped - path.turn_rad) < std::abs(bearing + rest - path.turn_rad)) {
      rest = flipped;
    }
  }
  path.bearing_rad = bearing;
  path.rest_rad = rest;
  // Each phase's share of the progress is its share of the effort.
  const float per_rad_m = ctx.settings->turn_travel_bh_per_rad * ctx.body_height_m;
  const float head_m = per_rad_m * std::abs(bearing);
  const float tail_m = per_rad_m * std::abs(rest);
  const float total_m = head_m + walk_m + tail_m;
  path.head_share = head_m / total_m;
  path.tail_share = tail_m / total_m;
  return path;
}

// Progress reached by move j of n (n >= 2); the last two moves close at 1.
float progress(int j, int n, float exponent) {
  if (j >= n - 2) return 1.0f;
  const float x = static_cast<float>(j + 1) / static_cast<float>(n - 1);
  return 1.0f - std::pow(1.0f - x, exponent);
}

// Mean of two headings (the short way).
float mean_heading(float a, float b) { return a + 0.5f * wrap_angle(b - a); }

bool is_last_move_of_its_foot(int j, int n) { return j >= n - 2; }

}  // namespace

float planned_turn_rad(const PlanContext& ctx, Foot first) {
  const float g = ctx.goal.heading_rad;
  const float wide = ctx.settings->wide_turn_deg / kDegPerRad;
  if (std::abs(g) > wide) {
    const bool left_turn = g > 0.0f;
    if (left_turn != (first == Foot::kLeft)) return left_turn ? g - 2.0f * kPi : g + 2.0f * kPi;
  }
  return g;
}

bool goal_is_start(const PlanContext& ctx) {
  const float tol_m = ctx.settings->rest_tolerance_m;
  const float tol_rad = ctx.settings->rest_tolerance_deg / kDegPerRad;
  for (int f = 0; f < 2; ++f) {
    if (!(glm::length(ctx.final_pose[f].position - ctx.start[f].position) <= tol_m)) return false;
    if (!(std::abs(wrap_angle(ctx.final_pose[f].heading_rad - ctx.start[f].heading_rad)) <=
          tol_rad)) {
      return false;
    }
  }
  return true;
}

const char* place_by_rule(const PlanContext& ctx, Foot first, int count, Strategy strategy,
                          MoveSequence& seq) {
  seq = MoveSequence{};
  seq.first = first;
  seq.count = count;
  const int o = 1 - index(first);
  if (count == 0) return goal_is_start(ctx) ? nullptr : "alternation";
  if (count == 1) {
    // Only the starting foot moves: the other must already stand where it ends.
    const float tol_m = ctx.settings->rest_tolerance_m;
    const float tol_rad = ctx.settings->rest_tolerance_deg / kDegPerRad;
    if (!(glm::length(ctx.final_pose[o].position - ctx.start[o].position) <= tol_m) ||
        !(std::abs(wrap_angle(ctx.final_pose[o].heading_rad - ctx.start[o].heading_rad)) <=
          tol_rad)) {
      return "alternation";
    }
    seq.pose[0] = ctx.final_pose[index(first)];
    return check_sequence(ctx, seq);
  }

  const Centre centre = stance_centre(ctx);
  const CentrePath path = make_path(ctx, centre, first, strategy);
  const float turn_travel_m = ctx.settings->turn_travel_bh_per_rad * ctx.body_height_m;
  std::array<GroundPose, 2> feet = ctx.start;
  std::array<float, 2> reached = {0.0f, 0.0f};  // progress of each foot's last placement
  for (int j = 0; j < count; ++j) {
    const Foot f = foot_of_move(first, j);
    const int i = index(f);
    if (is_last_move_of_its_foot(j, count)) {
      seq.pose[j] = ctx.final_pose[i];
      const char* broken = check_move(ctx.limits, f, feet[i], seq.pose[j], feet[1 - i]);
      if (broken != nullptr) return broken;
      feet[i] = seq.pose[j];
      continue;
    }
    // Candidates for this move, the nominal one first: the foot on the centre's path at the
    // scheduled progress; the same at a shorter share; turned in place (a pivot); side by side
    // with the other foot at the nominal heading (stepping round it); straight toward its goal.
    // The one nearest the nominal pose that keeps this move, and (when the closing moves come
    // next) the two closing moves, within the limits.
    const float target = progress(j, count, ctx.settings->progress_exponent);
    const GroundPose nominal = compose(path.at(target), centre.foot[i]);
    const GroundPose& partner = feet[1 - i];
    constexpr int kCandidates = 9;
    std::array<GroundPose, kCandidates> candidate{};
    std::array<float, kCandidates> share{};
    share.fill(target);
    candidate[0] = nominal;
    for (int k = 1; k <= 2; ++k) {
      share[k] = reached[i] + (target - reached[i]) * (k == 1 ? 0.6f : 0.3f);
      candidate[k] = compose(path.at(share[k]), centre.foot[i]);
    }
    candidate[3] = {feet[i].position, nominal.heading_rad};
    const glm::vec2 beside = centre.foot[i].position - centre.foot[1 - i].position;
    candidate[4] = {
        partner.position + rotate(beside, mean_heading(partner.heading_rad, nominal.heading_rad)),
        nominal.heading_rad};
    const float along = reached[i] < 1.0f ? (target - reached[i]) / (1.0f - reached[i]) : 1.0f;
    candidate[5] = {feet[i].position + along * (ctx.final_pose[i].position - feet[i].position),
                    nominal.heading_rad};
    // The nominal, pivot and side-by-side poses moved away from the other foot (a foot turned
    // across the other's heel needs a few centimetres more room).
    const float outward_m = ctx.settings->rule_outward_bh * ctx.body_height_m;
    for (int k = 0; k < 3; ++k) {
      const GroundPose& c = candidate[k == 0 ? 0 : k == 1 ? 3 : 4];
      const glm::vec2 away = c.position - partner.position;
      const float d = glm::length(away);
      candidate[6 + k] = c;
      if (d > 1e-6f) candidate[6 + k].position += away * (outward_m / d);
    }
    std::array<float, kCandidates> cost{};
    std::array<int, kCandidates> order{};
    for (int k = 0; k < kCandidates; ++k) {
      cost[k] =
          glm::length(candidate[k].position - nominal.position) +
          turn_travel_m * std::abs(wrap_angle(candidate[k].heading_rad - nominal.heading_rad));
      order[k] = k;
    }
    // Insertion sort, stable (std::stable_sort may allocate a buffer; a plan call must not).
    for (int a = 1; a < kCandidates; ++a) {
      const int k = order[a];
      int b = a;
      for (; b > 0 && cost[order[b - 1]] > cost[k]; --b) order[b] = order[b - 1];
      order[b] = k;
    }
    const char* first_broken = nullptr;
    int chosen = -1;
    for (const int k : order) {
      const char* broken = check_move(ctx.limits, f, feet[i], candidate[k], partner);
      if (broken == nullptr && j == count - 3) {
        // Look ahead: the partner's closing move, then this foot's.
        std::array<GroundPose, 2> next = feet;
        next[i] = candidate[k];
        broken = check_move(ctx.limits, other(f), next[1 - i], ctx.final_pose[1 - i], next[i]);
        if (broken == nullptr) {
          next[1 - i] = ctx.final_pose[1 - i];
          broken = check_move(ctx.limits, f, next[i], ctx.final_pose[i], next[1 - i]);
        }
      }
      if (broken == nullptr) {
        chosen = k;
        break;
      }
      if (first_broken == nullptr) first_broken = broken;
    }
    if (chosen < 0) return first_broken;
    seq.pose[j] = candidate[chosen];
    reached[i] = share[chosen];
    feet[i] = seq.pose[j];
  }
  return nullptr;
}

}  // namespace holostep::runtime::detail
