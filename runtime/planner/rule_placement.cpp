#include "runtime/planner/rule_placement.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

// A pelvis path from the start (identity) to the goal, by progress s in [0, 1].
struct PelvisPath {
  glm::vec2 goal{0.0f, 0.0f};
  bool line_of_sight = false;
  float turn_rad = 0.0f;     // shortest_path: the whole turn
  float bearing_rad = 0.0f;  // line_of_sight: first turn (toward the bearing) ...
  float rest_rad = 0.0f;     // ... then the rest to the goal heading
  float turn_share = 0.3f;

  GroundPose at(float s) const {
    GroundPose p;
    if (!line_of_sight) {
      p.position = goal * s;
      p.heading_rad = turn_rad * s;
      return p;
    }
    const float a = turn_share;
    const float b = 1.0f - turn_share;
    p.heading_rad = s < a   ? bearing_rad * (s / a)
                    : s < b ? bearing_rad
                            : bearing_rad + rest_rad * ((s - b) / (1.0f - b));
    // Walking starts halfway through the first turn and ends halfway through the last.
    const float t = std::clamp((s - 0.5f * a) / (1.0f - a), 0.0f, 1.0f);
    p.position = goal * t;
    return p;
  }
};

PelvisPath make_path(const PlanContext& ctx, Foot first, Strategy strategy) {
  PelvisPath path;
  path.goal = ctx.goal.position;
  path.turn_share = ctx.settings->los_turn_share;
  path.turn_rad = planned_turn_rad(ctx, first);
  const float distance = glm::length(ctx.goal.position);
  if (strategy == Strategy::kLineOfSight &&
      distance >= ctx.settings->los_min_distance_bh * ctx.body_height_m) {
    path.line_of_sight = true;
    path.bearing_rad = std::atan2(-ctx.goal.position.x, ctx.goal.position.y);
    path.rest_rad = wrap_angle(ctx.goal.heading_rad - path.bearing_rad);
  }
  return path;
}

// Progress reached by move j of n (n >= 2); the last two moves close at 1.
float progress(int j, int n, float exponent) {
  if (j >= n - 2) return 1.0f;
  const float x = static_cast<float>(j + 1) / static_cast<float>(n - 1);
  return 1.0f - std::pow(1.0f - x, exponent);
}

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

  const PelvisPath path = make_path(ctx, first, strategy);
  std::array<GroundPose, 2> feet = ctx.start;
  std::array<float, 2> reached = {0.0f, 0.0f};  // progress of each foot's last placement
  float pelvis_heading = 0.0f;
  for (int j = 0; j < count; ++j) {
    const Foot f = foot_of_move(first, j);
    const int i = index(f);
    const GroundPose pelvis =
        pelvis_from_feet(feet[0], feet[1], ctx.offset[0], ctx.offset[1], pelvis_heading);
    pelvis_heading = pelvis.heading_rad;
    if (is_last_move_of_its_foot(j, count)) {
      seq.pose[j] = ctx.final_pose[i];
      const char* broken = check_move(ctx.limits, pelvis, f, feet[i], seq.pose[j], feet[1 - i]);
      if (broken != nullptr) return broken;
    } else {
      // The scheduled progress, or a shorter move when that one breaks a limit (a foot that
      // would cross or crowd the other takes a smaller step first).
      const float target = progress(j, count, ctx.settings->progress_exponent);
      const char* first_broken = nullptr;
      bool placed = false;
      for (const float share : {1.0f, 0.6f, 0.3f}) {
        const float s = reached[i] + (target - reached[i]) * share;
        const GroundPose p = compose(path.at(s), ctx.offset[i]);
        const char* broken = check_move(ctx.limits, pelvis, f, feet[i], p, feet[1 - i]);
        if (broken == nullptr) {
          seq.pose[j] = p;
          reached[i] = s;
          placed = true;
          break;
        }
        if (first_broken == nullptr) first_broken = broken;
      }
      if (!placed) return first_broken;
    }
    feet[i] = seq.pose[j];
  }
  return nullptr;
}

}  // namespace holostep::runtime::detail
