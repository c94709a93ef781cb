// Planning among obstacles through the C ABI (holostep_plan_create_among_obstacles): the same
// plan as the runtime's and as the request JSON's "obstacles", and every bad argument refused
// with its status and a message naming it (NULL, counts, shapes, vertex counts, non-finite
// numbers, geometry, a start in an obstacle, a goal no plan can reach clear).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "runtime/model/model_loader.h"
#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "tests/plugin/plugin_fixture.h"

namespace holostep::test {
namespace {

namespace rt = holostep::runtime;

std::string json_of(const holostep_plan* plan) {
  size_t n = 0;
  EXPECT_EQ(holostep_plan_to_json(plan, nullptr, 0, &n), HOLOSTEP_ERROR_BUFFER_TOO_SMALL);
  std::string text(n, '\0');
  EXPECT_EQ(holostep_plan_to_json(plan, text.data(), text.size(), &n), HOLOSTEP_OK);
  return text;
}

holostep_obstacle circle(float x, float y, float r) {
  holostep_obstacle o{};
  o.shape = HOLOSTEP_OBSTACLE_CIRCLE;
  o.x_m = x;
  o.y_m = y;
  o.radius_m = r;
  return o;
}

holostep_obstacle square(float x, float y, float half) {
  holostep_obstacle o{};
  o.shape = HOLOSTEP_OBSTACLE_POLYGON;
  o.vertex_count = 4;
  const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int k = 0; k < 4; ++k) {
    o.vertices_m[k][0] = x + half * c[k][0];
    o.vertices_m[k][1] = y + half * c[k][1];
  }
  return o;
}

// Half a metre ahead with a thin post half way and a box to the right.
holostep_plan_request ahead() {
  holostep_plan_request r;
  holostep_plan_request_init(&r);
  r.goal = {0.0f, 0.8f, 0.0f};
  return r;
}

class ObstacleApi : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_OK(holostep_model_load_default(&model)); }
  void TearDown() override {
    if (plan != nullptr) EXPECT_OK(holostep_plan_destroy(plan));
    EXPECT_OK(holostep_model_destroy(model));
  }
  holostep_model* model = nullptr;
  holostep_plan* plan = nullptr;
};

TEST_F(ObstacleApi, ThePlanIsTheRuntimesAndTheJsonRequestsAndClear) {
  const holostep_plan_request r = ahead();
  const holostep_obstacle obstacles[2] = {circle(0.0f, 0.4f, 0.02f), square(0.45f, 0.4f, 0.1f)};
  ASSERT_OK(holostep_plan_create_among_obstacles(model, &r, obstacles, 2, &plan));
  const std::string c_json = json_of(plan);

  rt::PlanRequestSpec spec;
  spec.request.goal = {{0.0f, 0.8f}, 0.0f};
  spec.request.obstacles.count = 2;
  spec.request.obstacles.items[0].centre_m = {0.0f, 0.4f};
  spec.request.obstacles.items[0].radius_m = 0.02f;
  rt::Obstacle& box = spec.request.obstacles.items[1];
  box.shape = rt::ObstacleShape::kPolygon;
  box.vertex_count = 4;
  box.vertices_m = {glm::vec2{0.35f, 0.3f}, {0.55f, 0.3f}, {0.55f, 0.5f}, {0.35f, 0.5f}};
  const rt::ModelPtr runtime_model = rt::load_default_model().value();
  rt::Plan expected;
  std::string error;
  ASSERT_TRUE(
      rt::plan_from_spec(spec, runtime_model.get(), rt::PlannerSettings{}, expected, error).ok())
      << error;
  EXPECT_EQ(c_json, rt::plan_to_json(expected));
  EXPECT_TRUE(rt::plan_clearance(expected, spec.request.obstacles, spec.request.clearances,
                                 rt::default_limits(runtime_model.get(), -1))
                  .clear());

  const char* request_json =
      "{\"to\": [0, 0.8, 0], \"obstacles\": [{\"shape\": \"circle\", \"centre_m\": [0, 0.4], "
      "\"radius_m\": 0.02}, {\"shape\": \"polygon\", \"vertices_m\": [[0.35, 0.3], [0.55, 0.3], "
      "[0.55, 0.5], [0.35, 0.5]]}]}";
  size_t n = 0;
  EXPECT_EQ(holostep_plan_json(request_json, nullptr, 0, &n), HOLOSTEP_ERROR_BUFFER_TOO_SMALL);
  std::string text(n, '\0');
  ASSERT_OK(holostep_plan_json(request_json, text.data(), text.size(), &n));
  EXPECT_EQ(text, c_json);

  // The post stands on the straight way: the footprints were led round it, and the plan says so.
  holostep_plan_override overrides[HOLOSTEP_MAX_OVERRIDES];
  size_t count = 0;
  ASSERT_OK(holostep_plan_overrides(plan, overrides, HOLOSTEP_MAX_OVERRIDES, &count));
  bool detour = false;
  for (size_t i = 0; i < count; ++i) {
    if (overrides[i].what == HOLOSTEP_OVERRIDE_OBSTACLE_DETOUR) {
      detour = true;
      EXPECT_GT(overrides[i].used, 0);
      EXPECT_EQ(std::string(overrides[i].limit).rfind("obstacles[", 0), 0u) << overrides[i].limit;
    }
  }
  EXPECT_TRUE(detour) << c_json;
}

