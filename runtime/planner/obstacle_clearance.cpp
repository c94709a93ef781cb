#include "runtime/planner/obstacle_clearance.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

// Halvings of a pelvis span before an undecided piece counts as a breach (a piece is then 1/1024
// of a span: a few milliseconds, whose deviation from its chord is far below a millimetre).
constexpr int kMaxPelvisHalvings = 10;

void keep_worst(ClearanceBreach& worst, int obstacle, ClearancePart part, int element,
                float distance_m, float required_m) {
  if (!(distance_m < required_m)) return;
  if (worst.clear() || required_m - distance_m > worst.deficit_m()) {
    worst = {obstacle, part, element, distance_m, required_m};
  }
}

// True when the bounding circles say the obstacle is at least `required` from every point of
// the disc (centre, radius).
bool surely_clear(const BoundingCircle& b, glm::vec2 centre, float radius, float required) {
  return glm::length(centre - b.centre_m) - b.radius_m - radius >= required;
}

// A span of a cubic Hermite curve: ends, slopes (per second) and duration.
struct Piece {
  glm::vec2 p0, m0, p1, m1;
  float h;
  int depth;
};

// The largest distance between the piece and its chord (see check_pelvis in the header).
float chord_deviation(const Piece& s) {
  const glm::vec2 d = s.p1 - s.p0;
  const glm::vec2 a0 = (6.0f * d - (4.0f * s.m0 + 2.0f * s.m1) * s.h) / (s.h * s.h);
  const glm::vec2 a1 = (-6.0f * d + (2.0f * s.m0 + 4.0f * s.m1) * s.h) / (s.h * s.h);
  // A float's rounding in the sums above is far below the bound's own slack.
  return s.h * s.h / 8.0f * std::max(glm::length(a0), glm::length(a1)) * (1.0f + 1e-5f);
}

void check_piece_stack(const PreparedObstacles& obs, Piece first, int span,
                       ClearanceBreach& worst) {
  // The obstacles near the whole span; its pieces need look at no other.
  std::array<int, kMaxObstacles> near{};
  int near_count = 0;
  {
    const float dev = chord_deviation(first);
    const glm::vec2 mid = 0.5f * (first.p0 + first.p1);
    const float reach = 0.5f * glm::length(first.p1 - first.p0) + dev;
    for (int i = 0; i < obs.count; ++i) {
      if (!surely_clear(obs.bounds[i], mid, reach, obs.margins[i].pelvis_m + obs.pad_m)) {
        near[near_count++] = i;
      }
    }
  }
  if (near_count == 0) return;
  std::array<Piece, 2 * kMaxPelvisHalvings + 2> stack{};
  int n = 0;
  stack[n++] = first;
  while (n > 0) {
    const Piece s = stack[--n];
    const float dev = chord_deviation(s);
    const glm::vec2 mid = 0.5f * (s.p0 + s.p1);
    const float reach = 0.5f * glm::length(s.p1 - s.p0) + dev;
    bool halve = false;
    for (int k = 0; k < near_count; ++k) {
      const int i = near[k];
      const float required = obs.margins[i].pelvis_m + obs.pad_m;
      if (surely_clear(obs.bounds[i], mid, reach, required)) continue;
      const float bound = obstacle_segment_distance_m(obs.items[i], s.p0, s.p1) - dev;
      if (bound >= required) continue;
      // The piece cannot come nearer than `bound`: no worse than a breach already found.
      if (!worst.clear() && worst.deficit_m() >= required - bound) continue;
      // The ends are points of the curve: nearer than required there is a breach for certain.
      const float at_ends = std::min(obstacle_distance_m(obs.items[i], s.p0),
                                     obstacle_distance_m(obs.items[i], s.p1));
      if (at_ends < required) {
        keep_worst(worst, i, ClearancePart::kPelvis, span, at_ends, required);
      } else if (s.depth < kMaxPelvisHalvings && s.h > 0.0f) {
        halve = true;
      } else {
        keep_worst(worst, i, ClearancePart::kPelvis, span, bound, required);
      }
    }
    if (!halve) continue;
    // The curve's point and slope halfway (cubic Hermite at u = 1/2).
    const glm::vec2 d = s.p1 - s.p0;
    const glm::vec2 pm = 0.5f * (s.p0 + s.p1) + s.h * (s.m0 - s.m1) / 8.0f;
    const glm::vec2 mm = 1.5f * d / s.h - 0.25f * (s.m0 + s.m1);
    const float hh = 0.5f * s.h;
    stack[n++] = {pm, mm, s.p1, s.m1, hh, s.depth + 1};
    stack[n++] = {s.p0, s.m0, pm, mm, hh, s.depth + 1};
  }
}

}  // namespace

const char* to_string(ClearancePart part) {
  switch (part) {
    case ClearancePart::kNone:
      return "";
    case ClearancePart::kFootprint:
      return "footprint";
    case ClearancePart::kSwing:
      return "swing";
    case ClearancePart::kPelvis:
      return "pelvis";
  }
  return "";
}

