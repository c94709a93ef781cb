// Each refused request has its own status, message and field; a refused request leaves the
// caller's plan untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

PlanResult run(const PlanRequest& r, const HumanLimits& limits = {}, Plan* out = nullptr) {
  Plan plan;
  PlanFootstepsJob job;
  job.request = r;
  job.limits = limits;
  job.output = out != nullptr ? out : &plan;
  return job.Run();
}

TEST(PlanValidation, EachProblemHasItsOwnStatusAndField) {
  const PlanRequest ok = test::request_to(0.2f, 0.3f, 30.0f);
  ASSERT_TRUE(run(ok).ok());

  struct Case {
    const char* name;
    PlanRequest request;
    PlanStatus status;
    const char* field;
  };
  std::vector<Case> cases;
  auto with = [&](const char* name, PlanStatus s, const char* field, auto mutate) {
    PlanRequest r = ok;
    mutate(r);
    cases.push_back({name, r, s, field});
  };
  with("NaN goal", PlanStatus::kNonFiniteInput, "goal.x_m",
       [](PlanRequest& r) { r.goal.position.x = kNaN; });
  with("inf heading", PlanStatus::kNonFiniteInput, "start.left.heading",
       [](PlanRequest& r) { r.start.left.heading_rad = kInf; });
  with("NaN body height", PlanStatus::kNonFiniteInput, "body_height_m",
       [](PlanRequest& r) { r.body_height_m = kNaN; });
  with("NaN variability", PlanStatus::kNonFiniteInput, "options.variability",
       [](PlanRequest& r) { r.options.variability = kNaN; });
  with("zero body height", PlanStatus::kBodyHeightNotPositive, "body_height_m",
       [](PlanRequest& r) { r.body_height_m = 0.0f; });
  with("negative body height", PlanStatus::kBodyHeightNotPositive, "body_height_m",
       [](PlanRequest& r) { r.body_height_m = -1.7f; });
  with("tiny body height", PlanStatus::kBodyHeightImplausible, "body_height_m",
       [](PlanRequest& r) { r.body_height_m = 1e-30f; });
  with("giant", PlanStatus::kBodyHeightImplausible, "body_height_m",
       [](PlanRequest& r) { r.body_height_m = 40.0f; });
  with("far away", PlanStatus::kCoordinateOutOfRange, "start.pelvis.x_m", [](PlanRequest& r) {
    r.start.pelvis.position.x += 1e6f;
    r.start.left.position.x += 1e6f;
    r.start.right.position.x += 1e6f;
  });
  with("crossed", PlanStatus::kFeetCrossed, "start",
       [](PlanRequest& r) { std::swap(r.start.left, r.start.right); });
  with("overlapping", PlanStatus::kFeetOverlapping, "start",
       [](PlanRequest& r) { r.start.left = r.start.right; });
  with("feet wide apart", PlanStatus::kStartOutsideLimits, "start.feet_distance",
       [](PlanRequest& r) {
         r.start.left.position.x = -0.6f;
         r.start.right.position.x = 0.6f;
         r.start.pelvis.position.x = 0.0f;
       });
  with("feet turned apart", PlanStatus::kStartOutsideLimits, "start.feet_yaw", [](PlanRequest& r) {
    r.start.left = {{-0.2f, 0.0f}, 1.1f};  // 126 degrees apart, toes out, not touching
    r.start.right = {{0.2f, 0.0f}, -1.1f};
  });
  with("pelvis far from feet", PlanStatus::kStartOutsideLimits, "start.left",
       [](PlanRequest& r) { r.start.pelvis.position.y = -2.0f; });
  with("goal too far", PlanStatus::kGoalTooFar, "goal",
       [](PlanRequest& r) { r.goal.position.y = 1.2f; });
  with("step count 17", PlanStatus::kBadOption, "options.step_count",
       [](PlanRequest& r) { r.options.step_count = 17; });
  with("step count -2", PlanStatus::kBadOption, "options.step_count",
       [](PlanRequest& r) { r.options.step_count = -2; });
  with("variability 1.5", PlanStatus::kBadOption, "options.variability",
       [](PlanRequest& r) { r.options.variability = 1.5f; });
  with("foot 7", PlanStatus::kBadOption, "options.foot",
       [](PlanRequest& r) { r.options.starting_foot = static_cast<FootOption>(7); });
  with("strategy 9", PlanStatus::kBadOption, "options.strategy",
       [](PlanRequest& r) { r.options.strategy = static_cast<StrategyOption>(9); });
  with("subject without a model", PlanStatus::kBadOption, "options.subject",
       [](PlanRequest& r) { r.options.subject = 0; });

  std::set<PlanStatus> seen;
  for (const Case& c : cases) {
    Plan untouched;
    untouched.step_count = 99;
    const PlanResult r = run(c.request, {}, &untouched);
    EXPECT_EQ(r.status, c.status) << c.name << ": " << to_string(r.status);
    EXPECT_STREQ(r.field, c.field) << c.name;
    EXPECT_EQ(untouched.step_count, 99) << c.name << ": a refused request wrote the plan";
    EXPECT_GT(std::strlen(message(r.status)), 10u);
    seen.insert(r.status);
  }
  EXPECT_EQ(seen.size(),
            9u);  // every request status but kOk, kNoOutput, kBadLimits, kNoFeasiblePlan

  HumanLimits bad;
  bad.max_step_bh = kNaN;
  EXPECT_EQ(run(ok, bad).status, PlanStatus::kBadLimits);
  EXPECT_STREQ(run(ok, bad).field, "max_step_bh");
  bad = HumanLimits{};
  bad.max_body_height_m = 0.1f;
  EXPECT_EQ(run(ok, bad).status, PlanStatus::kBadLimits);

  PlanFootstepsJob no_output;
  no_output.request = ok;
  EXPECT_EQ(no_output.Run().status, PlanStatus::kNoOutput);
}

TEST(PlanValidation, StatusNamesAreDistinct) {
  std::set<std::string> names;
  for (int s = 0; s <= static_cast<int>(PlanStatus::kNoFeasiblePlan); ++s) {
    names.insert(to_string(static_cast<PlanStatus>(s)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(PlanStatus::kNoFeasiblePlan) + 1);
}

TEST(PlanValidation, GoalsUpToTheMaximumAreAcceptedInEveryDirection) {
  const HumanLimits limits;
  EXPECT_GE(limits.max_goal_distance_bh, 0.4f);
  for (int b = 0; b < 360; b += 30) {
    const float r = 0.999f * limits.max_goal_distance_bh * 1.75f;
    const float a = static_cast<float>(b) * 3.14159265f / 180.0f;
    EXPECT_TRUE(run(test::request_to(-r * std::sin(a), r * std::cos(a), 90.0f)).ok()) << b;
  }
}

}  // namespace
}  // namespace holostep::runtime