TEST_F(ObstacleApi, NoObstaclesIsThePlanOfAnEmptyFloor) {
  const holostep_plan_request r = ahead();
  ASSERT_OK(holostep_plan_create_among_obstacles(model, &r, nullptr, 0, &plan));
  holostep_plan* plain = nullptr;
  ASSERT_OK(holostep_plan_create(model, &r, &plain));
  EXPECT_EQ(json_of(plan), json_of(plain));
  EXPECT_OK(holostep_plan_destroy(plain));
}

TEST_F(ObstacleApi, BadArgumentsAreRefusedByName) {
  const holostep_plan_request r = ahead();
  holostep_obstacle o[HOLOSTEP_MAX_OBSTACLES + 1];
  for (auto& x : o) x = circle(2.0f, 2.0f, 0.1f);
  holostep_plan* p = nullptr;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, nullptr, 2, &p),
                HOLOSTEP_ERROR_NULL_POINTER, "obstacles: NULL");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, nullptr, o, 1, &p),
                HOLOSTEP_ERROR_NULL_POINTER, "request");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, o, 1, nullptr),
                HOLOSTEP_ERROR_NULL_POINTER, "out");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, o, HOLOSTEP_MAX_OBSTACLES + 1, &p),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "obstacle_count: 17");
  holostep_plan_request small = r;
  small.size = 12;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &small, o, 1, &p),
                HOLOSTEP_ERROR_BAD_SIZE, "request");

  holostep_obstacle bad[2] = {circle(2.0f, 2.0f, 0.1f), square(-2.0f, 2.0f, 0.1f)};
  bad[1].shape = 7;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "obstacles[1].shape");
  bad[1] = square(-2.0f, 2.0f, 0.1f);
  bad[1].vertex_count = 2;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "obstacles[1].vertex_count");
  bad[1].vertex_count = HOLOSTEP_MAX_POLYGON_VERTICES + 1;
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "obstacles[1].vertex_count");
  bad[1] = square(-2.0f, 2.0f, 0.1f);
  bad[1].vertices_m[2][0] = std::numeric_limits<float>::infinity();
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_NON_FINITE, "obstacles[1].vertices_m[2][0]");
  bad[1] = square(-2.0f, 2.0f, 0.1f);
  bad[0].radius_m = std::nanf("");
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_NON_FINITE, "obstacles[0].radius_m");
  bad[0] = circle(2.0f, 2.0f, 0.1f);
  bad[0].y_m = -std::numeric_limits<float>::infinity();
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_ERROR_NON_FINITE, "obstacles[0].y_m");
  // Members a shape does not use are not read: a circle's vertices may hold anything.
  bad[0] = circle(2.0f, 2.0f, 0.1f);
  bad[0].vertex_count = -5;
  bad[0].vertices_m[0][0] = std::nanf("");
  EXPECT_OK(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p));
  EXPECT_OK(holostep_plan_destroy(p));

  // The geometry is the planner's to refuse.
  bad[0] = circle(2.0f, 2.0f, -0.1f);
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_PLAN_BAD_OBSTACLE, "obstacles[0].radius_m");
  bad[0] = square(-2.0f, -2.0f, 0.1f);
  std::swap(bad[0].vertices_m[1][0], bad[0].vertices_m[2][0]);  // a bow tie
  std::swap(bad[0].vertices_m[1][1], bad[0].vertices_m[2][1]);
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_PLAN_BAD_OBSTACLE, "obstacles[0].vertices_m");
  bad[0] = circle(3e4f, 0.0f, 0.1f);
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_PLAN_COORDINATE_OUT_OF_RANGE, "obstacles[0].centre_m");
  // Standing in one, or a goal inside one.
  bad[0] = circle(0.0f, 0.0f, 0.05f);
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_PLAN_START_IN_OBSTACLE, "obstacles[0]");
  bad[0] = circle(0.0f, 0.8f, 0.05f);
  EXPECT_STATUS(holostep_plan_create_among_obstacles(model, &r, bad, 2, &p),
                HOLOSTEP_PLAN_NO_CLEAR_PLAN, "obstacles[0].pelvis");
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_PLAN_NO_CLEAR_PLAN), "no_clear_plan");
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_PLAN_BAD_OBSTACLE), "bad_obstacle");
  EXPECT_STREQ(holostep_status_name(HOLOSTEP_PLAN_START_IN_OBSTACLE), "start_in_obstacle");
  EXPECT_STREQ(holostep_status_name(116), "unknown");
}

}  // namespace
}  // namespace holostep::test
