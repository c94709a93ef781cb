// The obstacle geometry and clearance checks (obstacle_geometry.h, obstacle_clearance.h) against
// values worked out by hand: distances to circles, convex and concave polygons, from points and
// segments; the pelvis curve's check against dense sampling, where the curve bulges toward an
// obstacle its chord clears and where it passes a hair outside the margin; the margins a start
// that stands near an obstacle lowers.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/obstacle_geometry.h"
#include "runtime/planner/pelvis_curve.h"

namespace holostep::runtime {
namespace {

Obstacle circle(float x, float y, float r) {
  Obstacle o;
  o.centre_m = {x, y};
  o.radius_m = r;
  return o;
}

Obstacle polygon(std::initializer_list<glm::vec2> v) {
  Obstacle o;
  o.shape = ObstacleShape::kPolygon;
  for (const glm::vec2 p : v) o.vertices_m[o.vertex_count++] = p;
  return o;
}

TEST(ObstacleGeometry, DistancesFromPoints) {
  const Obstacle c = circle(1.0f, 2.0f, 0.5f);
  EXPECT_NEAR(obstacle_distance_m(c, {4.0f, 6.0f}), 5.0f - 0.5f, 1e-6f);  // 3-4-5
  EXPECT_NEAR(obstacle_distance_m(c, {1.0f, 2.25f}), -0.25f, 1e-6f);
  const Obstacle square = polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_NEAR(obstacle_distance_m(square, {3.0f, 1.0f}), 1.0f, 1e-6f);
  EXPECT_NEAR(obstacle_distance_m(square, {5.0f, 6.0f}), 5.0f, 1e-6f);  // from the corner
  EXPECT_NEAR(obstacle_distance_m(square, {1.5f, 1.0f}), -0.5f, 1e-6f);
  // Clockwise is the same polygon.
  const Obstacle cw = polygon({{0, 2}, {2, 2}, {2, 0}, {0, 0}});
  EXPECT_NEAR(obstacle_distance_m(cw, {1.5f, 1.0f}), -0.5f, 1e-6f);
  // An L: its notch is outside.
  const Obstacle ell = polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_NEAR(obstacle_distance_m(ell, {2.0f, 2.0f}), 1.0f, 1e-6f);
  EXPECT_NEAR(obstacle_distance_m(ell, {0.5f, 2.5f}), -0.5f, 1e-6f);
  EXPECT_NEAR(obstacle_distance_m(ell, {2.5f, 0.25f}), -0.25f, 1e-6f);
  // Away from the obstacle's nearest point (here the corner (3, 1)).
  const glm::vec2 n = obstacle_normal(ell, {4.0f, 2.0f});
  EXPECT_NEAR(n.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(n.y, std::sqrt(0.5f), 1e-6f);
  const glm::vec2 in = obstacle_normal(square, {1.5f, 1.0f});  // inside: toward x = 2
  EXPECT_NEAR(in.x, 1.0f, 1e-6f);
}

TEST(ObstacleGeometry, DistancesFromSegments) {
  const Obstacle c = circle(0.0f, 0.0f, 0.1f);
  EXPECT_NEAR(obstacle_segment_distance_m(c, {-1.0f, 0.3f}, {1.0f, 0.3f}), 0.2f, 1e-6f);
  EXPECT_NEAR(obstacle_segment_distance_m(c, {0.5f, -1.0f}, {0.5f, 1.0f}), 0.4f, 1e-6f);
  EXPECT_EQ(obstacle_segment_distance_m(c, {-1.0f, 0.05f}, {1.0f, 0.05f}), 0.0f);
  EXPECT_NEAR(obstacle_segment_distance_m(c, {0.3f, 0.4f}, {1.0f, 1.0f}), 0.4f, 1e-6f);
  const Obstacle square = polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  // Past the corner (2, 2) at 45 degrees: the distance from the corner to the line.
  EXPECT_NEAR(obstacle_segment_distance_m(square, {3.0f, 2.0f}, {2.0f, 3.0f}), std::sqrt(0.5f),
              1e-6f);
  EXPECT_EQ(obstacle_segment_distance_m(square, {-1.0f, 1.0f}, {3.0f, 1.0f}), 0.0f);  // through
  EXPECT_EQ(obstacle_segment_distance_m(square, {0.5f, 0.5f}, {1.5f, 1.5f}), 0.0f);   // inside
  EXPECT_NEAR(obstacle_segment_distance_m(square, {-1.0f, 3.0f}, {3.0f, 3.0f}), 1.0f, 1e-6f);
  // Nearest to the corner (0, 2): its foot on the segment (-1, 3) + t (4, 0.5).
  EXPECT_NEAR(nearest_on_segment(square, {-1.0f, 3.0f}, {3.0f, 3.5f}), 3.5f / 16.25f, 1e-6f);
}

TEST(ObstacleGeometry, BoundingCirclesHoldTheObstacle) {
  const Obstacle ell = polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  const BoundingCircle b = bounding_circle(ell);
  for (int i = 0; i < ell.vertex_count; ++i) {
    EXPECT_LE(glm::length(ell.vertices_m[i] - b.centre_m), b.radius_m);
  }
  const GroundPose frame{{1.0f, -2.0f}, 0.7f};
  const Obstacle local = relative(frame, ell);
  const glm::vec2 p{2.0f, 2.0f};
  EXPECT_NEAR(obstacle_distance_m(local, relative(frame, GroundPose{p, 0.0f}).position),
              obstacle_distance_m(ell, p), 1e-5f);
}

// Two knots 1 s apart from (0, 0) to (1, 0), with slopes that make the curve bulge to +y (or
// none: the curve is then the chord).
PelvisCurve two_knots(float slope_y) {
  PelvisCurve c;
  c.key_count = 2;
  c.keys[0].t_s = 0.0f;
  c.keys[0].velocity_mps = {1.0f, slope_y};
  c.keys[1].t_s = 1.0f;
  c.keys[1].pose.position = {1.0f, 0.0f};
  c.keys[1].velocity_mps = {1.0f, -slope_y};
  return c;
}

PreparedObstacles prepared(const Obstacle& o, float pelvis_m) {
  PreparedObstacles p;
  p.count = 1;
  p.items[0] = o;
  p.margins[0] = {0.0f, 0.0f, pelvis_m};
  p.bounds[0] = bounding_circle(o);
  return p;
}

// The curve's nearest approach, by sampling every 10 microseconds.
float sampled_distance(const PelvisCurve& c, const Obstacle& o) {
  float d = INFINITY;
  for (int k = 0; k <= 100000; ++k) {
    d = std::min(
        d, obstacle_distance_m(o, evaluate_pelvis(c, 1e-5f * static_cast<float>(k)).pose.position));
  }
  return d;
}

TEST(PelvisClearance, FindsTheBulgeTheChordMisses) {
  const PelvisCurve curve = two_knots(1.0f);  // peaks at y = 0.25 half way
  const Obstacle o = circle(0.5f, 0.4f, 0.05f);
  const float truth = sampled_distance(curve, o);
  EXPECT_NEAR(truth, 0.1f, 1e-3f);
  // The chord alone passes 0.35 m away: a margin of 0.2 m is broken by the curve.
  ClearanceBreach b;
  check_pelvis(prepared(o, 0.2f), curve, b);
  ASSERT_FALSE(b.clear());
  EXPECT_EQ(b.part, ClearancePart::kPelvis);
  EXPECT_LE(b.distance_m, truth + 1e-4f);
  // A margin a millimetre inside the curve's nearest approach is kept, one outside is not.
  ClearanceBreach kept;
  check_pelvis(prepared(o, truth - 0.001f), curve, kept);
  EXPECT_TRUE(kept.clear()) << kept.distance_m;
  ClearanceBreach broken;
  check_pelvis(prepared(o, truth + 0.001f), curve, broken);
  EXPECT_FALSE(broken.clear());
}

TEST(PelvisClearance, AStraightCurveIsItsChord) {
  const PelvisCurve curve = two_knots(0.0f);
  const Obstacle o = polygon({{0.4f, 0.3f}, {0.6f, 0.3f}, {0.5f, 0.5f}});
  ClearanceBreach b;
  check_pelvis(prepared(o, 0.2999f), curve, b);
  EXPECT_TRUE(b.clear());
  check_pelvis(prepared(o, 0.3001f), curve, b);
  EXPECT_FALSE(b.clear());
  EXPECT_NEAR(b.distance_m, 0.3f, 1e-4f);
}

TEST(ObstacleMargins, TheStartsOwnDistanceLowersAClearance) {
  const ObstacleClearances c;
  const float bh = 1.75f;
  const float foot = 0.152f * bh;
  // Far from the start: the clearances, the footprint's at least half a foot.
  ObstacleMargins m = obstacle_margins({1.0f, 1.0f}, c, bh, foot);
  EXPECT_FLOAT_EQ(m.footprint_m, 0.5f * foot);
  EXPECT_FLOAT_EQ(m.swing_m, 0.03f * bh);
  EXPECT_FLOAT_EQ(m.pelvis_m, 0.10f * bh);
  // A foot 4 cm and the pelvis 12 cm from it: no nearer than that, less a millimetre.
  m = obstacle_margins({0.04f, 0.12f}, c, bh, foot);
  EXPECT_FLOAT_EQ(m.footprint_m, 0.039f);
  EXPECT_FLOAT_EQ(m.swing_m, 0.039f);
  EXPECT_FLOAT_EQ(m.pelvis_m, 0.119f);
}

}  // namespace
}  // namespace holostep::runtime
