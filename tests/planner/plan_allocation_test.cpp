// A plan call allocates nothing: every operator new of this test binary is counted (the
// replacement lives in this file alone, so the code it counts cannot inline around it).
#include <gtest/gtest.h>

#include "tests/support/counting_operator_new.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/obstacle_scenes.h"
#include "tests/planner/plan_request_fixtures.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

HOLOSTEP_COUNT_GLOBAL_NEW(g_allocations)

namespace holostep::runtime {
namespace {

long plan_allocations(const SteppingModel* model) {
  PlanFootstepsJob job;
  job.model = model;
  job.limits = default_limits(model, kPopulationSubject);
  Plan plan;
  job.output = &plan;
  long during = 0;
  for (int g = -180; g <= 180; g += 20) {
    for (int b = 0; b < 360; b += 40) {
      for (const float r : {0.0f, 0.2f, 0.45f, 0.69f}) {
        const float a = static_cast<float>(b) * 3.14159265f / 180.0f;
        job.request = test::request_to(-r * std::sin(a), r * std::cos(a), static_cast<float>(g));
        job.request.options.variability = static_cast<float>(b) / 360.0f;
        job.request.options.step_count = g % 60 == 0 ? kAutoStepCount : (b / 40) % 7;
        const long before = g_allocations.load();
        const PlanResult res = job.Run();
        during += g_allocations.load() - before;
        EXPECT_TRUE(res.ok());
      }
    }
  }
  return during;
}

TEST(PlanAllocation, CounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* v = new std::vector<int>(100);
  EXPECT_GE(g_allocations.load() - before, 2);
  delete v;
}

TEST(PlanAllocation, APlanCallAllocatesNothing) {
  EXPECT_EQ(plan_allocations(nullptr), 0);
  const auto builtin = load_default_model();
  ASSERT_TRUE(builtin.ok());
  EXPECT_EQ(plan_allocations(builtin.value().get()), 0);
  HOLOSTEP_EPFL_MODEL(model);
  EXPECT_EQ(plan_allocations(model.get()), 0);
}

// Among obstacles too (the variants, repairs and detours work in fixed arrays): the generated
// scenes of docs/validation.md, each kind, planned or refused.
TEST(PlanAllocation, PlanningAmongObstaclesAllocatesNothing) {
  const auto builtin = load_default_model();
  ASSERT_TRUE(builtin.ok());
  for (const SteppingModel* model :
       {static_cast<const SteppingModel*>(nullptr), builtin.value().get()}) {
    PlanFootstepsJob job;
    job.model = model;
    job.limits = default_limits(model, kPopulationSubject);
    Plan plan;
    job.output = &plan;
    long during = 0;
    int planned = 0;
    for (const auto kind :
         {test::SceneKind::kCircles, test::SceneKind::kPost, test::SceneKind::kSixteenCircles}) {
      for (int i = 0; i < 100; ++i) {
        job.request = test::obstacle_scene(kind, 3, i).request;
        const long before = g_allocations.load();
        planned += job.Run().ok();
        during += g_allocations.load() - before;
      }
    }
    EXPECT_EQ(during, 0);
    EXPECT_GT(planned, 200);
  }
}

}  // namespace
}  // namespace holostep::runtime
