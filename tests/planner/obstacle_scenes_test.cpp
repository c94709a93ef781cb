// The aims on generated scenes (obstacle_scenes.h; docs/validation.md, "Obstacles"): at
// least 90 % of the scenes planned and at least 80 % of those whose obstacle-free plan collides
// solved clear, with no model and with the built-in model.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "runtime/model/model_loader.h"
#include "runtime/planner/obstacle_clearance.h"
#include "tests/planner/obstacle_scenes.h"

namespace holostep::test {
namespace {

using namespace holostep::runtime;

struct SceneFigures {
  int scenes = 0;
  int planned = 0;
  int colliding = 0;        // the obstacle-free plan comes too near an obstacle
  int solved = 0;           // ... and the plan among obstacles is clear
  int detoured = 0;         // plans led round an obstacle
  int variant_changed = 0;  // plans whose foot, strategy or count differs from the free plan's
};

SceneFigures run_scenes(const SteppingModel* model, SceneKind kind, int count) {
  SceneFigures f;
  PlanFootstepsJob job;
  job.model = model;
  job.limits = default_limits(model, kPopulationSubject);
  Plan plan;
  Plan free_plan;
  for (int i = 0; i < count; ++i) {
    const ObstacleScene s = obstacle_scene(kind, 1, i);
    ++f.scenes;
    job.request = s.request;
    job.output = &plan;
    const PlanResult r = job.Run();
    job.request.obstacles = ObstacleSet{};
    job.output = &free_plan;
    const bool free_ok = job.Run().ok();
    const bool collides =
        free_ok &&
        !plan_clearance(free_plan, s.request.obstacles, s.request.clearances, job.limits).clear();
    f.colliding += collides;
    if (!r.ok()) continue;
    ++f.planned;
    f.solved += collides;
    for (int k = 0; k < plan.override_count; ++k) {
      f.detoured += plan.overrides[k].what == Override::kObstacleDetour;
    }
    f.variant_changed += free_ok && (plan.starting_foot != free_plan.starting_foot ||
                                     plan.step_count != free_plan.step_count ||
                                     plan.strategy != free_plan.strategy);
  }
  return f;
}

void report(const char* model, const char* kind, const SceneFigures& f) {
  std::printf(
      "%-8s %-8s scenes %4d  planned %5.1f %%  colliding %4d  solved %5.1f %%  detoured %4d  "
      "variant changed %4d\n",
      model, kind, f.scenes, 100.0 * f.planned / f.scenes, f.colliding,
      f.colliding ? 100.0 * f.solved / f.colliding : 100.0, f.detoured, f.variant_changed);
}

TEST(ObstacleScenes, AimsOnGeneratedScenes) {
  const ModelPtr builtin = load_default_model().value();
  const SteppingModel* models[2] = {nullptr, builtin.get()};
  const char* names[2] = {"rules", "built-in"};
  for (int m = 0; m < 2; ++m) {
    SceneFigures all;
    for (const SceneKind kind : {SceneKind::kCircles, SceneKind::kPost}) {
      const SceneFigures f = run_scenes(models[m], kind, 1000);
      report(names[m], kind == SceneKind::kCircles ? "circles" : "posts", f);
      all.scenes += f.scenes;
      all.planned += f.planned;
      all.colliding += f.colliding;
      all.solved += f.solved;
    }
    report(names[m], "all", all);
    EXPECT_GE(all.planned, 0.9 * all.scenes) << names[m];
    EXPECT_GE(all.solved, 0.8 * all.colliding) << names[m];
  }
}

}  // namespace
}  // namespace holostep::test
