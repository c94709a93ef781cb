// The dense grid of the issue: goals up to 0.4 body heights in 2 cm steps (every 15 degrees of
// bearing) x gamma -180..180 in 5 degree steps x both forced starting feet x every strategy. Each
// plan must end at the goal (1 mm, 0.1 degree), keep every limit at every step, never collide or
// cross the feet, and honour the forced options or report the override.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/plan_invariants.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

struct GridCounts {
  long plans = 0, raised = 0, foot_changed = 0, strategy_changed = 0;
  int max_steps = 0;
};

bool has_override(const Plan& p, Override what) {
  for (int i = 0; i < p.override_count; ++i) {
    if (p.overrides[i].what == what) return true;
  }
  return false;
}

// Plans one goal with every forced foot and strategy; returns false after the first failure.
bool plan_all_options(const SteppingModel* model, PlanRequest request, const HumanLimits& limits,
                      GridCounts& counts) {
  const FootOption feet[2] = {FootOption::kLeft, FootOption::kRight};
  const StrategyOption strategies[3] = {StrategyOption::kAuto, StrategyOption::kLineOfSight,
                                        StrategyOption::kShortestPath};
  for (const FootOption foot : feet) {
    for (const StrategyOption strategy : strategies) {
      request.options.starting_foot = foot;
      request.options.strategy = strategy;
      Plan plan;
      PlanFootstepsJob job;
      job.model = model;
      job.request = request;
      job.limits = limits;
      job.output = &plan;
      const PlanResult r = job.Run();
      const auto where = [&] {
        char buf[160];
        std::snprintf(buf, sizeof buf, "goal (%.3f, %.3f) m, gamma %.0f deg, foot %d, strategy %d",
                      request.goal.position.x, request.goal.position.y,
                      request.goal.heading_rad * 180.0 / 3.14159265358979, static_cast<int>(foot),
                      static_cast<int>(strategy));
        return std::string(buf);
      };
      if (!r.ok()) {
        ADD_FAILURE() << where() << ": " << to_string(r.status) << " " << r.field;
        return false;
      }
      ++counts.plans;
      const std::string limits_broken = test::check_limits(plan, limits);
      if (!limits_broken.empty()) {
        ADD_FAILURE() << where() << ": " << limits_broken;
        return false;
      }
      const GroundPose goal_world = compose(request.start.pelvis, request.goal);
      const std::string goal_missed = test::check_goal(plan, goal_world);
      if (!goal_missed.empty()) {
        ADD_FAILURE() << where() << ": " << goal_missed;
        return false;
      }
      const Foot wanted = foot == FootOption::kLeft ? Foot::kLeft : Foot::kRight;
      if (plan.step_count > 0 && plan.starting_foot != wanted &&
          !has_override(plan, Override::kStartingFootChanged)) {
        ADD_FAILURE() << where() << ": forced foot not honoured and no override";
        return false;
      }
      if (strategy != StrategyOption::kAuto && plan.step_count > 0) {
        const Strategy s = strategy == StrategyOption::kLineOfSight ? Strategy::kLineOfSight
                                                                    : Strategy::kShortestPath;
        if (plan.strategy != s && !has_override(plan, Override::kStrategyChanged)) {
          ADD_FAILURE() << where() << ": forced strategy not honoured and no override";
          return false;
        }
      }
      if (plan.step_count != plan.footprint_count) {
        ADD_FAILURE() << where() << ": step_count differs from the footprints";
        return false;
      }
      counts.raised += has_override(plan, Override::kStepCountRaised);
      counts.foot_changed += has_override(plan, Override::kStartingFootChanged);
      counts.strategy_changed += has_override(plan, Override::kStrategyChanged);
      counts.max_steps = std::max(counts.max_steps, plan.step_count);
    }
  }
  return true;
}

void run_grid(const SteppingModel* model, bool offset_start, int bearing_step_deg,
              int gamma_step_deg) {
  const float bh = offset_start ? 1.86f : 1.75f;
  const HumanLimits limits = default_limits(model, kPopulationSubject);
  GridCounts counts;
  const int rings = static_cast<int>(std::floor(0.4f * bh / 0.02f + 1e-4f));
  for (int ring = 0; ring <= rings; ++ring) {
    const float r = 0.02f * static_cast<float>(ring);
    for (int bearing = 0; bearing < 360; bearing += bearing_step_deg) {
      if (ring == 0 && bearing > 0) break;
      const float b = static_cast<float>(bearing) * 3.14159265f / 180.0f;
      for (int gamma = -180; gamma <= 180; gamma += gamma_step_deg) {
        const float dx = -r * std::sin(b);
        const float dy = r * std::cos(b);
        const PlanRequest q =
            offset_start ? test::request_from_offset_start(dx, dy, static_cast<float>(gamma), bh)
                         : test::request_to(dx, dy, static_cast<float>(gamma), bh);
        if (!plan_all_options(model, q, limits, counts)) return;
      }
    }
  }
  std::printf(
      "[ grid    ] %s: %ld plans: %ld with the step count raised, %ld with the foot changed, "
      "%ld with the strategy changed; at most %d moves\n",
      model != nullptr ? "model" : "rule-only", counts.plans, counts.raised, counts.foot_changed,
      counts.strategy_changed, counts.max_steps);
}

TEST(PlanGrid, RuleOnlyEveryGoalEveryForcedOptionKeepsTheLimitsAndEndsAtTheGoal) {
  run_grid(nullptr, false, 15, 5);
}

TEST(PlanGrid, RuleOnlyFromAStartWithTheCapturesFootOffsets) { run_grid(nullptr, true, 30, 15); }

TEST(PlanGrid, BuiltInModelEveryGoalEveryForcedOption) {
  const auto model = load_default_model();
  ASSERT_TRUE(model.ok()) << model.error().message();
  run_grid(model.value().get(), false, 30, 5);
}

// The model fitted on the EPFL trials: exemplars warped over the whole grid.
TEST(PlanGrid, FittedModelEveryGoalEveryForcedOption) {
  HOLOSTEP_EPFL_MODEL(model);
  run_grid(model.get(), false, 15, 5);
  run_grid(model.get(), true, 30, 15);
}

}  // namespace
}  // namespace holostep::runtime
