// Random and adversarial requests: a valid one gives a finite plan within the limits that ends at
// its goal; a bad one gives its error. Never a NaN, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"
#include "tests/planner/plan_invariants.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

bool finite_plan(const Plan& p) {
  const auto ok = [](float v) { return std::isfinite(v); };
  bool f = ok(p.duration_s) && ok(p.p_left);
  for (int j = 0; j < p.footprint_count; ++j) {
    const Footprint& x = p.footprints[j];
    f = f && ok(x.pose.position.x) && ok(x.pose.position.y) && ok(x.pose.heading_rad) &&
        ok(x.lift_s) && ok(x.land_s);
  }
  for (int k = 0; k < p.pelvis.key_count; ++k) {
    const PelvisKey& key = p.pelvis.keys[k];
    f = f && ok(key.t_s) && ok(key.pose.position.x) && ok(key.pose.position.y) &&
        ok(key.pose.heading_rad) && ok(key.velocity_mps.x) && ok(key.velocity_mps.y) &&
        ok(key.yaw_rate_radps);
  }
  for (const float q : p.p_step_count) f = f && ok(q);
  return f;
}

// A plausible random start: pelvis anywhere within 100 m, feet side by side with random gap,
// toe-out, offset and body height.
PlanRequest random_request(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  PlanRequest r;
  r.body_height_m = 1.2f + 0.9f * u(rng);
  const float bh = r.body_height_m;
  const GroundPose pelvis{{200.0f * u(rng) - 100.0f, 200.0f * u(rng) - 100.0f},
                          20.0f * u(rng) - 10.0f};
  const float gap = (0.11f + 0.08f * u(rng)) * bh;
  const float ahead = (0.1f * u(rng) - 0.02f) * bh;
  const float side = (0.04f * u(rng) - 0.02f) * bh;
  const float toe = 0.3f * u(rng) - 0.1f;
  r.start.pelvis = pelvis;
  r.start.left = compose(pelvis, {{side - 0.5f * gap, ahead}, toe});
  r.start.right = compose(pelvis, {{side + 0.5f * gap, ahead}, -toe});
  const float dist = 0.6f * bh * std::sqrt(u(rng));
  const float bearing = 6.2831853f * u(rng);
  r.goal = {{-dist * std::sin(bearing), dist * std::cos(bearing)}, 6.2831853f * u(rng) - 3.14159f};
  r.goal_frame = u(rng) < 0.5f ? GoalFrame::kStartPelvis : GoalFrame::kWorld;
  if (r.goal_frame == GoalFrame::kWorld) r.goal = compose(pelvis, r.goal);
  r.options.starting_foot = static_cast<FootOption>(rng() % 3);
  r.options.strategy = static_cast<StrategyOption>(rng() % 3);
  r.options.placement = static_cast<PlacementOption>(rng() % 2);
  r.options.step_count = rng() % 3 == 0 ? static_cast<int>(rng() % 17) : kAutoStepCount;
  r.options.seed = rng();
  r.options.variability = u(rng);
  return r;
}

TEST(PlanProperty, RandomValidRequestsGiveFinitePlansWithinTheLimitsAtTheirGoal) {
  std::mt19937_64 rng(20261220);
  int planned = 0;
  for (int i = 0; i < 20000; ++i) {
    const PlanRequest r = random_request(rng);
    Plan plan;
    PlanFootstepsJob job;
    job.request = r;
    job.output = &plan;
    const PlanResult res = job.Run();
    ASSERT_TRUE(res.ok()) << i << ": " << to_string(res.status) << " " << res.field;
    ++planned;
    ASSERT_TRUE(finite_plan(plan)) << i;
    const std::string broken = test::check_limits(plan, job.limits);
    ASSERT_EQ(broken, "") << i;
    const GroundPose goal_world =
        r.goal_frame == GoalFrame::kWorld ? r.goal : compose(r.start.pelvis, r.goal);
    ASSERT_EQ(test::check_goal(plan, goal_world), "") << i;
    if (r.options.step_count != kAutoStepCount) {
      // A forced count is used or raised, and a raise is reported.
      ASSERT_GE(plan.step_count, r.options.step_count) << i;
      if (plan.step_count > r.options.step_count) {
        ASSERT_GE(plan.override_count, 1) << i;
      }
    }
    Plan back;
    ASSERT_TRUE(parse_plan_json(plan_to_json(plan), back).ok) << i;
  }
  EXPECT_EQ(planned, 20000);
}

TEST(PlanProperty, AdversarialNumbersGiveTheirErrorNeverNaN) {
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::max(),
                            -std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::min(),
                            1e-30f,
                            -1e-30f,
                            1e30f,
                            0.0f,
                            -0.0f,
                            1e5f,
                            3.14159265f,
                            -1.0f};
  std::mt19937_64 rng(7);
  int errors = 0, plans = 0;
  for (int i = 0; i < 20000; ++i) {
    PlanRequest r = random_request(rng);
    // Overwrite one to three numbers of the request with a special value.
    float* fields[] = {&r.body_height_m,           &r.start.pelvis.position.x,
                       &r.start.pelvis.position.y, &r.start.pelvis.heading_rad,
                       &r.start.left.position.x,   &r.start.left.position.y,
                       &r.start.left.heading_rad,  &r.start.right.position.x,
                       &r.start.right.position.y,  &r.start.right.heading_rad,
                       &r.goal.position.x,         &r.goal.position.y,
                       &r.goal.heading_rad,        &r.options.variability};
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) *fields[rng() % 14] = specials[rng() % 15];
    if (rng() % 10 == 0) r.start.left = r.start.right;  // degenerate feet
    if (rng() % 10 == 0) r.options.step_count = static_cast<int>(rng() % 40) - 10;
    Plan plan;
    PlanFootstepsJob job;
    job.request = r;
    job.output = &plan;
    const PlanResult res = job.Run();
    if (!res.ok()) {
      ++errors;
      ASSERT_NE(res.field, nullptr);
      continue;
    }
    ++plans;
    ASSERT_TRUE(finite_plan(plan)) << i;
    ASSERT_EQ(test::check_limits(plan, job.limits), "") << i;
  }
  EXPECT_GT(errors, 1000);
  EXPECT_GT(plans, 100);
  std::printf("[ property ] adversarial: %d refused with their status, %d planned\n", errors,
              plans);
}

}  // namespace
}  // namespace holostep::runtime