StartDistances start_distances(const Obstacle& obstacle, const RestPose& start) {
  return {std::min(obstacle_distance_m(obstacle, start.left.position),
                   obstacle_distance_m(obstacle, start.right.position)),
          obstacle_distance_m(obstacle, start.pelvis.position)};
}

ObstacleMargins obstacle_margins(const StartDistances& start, const ObstacleClearances& c,
                                 float body_height_m, float foot_length_m) {
  const float bh = body_height_m;
  ObstacleMargins m;
  m.footprint_m =
      std::min(std::max(c.footprint_bh * bh, 0.5f * foot_length_m), start.feet_m - kStartSlack_m);
  m.swing_m = std::min(c.swing_bh * bh, start.feet_m - kStartSlack_m);
  m.pelvis_m = std::min(c.pelvis_bh * bh, start.pelvis_m - kStartSlack_m);
  return m;
}

void prepare_obstacles(const ObstacleSet& obstacles, const RestPose& start_world,
                       const ObstacleClearances& clearances, float body_height_m,
                       float foot_length_m, const GroundPose& frame, float pad_m,
                       PreparedObstacles& out) {
  out.count = std::clamp(obstacles.count, 0, kMaxObstacles);
  out.pad_m = pad_m;
  for (int i = 0; i < out.count; ++i) {
    const Obstacle& world = obstacles.items[i];
    out.margins[i] = obstacle_margins(start_distances(world, start_world), clearances,
                                      body_height_m, foot_length_m);
    out.items[i] = relative(frame, world);
    out.bounds[i] = bounding_circle(out.items[i]);
  }
}

void check_footprint(const PreparedObstacles& obs, glm::vec2 p, int element,
                     ClearanceBreach& worst) {
  for (int i = 0; i < obs.count; ++i) {
    const float required = obs.margins[i].footprint_m + obs.pad_m;
    if (surely_clear(obs.bounds[i], p, 0.0f, required)) continue;
    keep_worst(worst, i, ClearancePart::kFootprint, element, obstacle_distance_m(obs.items[i], p),
               required);
  }
}

void check_swing(const PreparedObstacles& obs, glm::vec2 from, glm::vec2 to, int element,
                 ClearanceBreach& worst) {
  const glm::vec2 mid = 0.5f * (from + to);
  const float reach = 0.5f * glm::length(to - from);
  for (int i = 0; i < obs.count; ++i) {
    const float required = obs.margins[i].swing_m + obs.pad_m;
    if (surely_clear(obs.bounds[i], mid, reach, required)) continue;
    keep_worst(worst, i, ClearancePart::kSwing, element,
               obstacle_segment_distance_m(obs.items[i], from, to), required);
  }
}

void check_pelvis(const PreparedObstacles& obs, const PelvisCurve& curve, ClearanceBreach& worst) {
  const int n = std::clamp(curve.key_count, 0, kMaxPelvisKeys);
  if (n == 0 || obs.count == 0) return;
  // The curve holds its first knot before it and its last after it: both are points of it.
  for (const int k : {0, n - 1}) {
    for (int i = 0; i < obs.count; ++i) {
      const float required = obs.margins[i].pelvis_m + obs.pad_m;
      keep_worst(worst, i, ClearancePart::kPelvis, k,
                 obstacle_distance_m(obs.items[i], curve.keys[k].pose.position), required);
    }
  }
  for (int k = 0; k + 1 < n; ++k) {
    const PelvisKey& a = curve.keys[k];
    const PelvisKey& b = curve.keys[k + 1];
    const float h = b.t_s - a.t_s;
    if (!(h > 0.0f)) continue;  // a span of no time holds no point but its knots
    check_piece_stack(obs, {a.pose.position, a.velocity_mps, b.pose.position, b.velocity_mps, h, 0},
                      k, worst);
  }
}

ClearanceBreach plan_clearance(const Plan& plan, const PreparedObstacles& obs) {
  ClearanceBreach worst;
  glm::vec2 place[2] = {plan.start.left.position, plan.start.right.position};
  const int count = std::clamp(plan.footprint_count, 0, kMaxFootprints);
  for (int j = 0; j < count; ++j) {
    const Footprint& fp = plan.footprints[j];
    const int i = fp.foot == Foot::kLeft ? 0 : 1;
    check_footprint(obs, fp.pose.position, j, worst);
    check_swing(obs, place[i], fp.pose.position, j, worst);
    place[i] = fp.pose.position;
  }
  check_pelvis(obs, plan.pelvis, worst);
  return worst;
}

ClearanceBreach plan_clearance(const Plan& plan, const ObstacleSet& obstacles,
                               const ObstacleClearances& clearances, const HumanLimits& limits) {
  PreparedObstacles prepared;
  prepare_obstacles(obstacles, plan.start, clearances, plan.body_height_m,
                    limits.foot_length_bh * plan.body_height_m, GroundPose{}, 0.0f, prepared);
  return plan_clearance(plan, prepared);
}

}  // namespace holostep::runtime
