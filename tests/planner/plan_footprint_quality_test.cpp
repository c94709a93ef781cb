// Every footprint of a plan does something: it moves its foot more than 1 mm or turns it more
// than 0.5 degrees (no "pivot" that leaves the foot where it stood), it turns the foot no more
// than max_step_turn_deg and moves it no farther than max_step_bh. Measured from the plan's
// footprints over a grid of goals (distance to 0.4 body heights in 2 cm rings, bearings every 15
// degrees, gamma every 15 degrees to +-180 inclusive) with both strategies forced and the
// starting foot forced either way or auto, with no model, the built-in model and (when the
// shared data is there) the model fitted on the EPFL trials. Then the line-of-sight half turn
// toward a goal straight behind, which used to take 12 moves, four of them null.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/plan_invariants.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr double kNullMoveM = 0.001;
constexpr double kNullTurnDeg = 0.5;

struct Quality {
  long plans = 0, footprints = 0, raised = 0;
  int max_steps = 0;
  double max_turn_deg = 0.0, max_step_m = 0.0, min_activity = 1e9;
};

// The first defect of the plan's footprints, or "".
std::string footprint_defect(const Plan& plan, const HumanLimits& limits, Quality& q) {
  test::P2 feet[2] = {test::p2(plan.start.left), test::p2(plan.start.right)};
  for (int j = 0; j < plan.footprint_count; ++j) {
    const Footprint& fp = plan.footprints[j];
    const int i = fp.foot == Foot::kLeft ? 0 : 1;
    const test::P2 to = test::p2(fp.pose);
    const double moved_m = std::hypot(to.x - feet[i].x, to.y - feet[i].y);
    const double turned_deg = std::abs(test::deg(test::wrap(to.h - feet[i].h)));
    feet[i] = to;
    q.max_turn_deg = std::max(q.max_turn_deg, turned_deg);
    q.max_step_m = std::max(q.max_step_m, moved_m);
    q.min_activity =
        std::min(q.min_activity, std::max(moved_m / kNullMoveM, turned_deg / kNullTurnDeg));
    const std::string m = "footprint " + std::to_string(j + 1) + " ";
    if (moved_m <= kNullMoveM && turned_deg <= kNullTurnDeg) {
      return m + "is a null move (" + std::to_string(moved_m * 1000.0) + " mm, " +
             std::to_string(turned_deg) + " deg)";
    }
    if (turned_deg > limits.max_step_turn_deg + 1e-3) {
      return m + "turns " + std::to_string(turned_deg) + " deg, beyond max_step_turn_deg " +
             std::to_string(limits.max_step_turn_deg);
    }
    if (moved_m > limits.max_step_bh * plan.body_height_m + 1e-4) {
      return m + "moves " + std::to_string(moved_m) + " m, beyond max_step_bh";
    }
  }
  return "";
}

bool raised(const Plan& p) {
  for (int i = 0; i < p.override_count; ++i) {
    if (p.overrides[i].what == Override::kStepCountRaised) return true;
  }
  return false;
}

