// The published facts on human stepping (../shared/reference/stepping.md) that plans must show,
// with the model fitted on the EPFL trials and with the rules alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

Plan plan_of(const SteppingModel* model, const PlanRequest& r) {
  Plan plan;
  PlanFootstepsJob job;
  job.model = model;
  job.request = r;
  job.limits = default_limits(model, kPopulationSubject);
  job.output = &plan;
  const PlanResult res = job.Run();
  EXPECT_TRUE(res.ok()) << to_string(res.status);
  return plan;
}

// Item 4 and 5: a half turn at rest takes 2 to 4 moves, and a larger turn never fewer moves.
void turns_in_place(const SteppingModel* model) {
  for (const float side : {1.0f, -1.0f}) {
    int previous = 0;
    for (const float turn : {90.0f, 135.0f, 180.0f}) {
      const Plan p = plan_of(model, test::request_to(0.0f, 0.0f, side * turn));
      if (turn == 180.0f) {
        EXPECT_GE(p.step_count, 2);
        EXPECT_LE(p.step_count, 4) << "180 degrees in place";
      }
      EXPECT_GE(p.step_count, previous) << side * turn << " degrees takes fewer moves";
      previous = p.step_count;
    }
  }
}

TEST(SteppingFacts, HalfTurnInAtMostFourMovesAndMonotoneInTheTurn) {
  turns_in_place(nullptr);
  HOLOSTEP_EPFL_MODEL(model);
  turns_in_place(model.get());
}

// Item 7: planned turns open with the foot on the turn's side (step turns), in most plans.
TEST(SteppingFacts, TurnsOpenWithTheTurnSideFoot) {
  HOLOSTEP_EPFL_MODEL(model);
  int same = 0, total = 0;
  for (int turn = 45; turn <= 135; turn += 15) {
    for (const int sign : {1, -1}) {
      for (float dy = 0.0f; dy <= 0.21f; dy += 0.07f) {
        const Plan p = plan_of(model.get(), test::request_to(0.0f, dy, sign * turn));
        same += (p.starting_foot == Foot::kLeft) == (sign > 0);
        ++total;
      }
    }
  }
  std::printf("[ facts   ] turn-side first foot in %d of %d planned turns\n", same, total);
  EXPECT_GT(same, total / 2);
}

// Item 12: the weight shifts toward the stance foot for at least 0.3 s before the first foot-off;
// item 9: the pelvis has begun to turn by then.
TEST(SteppingFacts, WeightShiftBeforeTheFirstFootOff) {
  HOLOSTEP_EPFL_MODEL(model);
  for (const float turn : {-90.0f, 45.0f, 120.0f}) {
    const Plan p = plan_of(model.get(), test::request_to(0.2f, 0.3f, turn));
    ASSERT_GT(p.step_count, 0);
    const float t = p.footprints[0].lift_s;
    EXPECT_GE(t, 0.3f);
    const PelvisSample at_lift = evaluate_pelvis(p.pelvis, t);
    const GroundPose& stance = p.footprints[0].foot == Foot::kLeft ? p.start.right : p.start.left;
    const GroundPose pelvis_local = relative(p.start.pelvis, at_lift.pose);
    const GroundPose stance_local = relative(p.start.pelvis, stance);
    EXPECT_GT(pelvis_local.position.x * stance_local.position.x, 0.0f)
        << "the pelvis moves toward the stance foot";
    EXPECT_GT(at_lift.pose.heading_rad * turn, 0.0f) << "the pelvis turns before the feet";
  }
}

// Item 17: small steps come at about 2 Hz (a move every 0.35 to 0.8 s); item 18: side steps
// average at most 0.6 m/s; item 14: the last two moves close the feet side by side at the goal
// (check_goal in the grid and property tests) within the last two moves.
TEST(SteppingFacts, RhythmAndSideStepSpeed) {
  HOLOSTEP_EPFL_MODEL(model);
  std::vector<float> periods;
  for (int b = 0; b < 360; b += 45) {
    const float a = static_cast<float>(b) * 3.14159265f / 180.0f;
    const Plan p =
        plan_of(model.get(), test::request_to(-0.4f * std::sin(a), 0.4f * std::cos(a), 0.0f));
    for (int j = 1; j < p.footprint_count; ++j) {
      periods.push_back(p.footprints[j].land_s - p.footprints[j - 1].land_s);
    }
  }
  std::sort(periods.begin(), periods.end());
  const float median = periods[periods.size() / 2];
  EXPECT_GE(median, 0.35f);
  EXPECT_LE(median, 0.8f);
  for (const float side : {-0.45f, 0.45f}) {
    const Plan p = plan_of(model.get(), test::request_to(side, 0.0f, 0.0f));
    const float moving = p.footprints[p.footprint_count - 1].land_s - p.footprints[0].lift_s;
    EXPECT_LE(std::abs(side) / moving, 0.6f) << "side steps at " << std::abs(side) / moving;
  }
}

}  // namespace
}  // namespace holostep::runtime
