// The aims on generated scenes (obstacle_scenes.h; docs/validation.md, "Obstacles"): at
// least 90 % of the scenes planned and at least 80 % of those whose obstacle-free plan collides
// solved clear, with no model and with the built-in model (the CLI's default); the scenes with
// 16 circles are reported beside them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/obstacle_clearance.h"
#include "tests/planner/obstacle_scenes.h"

namespace holostep::test {
namespace {

using namespace holostep::runtime;

struct SceneFigures {
  int scenes = 0;
  int planned = 0;
  int colliding = 0;          // the obstacle-free plan comes too near an obstacle
  int solved = 0;             // ... and the plan among obstacles is clear
  int detoured = 0;           // plans whose footprints were moved off their placement
  int variant_changed = 0;    // plans whose foot, strategy or count differs from the free plan's
  int other_refusals = 0;     // refusals other than no_clear_plan (none expected)
  std::vector<int> moved_mm;  // the detours' largest footprint move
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
    if (!r.ok()) {
      f.other_refusals += r.status != PlanStatus::kNoClearPlan;
      continue;
    }
    ++f.planned;
    f.solved += collides;
    for (int k = 0; k < plan.override_count; ++k) {
      if (plan.overrides[k].what != Override::kObstacleDetour) continue;
      ++f.detoured;
      f.moved_mm.push_back(plan.overrides[k].used);
    }
    f.variant_changed +=
        free_ok && (plan.starting_foot != free_plan.starting_foot ||
                    plan.step_count != free_plan.step_count || plan.strategy != free_plan.strategy);
  }
  return f;
}

void report(const char* model, const char* kind, SceneFigures f) {
  std::sort(f.moved_mm.begin(), f.moved_mm.end());
  const int median_mm = f.moved_mm.empty() ? 0 : f.moved_mm[f.moved_mm.size() / 2];
  std::printf(
      "%-8s %-15s scenes %4d  planned %5.1f %%  colliding %4d  solved %5.1f %%  variant "
      "changed %4d  moved %4d (median %3d mm)\n",
      model, kind, f.scenes, 100.0 * f.planned / f.scenes, f.colliding,
      f.colliding ? 100.0 * f.solved / f.colliding : 100.0, f.variant_changed, f.detoured,
      median_mm);
}

// HOLOSTEP_PLAN_MODEL=model.json adds that model (as plan_bench does), e.g. the one fitted on the
// EPFL trials for docs/validation.md.
TEST(ObstacleScenes, AimsOnGeneratedScenes) {
  const ModelPtr builtin = load_default_model().value();
  ModelPtr extra;
  if (const char* path = std::getenv("HOLOSTEP_PLAN_MODEL")) {
    auto loaded = load_model_file(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    extra = loaded.value();
  }
  const SteppingModel* models[3] = {nullptr, builtin.get(), extra.get()};
  const char* names[3] = {"rules", "built-in", "given"};
  for (int m = 0; m < (extra != nullptr ? 3 : 2); ++m) {
    SceneFigures all;
    for (const SceneKind kind : {SceneKind::kCircles, SceneKind::kPost}) {
      const SceneFigures f = run_scenes(models[m], kind, 1000);
      report(names[m], kind == SceneKind::kCircles ? "circles" : "posts", f);
      all.scenes += f.scenes;
      all.planned += f.planned;
      all.colliding += f.colliding;
      all.solved += f.solved;
      all.variant_changed += f.variant_changed;
      all.detoured += f.detoured;
      all.moved_mm.insert(all.moved_mm.end(), f.moved_mm.begin(), f.moved_mm.end());
      EXPECT_EQ(f.other_refusals, 0) << names[m];
    }
    report(names[m], "circles + posts", all);
    EXPECT_GE(all.planned, 0.9 * all.scenes) << names[m];
    EXPECT_GE(all.solved, 0.8 * all.colliding) << names[m];
    // The worst count, reported beside the aims (not one of them).
    report(names[m], "16 circles", run_scenes(models[m], SceneKind::kSixteenCircles, 1000));
  }
}

}  // namespace
}  // namespace holostep::test
