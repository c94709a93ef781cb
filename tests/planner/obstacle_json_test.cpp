// holostep.obstacles/1 and the plan request's "obstacles" (docs/formats.md): what reads, what is
// refused with the field named, the writer read back to the same set; and the planner's checks
// of obstacles built in C++ (bad_obstacle, start_in_obstacle, non-finite, out of range, count).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "runtime/planner/obstacle_json.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/request_json.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::test {
namespace {

using namespace holostep::runtime;

std::string doc(const std::string& items) {
  return "{\"schema\": \"holostep.obstacles/1\", \"obstacles\": [" + items + "]}";
}

TEST(ObstacleJson, ReadsCirclesAndPolygonsAndWritesThemBack) {
  ObstacleSet set;
  const ObstacleParseResult r = parse_obstacles_json(
      doc("{\"shape\": \"circle\", \"centre_m\": [0.25, -1.5], \"radius_m\": 0.1}, "
          "{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0], [1, 0.5], [0.5, 0.2], "
          "[0, 0.5]]}, {\"radius_m\": 0, \"centre_m\": [3, 3], \"shape\": \"circle\"}"),
      set);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(set.count, 3);
  EXPECT_EQ(set.items[0].shape, ObstacleShape::kCircle);
  EXPECT_FLOAT_EQ(set.items[0].centre_m.x, 0.25f);
  EXPECT_FLOAT_EQ(set.items[0].centre_m.y, -1.5f);
  EXPECT_FLOAT_EQ(set.items[0].radius_m, 0.1f);
  EXPECT_EQ(set.items[1].shape, ObstacleShape::kPolygon);
  EXPECT_EQ(set.items[1].vertex_count, 5);  // concave is fine: simple
  EXPECT_FLOAT_EQ(set.items[1].vertices_m[3].x, 0.5f);
  EXPECT_FLOAT_EQ(set.items[2].radius_m, 0.0f);
  // The writer's text reads back to the same set and the same text.
  const std::string text = obstacles_to_json(set);
  ObstacleSet again;
  ASSERT_TRUE(parse_obstacles_json(text, again).ok) << text;
  EXPECT_EQ(obstacles_to_json(again), text);
  EXPECT_EQ(again.count, 3);
  EXPECT_EQ(again.items[1].vertices_m, set.items[1].vertices_m);
  // Empty is a valid set.
  ASSERT_TRUE(parse_obstacles_json(doc(""), again).ok);
  EXPECT_EQ(again.count, 0);
}

TEST(ObstacleJson, EveryBadFieldIsNamed) {
  const std::string circle = "{\"shape\": \"circle\", \"centre_m\": [0, 1], \"radius_m\": 0.1}";
  std::string sixteen;
  for (int i = 0; i < 17; ++i) sixteen += (i ? ", " : "") + circle;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[]", "expected a JSON object"},
      {"{\"obstacles\": []}", "schema: expected \"holostep.obstacles/1\""},
      {"{\"schema\": \"holostep.obstacles/2\", \"obstacles\": []}", "schema: expected"},
      {"{\"schema\": \"holostep.obstacles/1\"}", "obstacles: missing"},
      {"{\"schema\": \"holostep.obstacles/1\", \"obstacles\": [], \"walls\": 1}",
       "walls: unknown key"},
      {"{\"schema\": \"holostep.obstacles/1\", \"obstacles\": {}}", "obstacles: expected an array"},
      {doc(sixteen), "obstacles: 17 obstacles; at most 16"},
      {doc("3"), "obstacles[0]: expected an object"},
      {doc("{\"centre_m\": [0, 0], \"radius_m\": 1}"), "obstacles[0].shape: missing"},
      {doc("{\"shape\": \"square\"}"), "obstacles[0].shape: expected \"circle\" or \"polygon\""},
      {doc(circle + ", {\"shape\": \"circle\", \"radius_m\": 0.1}"),
       "obstacles[1].centre_m: missing"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, 1]}"), "obstacles[0].radius_m: missing"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0], \"radius_m\": 1}"),
       "obstacles[0].centre_m: expected [x_m, y_m]"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, \"a\"], \"radius_m\": 1}"),
       "obstacles[0].centre_m[1]: expected a number"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, 1e39], \"radius_m\": 1}"),
       "obstacles[0].centre_m[1]: not a finite number"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, 1], \"radius_m\": -0.5}"),
       "obstacles[0].radius_m: the radius is negative"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, 1], \"radius_m\": true}"),
       "obstacles[0].radius_m: expected a number"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [2e4, 1], \"radius_m\": 1}"),
       "obstacles[0].centre_m: a coordinate or the radius is beyond max_coordinate_m"},
      {doc("{\"shape\": \"circle\", \"centre_m\": [0, 1], \"radius_m\": 1, \"height_m\": 2}"),
       "obstacles[0].height_m: unknown key of a circle"},
      {doc("{\"shape\": \"polygon\"}"), "obstacles[0].vertices_m: missing"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0]]}"),
       "obstacles[0].vertices_m: expected 3 to 8"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0,0],[1,0],[2,0],[3,1],[4,1],[5,2],[6,3],"
           "[7,4],[0,5]]}"),
       "obstacles[0].vertices_m: expected 3 to 8"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0], [1]]}"),
       "obstacles[0].vertices_m[2]: expected [x_m, y_m]"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0], [2, 0]]}"),
       "obstacles[0].vertices_m: a polygon has no area"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [2, 2], [2, 0], [0, 1]]}"),
       "obstacles[0].vertices_m: a polygon's edges cross"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0], [1, 1], [1, 0]]}"),
       "obstacles[0].vertices_m: a polygon repeats a vertex"},
      {doc("{\"shape\": \"polygon\", \"vertices_m\": [[0, 0], [1, 0], [1, 1]], \"radius_m\": 1}"),
       "obstacles[0].radius_m: unknown key of a polygon"},
      {"{\"schema\": \"holostep.obstacles/1\", \"obstacles\": [", "not JSON"},
  };
  for (const auto& [text, expected] : cases) {
    ObstacleSet set;
    set.count = 5;  // untouched on failure
    const ObstacleParseResult r = parse_obstacles_json(text, set);
    EXPECT_FALSE(r.ok) << text;
    EXPECT_NE(r.error.find(expected), std::string::npos)
        << text << "\n  error: " << r.error << "\n  expected: " << expected;
    EXPECT_EQ(set.count, 5) << text;
  }
}