void sweep(const SteppingModel* model, const char* name) {
  const float bh = 1.75f;
  const HumanLimits limits = default_limits(model, kPopulationSubject);
  const FootOption feet[3] = {FootOption::kAuto, FootOption::kLeft, FootOption::kRight};
  const StrategyOption strategies[2] = {StrategyOption::kLineOfSight,
                                        StrategyOption::kShortestPath};
  Quality q;
  const int rings = static_cast<int>(std::floor(0.4f * bh / 0.02f + 1e-4f));
  int failures = 0;
  int failures_by_strategy[2] = {0, 0};
  for (int ring = 0; ring <= rings; ++ring) {
    const float r = 0.02f * static_cast<float>(ring);
    for (int bearing = 0; bearing < 360; bearing += 15) {
      if (ring == 0 && bearing > 0) break;
      const float b = static_cast<float>(bearing) * 3.14159265f / 180.0f;
      for (int gamma = -180; gamma <= 180; gamma += 15) {
        for (const FootOption foot : feet) {
          for (const StrategyOption strategy : strategies) {
            PlanRequest request =
                test::request_to(-r * std::sin(b), r * std::cos(b), static_cast<float>(gamma), bh);
            request.options.starting_foot = foot;
            request.options.strategy = strategy;
            Plan plan;
            PlanFootstepsJob job;
            job.model = model;
            job.request = request;
            job.limits = limits;
            job.output = &plan;
            const PlanResult result = job.Run();
            std::string defect = result.ok()
                                     ? footprint_defect(plan, limits, q)
                                     : std::string(to_string(result.status)) + " " + result.field;
            if (!defect.empty())
              ++failures_by_strategy[strategy == StrategyOption::kLineOfSight ? 0 : 1];
            if (!defect.empty() && failures++ < 10) {
              ADD_FAILURE() << name << ": goal " << r << " m at bearing " << bearing
                            << " deg, gamma " << gamma << " deg, foot " << static_cast<int>(foot)
                            << ", strategy " << static_cast<int>(strategy) << ": " << defect;
            }
            ++q.plans;
            q.footprints += plan.footprint_count;
            q.raised += raised(plan);
            q.max_steps = std::max(q.max_steps, plan.step_count);
          }
        }
      }
    }
  }
  EXPECT_EQ(failures, 0) << name;
  std::printf(
      "[ quality ] %s: %ld plans, %ld footprints, %ld with the count raised, at most %d moves; "
      "largest turn %.1f deg (limit %.1f), largest move %.3f m (limit %.3f); least active "
      "footprint %.1fx the null threshold; %d defective plans (line of sight %d, shortest path "
      "%d)\n",
      name, q.plans, q.footprints, q.raised, q.max_steps, q.max_turn_deg, limits.max_step_turn_deg,
      q.max_step_m, limits.max_step_bh * bh, q.min_activity, failures, failures_by_strategy[0],
      failures_by_strategy[1]);
}

TEST(PlanFootprintQuality, RuleOnlyGridHasNoNullOrOversizedFootprint) {
  sweep(nullptr, "rule-only");
}

TEST(PlanFootprintQuality, BuiltInModelGridHasNoNullOrOversizedFootprint) {
  const auto model = load_default_model();
  ASSERT_TRUE(model.ok()) << model.error().message();
  sweep(model.value().get(), "built-in model");
}

TEST(PlanFootprintQuality, FittedModelGridHasNoNullOrOversizedFootprint) {
  HOLOSTEP_EPFL_MODEL(model);
  sweep(model.get(), "fitted model");
}

// The lead's case: the pelvis 0.8 m straight behind, ending turned 180 degrees, line of sight
// forced: turn to face the goal, walk 0.8 m, no final turn.
Plan plan_far_behind(const SteppingModel* model, FootOption foot) {
  PlanRequest request = test::request_to(0.0f, -0.8f, 180.0f, 1.75f);
  request.options.strategy = StrategyOption::kLineOfSight;
  request.options.starting_foot = foot;
  Plan plan;
  PlanFootstepsJob job;
  job.model = model;
  job.request = request;
  job.limits = default_limits(model, kPopulationSubject);
  job.output = &plan;
  EXPECT_TRUE(job.Run().ok());
  return plan;
}

TEST(PlanFootprintQuality, LineOfSightHalfTurnTowardAGoalBehindTakesFewMoves) {
  const auto loaded = load_default_model();
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  const SteppingModel* models[2] = {nullptr, loaded.value().get()};
  for (const SteppingModel* model : models) {
    const HumanLimits limits = default_limits(model, kPopulationSubject);
    for (const FootOption foot : {FootOption::kAuto, FootOption::kLeft, FootOption::kRight}) {
      const Plan plan = plan_far_behind(model, foot);
      Quality q;
      EXPECT_EQ(footprint_defect(plan, limits, q), "");
      // A half turn in place takes 4 moves (stepping.md item 4) and 0.8 m of walking two more at
      // most (each move up to 0.5 bh = 0.875 m, each foot walking 0.8 m once): 6 at most, where
      // the planner used to take 12.
      EXPECT_LE(plan.step_count, 6)
          << (model != nullptr ? "model" : "rule-only") << ", foot " << static_cast<int>(foot);
      std::printf("[ behind  ] %s, foot %d: %d moves, largest turn %.1f deg\n",
                  model != nullptr ? "model" : "rule-only", static_cast<int>(foot), plan.step_count,
                  q.max_turn_deg);
    }
  }
}

}  // namespace
}  // namespace holostep::runtime
