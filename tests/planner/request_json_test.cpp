// The plan request JSON of `holostep plan` and the C plugin: every option, its defaults, and a
// named error for every bad key or value.
#include "runtime/planner/request_json.h"

#include <gtest/gtest.h>

#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"

namespace holostep::runtime {
namespace {

TEST(RequestJson, ReadsEveryOption) {
  PlanRequestSpec s;
  const RequestParseResult r = parse_plan_request_json(
      R"({"to": [0.1, 0.5, -90], "body_height_m": 1.6, "foot": "right", "steps": 4,
          "strategy": "line_of_sight", "placement": "rule", "seed": 18446744073709551615,
          "variability": 0.25, "subject": "12",
          "from": {"pelvis": [1, 2, 90], "left": [0.9, 2.1, 95], "right": [1.1, 1.9, 85]}})",
      s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(s.request.goal_frame, GoalFrame::kStartPelvis);
  EXPECT_FLOAT_EQ(s.request.goal.position.y, 0.5f);
  EXPECT_NEAR(s.request.goal.heading_rad, -1.5707963f, 1e-6);
  EXPECT_FLOAT_EQ(s.request.body_height_m, 1.6f);
  EXPECT_EQ(s.request.options.starting_foot, FootOption::kRight);
  EXPECT_EQ(s.request.options.step_count, 4);
  EXPECT_EQ(s.request.options.strategy, StrategyOption::kLineOfSight);
  EXPECT_EQ(s.request.options.placement, PlacementOption::kRule);
  EXPECT_EQ(s.request.options.seed, 18446744073709551615ull);
  EXPECT_FLOAT_EQ(s.request.options.variability, 0.25f);
  EXPECT_EQ(s.subject, "12");
  EXPECT_TRUE(s.has_start);
  EXPECT_FLOAT_EQ(s.request.start.left.position.x, 0.9f);
}

TEST(RequestJson, DefaultsAreTheCliDefaults) {
  PlanRequestSpec s;
  ASSERT_TRUE(parse_plan_request_json(R"({"to_world": [0, 0.3, 10]})", s).ok);
  EXPECT_EQ(s.request.goal_frame, GoalFrame::kWorld);
  EXPECT_FLOAT_EQ(s.request.body_height_m, 1.75f);
  EXPECT_EQ(s.request.options.starting_foot, FootOption::kAuto);
  EXPECT_EQ(s.request.options.step_count, kAutoStepCount);
  EXPECT_EQ(s.request.options.strategy, StrategyOption::kAuto);
  EXPECT_EQ(s.request.options.seed, 0u);
  EXPECT_FLOAT_EQ(s.request.options.variability, 0.0f);
  EXPECT_FALSE(s.has_start);
}

TEST(RequestJson, EveryBadValueIsNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({})", "to"},
      {R"({"to": [1, 2]})", "to"},
      {R"({"to": [1, 2, "x"]})", "to"},
      {R"({"to": [1, 2, 3], "to_world": [1, 2, 3]})", "to"},
      {R"({"to": [1, 2, 3], "foot": "both"})", "foot"},
      {R"({"to": [1, 2, 3], "steps": 17})", "steps"},
      {R"({"to": [1, 2, 3], "steps": -1})", "steps"},
      {R"({"to": [1, 2, 3], "steps": 2.5})", "steps"},
      {R"({"to": [1, 2, 3], "strategy": "walk"})", "strategy"},
      {R"({"to": [1, 2, 3], "variability": 2})", "variability"},
      {R"({"to": [1, 2, 3], "seed": -3})", "seed"},
      {R"({"to": [1, 2, 3], "seed": 1.5})", "seed"},
      {R"({"to": [1, 2, 3], "body_height_m": "tall"})", "body_height_m"},
      {R"({"to": [1, 2, 3], "from": {"pelvis": [0, 0, 0]}})", "from.left"},
      {R"({"to": [1, 2, 3], "from": {"pelvis": [0, 0, 0], "left": [0, 0, 0], "right": [0, 0, 0], "head": 1}})",
       "from.head"},
      {R"({"to": [1, 2, 3], "speed": 1})", "speed"},
      {R"({"to": [1e39, 2, 3]})", "to[0]"},
      {R"([1, 2, 3])", "request"},
      {R"({"to": )", "not JSON"},
  };
  for (const auto& [text, field] : cases) {
    PlanRequestSpec s;
    const RequestParseResult r = parse_plan_request_json(text, s);
    EXPECT_FALSE(r.ok) << text;
    EXPECT_EQ(r.error.rfind(field, 0), 0u) << text << " -> " << r.error;
  }
}

TEST(PlanService, RequestJsonGivesThePlanOrItsError) {
  const JsonPlanOutcome ok = plan_json_for_request(R"({"to": [0.2, 0.3, 45]})", nullptr);
  ASSERT_TRUE(ok.ok) << ok.error;
  Plan plan;
  ASSERT_TRUE(parse_plan_json(ok.json, plan).ok);
  EXPECT_NEAR(plan.final_pose.pelvis.position.x, 0.2f, 1e-6f);
  const JsonPlanOutcome far = plan_json_for_request(R"({"to": [3, 3, 0]})", nullptr);
  EXPECT_FALSE(far.ok);
  EXPECT_EQ(far.status, PlanStatus::kGoalTooFar);
  EXPECT_EQ(far.error.rfind("goal_too_far: ", 0), 0u) << far.error;
  const JsonPlanOutcome bad = plan_json_for_request(R"({"to": [0.2, 0.3]})", nullptr);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.error.rfind("request: to", 0), 0u) << bad.error;
  const JsonPlanOutcome subject =
      plan_json_for_request(R"({"to": [0.2, 0.3, 0], "subject": "7"})", nullptr);
  EXPECT_FALSE(subject.ok);
  EXPECT_EQ(subject.status, PlanStatus::kBadOption);
}

}  // namespace
}  // namespace holostep::runtime