TEST(ObstacleJson, PlanRequestsCarryThemUnderObstacles) {
  PlanRequestSpec spec;
  RequestParseResult r = parse_plan_request_json(
      "{\"to\": [0, 0.5, 0], \"obstacles\": [{\"shape\": \"circle\", \"centre_m\": [0, 0.25], "
      "\"radius_m\": 0.02}]}",
      spec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(spec.request.obstacles.count, 1);
  EXPECT_FLOAT_EQ(spec.request.obstacles.items[0].centre_m.y, 0.25f);
  // The same messages, the key named from the request.
  r = parse_plan_request_json(
      "{\"to\": [0, 0.5, 0], \"obstacles\": [{\"shape\": \"circle\", \"centre_m\": [0, 0.25], "
      "\"radius_m\": -1}]}",
      spec);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("obstacles[0].radius_m: the radius is negative"), std::string::npos)
      << r.error;
  r = parse_plan_request_json("{\"to\": [0, 0.5, 0], \"obstacles\": 3}", spec);
  EXPECT_NE(r.error.find("obstacles: expected an array"), std::string::npos) << r.error;
  r = parse_plan_request_json("{\"to\": [0, 0.5, 0], \"walls\": []}", spec);
  EXPECT_NE(r.error.find("walls: unknown key"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("obstacles)"), std::string::npos) << r.error;
}

Obstacle circle_at(float x, float y, float r) {
  Obstacle o;
  o.centre_m = {x, y};
  o.radius_m = r;
  return o;
}

// Obstacles built in C++ pass the same checks before planning, each refusal naming the field.
TEST(ObstacleJson, ThePlannerRefusesBadObstaclesByName) {
  PlanFootstepsJob job;
  Plan plan;
  job.output = &plan;
  const auto refused = [&](PlanStatus status, const std::string& field) {
    const PlanResult r = job.Run();
    EXPECT_EQ(r.status, status) << to_string(r.status) << " " << r.field;
    EXPECT_EQ(std::string(r.field), field);
  };
  job.request = request_to(0.0f, 0.5f, 0.0f);
  job.request.obstacles.count = 2;
  job.request.obstacles.items[0] = circle_at(1.0f, 1.0f, 0.1f);
  job.request.obstacles.items[1] = circle_at(-1.0f, 1.0f, -0.1f);
  refused(PlanStatus::kBadObstacle, "obstacles[1].radius_m");
  job.request.obstacles.items[1].radius_m = std::numeric_limits<float>::quiet_NaN();
  refused(PlanStatus::kNonFiniteInput, "obstacles[1].radius_m");
  job.request.obstacles.items[1] = circle_at(1e5f, 1.0f, 0.1f);
  refused(PlanStatus::kCoordinateOutOfRange, "obstacles[1].centre_m");
  Obstacle& poly = job.request.obstacles.items[1];
  poly = Obstacle{};
  poly.shape = ObstacleShape::kPolygon;
  poly.vertex_count = 2;
  refused(PlanStatus::kBadObstacle, "obstacles[1].vertices_m");
  poly.vertex_count = 4;
  poly.vertices_m = {glm::vec2{2, 2}, {4, 4}, {4, 2}, {2, 3}};  // a bow tie
  refused(PlanStatus::kBadObstacle, "obstacles[1].vertices_m");
  poly.vertices_m = {glm::vec2{2, 2}, {3, 2}, {3, 3}, {2, 3}};
  poly.shape = static_cast<ObstacleShape>(9);
  refused(PlanStatus::kBadObstacle, "obstacles[1].shape");
  poly.shape = ObstacleShape::kPolygon;
  EXPECT_TRUE(job.Run().ok());
  job.request.obstacles.count = kMaxObstacles + 1;
  refused(PlanStatus::kBadObstacle, "obstacles.count");
  job.request.obstacles.count = -1;
  refused(PlanStatus::kBadObstacle, "obstacles.count");
  job.request.obstacles.count = 1;
  job.request.clearances.pelvis_bh = -0.1f;
  refused(PlanStatus::kBadObstacle, "clearances.pelvis_bh");
  job.request.clearances = ObstacleClearances{};
  job.request.clearances.swing_bh = std::numeric_limits<float>::infinity();
  refused(PlanStatus::kBadObstacle, "clearances.swing_bh");
  job.request.clearances = ObstacleClearances{};
  // Standing in one: the pelvis, or a foot (a polygon round the left foot only).
  job.request.obstacles.items[0] = circle_at(0.0f, 0.0f, 0.01f);
  refused(PlanStatus::kStartInObstacle, "obstacles[0]");
  const glm::vec2 left = job.request.start.left.position;
  job.request.obstacles.items[0] = Obstacle{};
  job.request.obstacles.items[0].shape = ObstacleShape::kPolygon;
  job.request.obstacles.items[0].vertex_count = 3;
  job.request.obstacles.items[0].vertices_m = {left + glm::vec2{-0.05f, -0.05f},
                                               left + glm::vec2{0.05f, -0.05f},
                                               left + glm::vec2{0.0f, 0.05f}};
  refused(PlanStatus::kStartInObstacle, "obstacles[0]");
  // The goal's own pelvis or footprints too near: no plan can be clear.
  job.request.obstacles.items[0] = circle_at(0.0f, 0.5f + 0.15f, 0.01f);
  refused(PlanStatus::kNoClearPlan, "obstacles[0].pelvis");
  job.request.obstacles.items[0] = circle_at(-0.119f - 0.1f, 0.5f, 0.01f);
  refused(PlanStatus::kNoClearPlan, "obstacles[0].footprint");
}

}  // namespace
}  // namespace holostep::test
