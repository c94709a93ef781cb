// Generated obstacle scenes (docs/validation.md, "Obstacles"): the two kinds, each a plan
// request with obstacles, deterministic for a seed on every platform (SplitMix64, no standard
// distribution).
//
// - kCircles: 1 to 16 circles of radius 0.02 .. 0.12 body heights anywhere in the box round the
//   start and the goal pelvis (widened by 0.3 bh), the goal 0.1 .. 0.5 bh away at any bearing
//   and any turn;
// - kSixteenCircles: the same with 16 circles always;
// - kPost: a thin post (radius 0.005 .. 0.02 bh: 1 to 3.5 cm) half way along the straight way
//   from the start pelvis to the goal pelvis (within 0.01 bh of the midpoint), the goal 0.3 ..
//   0.55 bh away at any bearing and any turn, and 0 to 3 circles elsewhere.
//
// No obstacle stands where no plan could be clear: within the clearances (plus its radius) of
// the start feet or pelvis or of the goal's feet or pelvis. The start is the CLI's default
// (feet 0.136 bh apart), the body height 1.55 .. 1.95 m.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "runtime/planner/obstacle_geometry.h"
#include "runtime/planner/plan_footsteps_job.h"

namespace holostep::test {

// kSixteenCircles: kCircles with 16 circles always (the bench's worst count).
enum class SceneKind { kCircles = 0, kPost = 1, kSixteenCircles = 2 };

class SceneRandom {
 public:
  explicit SceneRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [a, b).
  double uniform(double a, double b) {
    return a + (b - a) * static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

struct ObstacleScene {
  SceneKind kind = SceneKind::kCircles;
  runtime::PlanRequest request;
};

// True when a circle at c of radius r leaves the start and the goal stance their clearances.
inline bool leaves_stances_clear(const runtime::PlanRequest& q, glm::vec2 c, float r) {
  using runtime::compose;
  const float bh = q.body_height_m;
  const float foot = std::max(q.clearances.footprint_bh * bh, 0.076f * bh);
  const float pelvis = q.clearances.pelvis_bh * bh;
  const runtime::GroundPose goal = compose(q.start.pelvis, q.goal);
  const runtime::GroundPose feet[4] = {
      q.start.left, q.start.right, compose(goal, runtime::relative(q.start.pelvis, q.start.left)),
      compose(goal, runtime::relative(q.start.pelvis, q.start.right))};
  for (const runtime::GroundPose& f : feet) {
    if (glm::length(f.position - c) - r < foot + 0.005f * bh) return false;
  }
  for (const glm::vec2 p : {q.start.pelvis.position, goal.position}) {
    if (glm::length(p - c) - r < pelvis + 0.005f * bh) return false;
  }
  return true;
}

inline ObstacleScene obstacle_scene(SceneKind kind, std::uint64_t seed, int index) {
  constexpr double kPi = 3.14159265358979323846;
  SceneRandom rng(seed * 0x100000001B3ull + static_cast<std::uint64_t>(index) * 3 +
                  static_cast<std::uint64_t>(kind));
  ObstacleScene s;
  s.kind = kind;
  runtime::PlanRequest& q = s.request;
  const float bh = static_cast<float>(rng.uniform(1.55, 1.95));
  q.body_height_m = bh;
  q.start = runtime::side_by_side_start({}, 0.136f * bh);
  const double dist = kind == SceneKind::kPost ? rng.uniform(0.3, 0.55) : rng.uniform(0.1, 0.5);
  const double bearing = rng.uniform(-kPi, kPi);
  const double gamma = rng.uniform(-kPi, kPi);
  const glm::vec2 goal{static_cast<float>(-dist * bh * std::sin(bearing)),
                       static_cast<float>(dist * bh * std::cos(bearing))};
  q.goal = {goal, static_cast<float>(gamma)};
  q.goal_frame = runtime::GoalFrame::kStartPelvis;
  runtime::ObstacleSet& set = q.obstacles;
  const auto add_circle = [&](glm::vec2 c, float r) {
    runtime::Obstacle& o = set.items[set.count++];
    o.shape = runtime::ObstacleShape::kCircle;
    o.centre_m = c;
    o.radius_m = r;
  };
  if (kind == SceneKind::kPost) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const float r = static_cast<float>(rng.uniform(0.005, 0.02)) * bh;
      const glm::vec2 c = 0.5f * goal + glm::vec2{static_cast<float>(rng.uniform(-0.01, 0.01)),
                                                  static_cast<float>(rng.uniform(-0.01, 0.01))} *
                                            bh;
      if (!leaves_stances_clear(q, c, r)) continue;
      add_circle(c, r);
      break;
    }
  }
  const int circles = kind == SceneKind::kPost             ? rng.integer(0, 3)
                      : kind == SceneKind::kSixteenCircles ? 16
                                                           : rng.integer(1, 16);
  const float lo_x = std::min(0.0f, goal.x) - 0.3f * bh, hi_x = std::max(0.0f, goal.x) + 0.3f * bh;
  const float lo_y = std::min(0.0f, goal.y) - 0.3f * bh, hi_y = std::max(0.0f, goal.y) + 0.3f * bh;
  for (int k = 0; k < circles && set.count < runtime::kMaxObstacles; ++k) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const float r = static_cast<float>(rng.uniform(0.02, 0.12)) * bh;
      const glm::vec2 c{static_cast<float>(rng.uniform(lo_x, hi_x)),
                        static_cast<float>(rng.uniform(lo_y, hi_y))};
      if (!leaves_stances_clear(q, c, r)) continue;
      add_circle(c, r);
      break;
    }
  }
  return s;
}

}  // namespace holostep::test
