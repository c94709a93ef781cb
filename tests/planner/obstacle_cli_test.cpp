// `holostep plan ... --obstacles OBS.json` (and `holostep step`): the plan is the library's for
// the request with the file's obstacles (the same bytes), keeps clear of them, goes into every
// row of a batch; a bad file, a request with obstacles of its own, or a goal no plan reaches
// clear is an error naming the file and the field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/model/model_loader.h"
#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/obstacle_json.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "tests/cli/cli_run.h"

namespace holostep::test {
namespace {

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const char* const kObstacles =
    R"({"schema": "holostep.obstacles/1", "obstacles": [
  {"shape": "circle", "centre_m": [0, 0.4], "radius_m": 0.02},
  {"shape": "polygon", "vertices_m": [[0.35, 0.3], [0.55, 0.3], [0.55, 0.5], [0.35, 0.5]]}]})";
const char* const kItems =
    R"([{"shape": "circle", "centre_m": [0, 0.4], "radius_m": 0.02}, {"shape": "polygon",
  "vertices_m": [[0.35, 0.3], [0.55, 0.3], [0.55, 0.5], [0.35, 0.5]]}])";

TEST(ObstacleCli, ThePlanIsTheLibrarysAndClear) {
  const std::string dir = temp_dir("obstacle-cli-same");
  write(dir + "/obs.json", kObstacles);
  const CliRun a = run_holostep({"plan", "--to", "0,0.8,0", "--obstacles", dir + "/obs.json"}, dir);
  ASSERT_EQ(a.status, 0) << a.err;
  const std::string req = std::string(R"({"to": [0, 0.8, 0], "obstacles": )") + kItems + "}";
  write(dir + "/req.json", req);
  const CliRun b = run_holostep({"plan", "--request", dir + "/req.json"}, dir);
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto model = runtime::load_default_model();
  ASSERT_TRUE(model.ok());
  const runtime::JsonPlanOutcome lib = runtime::plan_json_for_request(req, model.value().get());
  ASSERT_TRUE(lib.ok) << lib.error;
  EXPECT_EQ(lib.json, a.out);
  // Read back as the motion stage reads it, the plan keeps clear of the file's obstacles.
  runtime::Plan plan;
  ASSERT_TRUE(runtime::parse_plan_json(a.out, plan).ok);
  runtime::ObstacleSet set;
  ASSERT_TRUE(runtime::parse_obstacles_json(kObstacles, set).ok);
  EXPECT_TRUE(runtime::plan_clearance(plan, set, runtime::ObstacleClearances{},
                                      runtime::default_limits(model.value().get(), -1))
                  .clear());
  // Its overrides (a detour round the post, naming it) read back to the same bytes.
  EXPECT_NE(a.out.find(R"("what":"obstacle_detour")"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find(R"("limit":"obstacles[0].)"), std::string::npos) << a.out;
  EXPECT_EQ(runtime::plan_to_json(plan), a.out);
  // Without the obstacles the same goal walks straight over the post.
  const CliRun free = run_holostep({"plan", "--to", "0,0.8,0"}, dir);
  runtime::Plan straight;
  ASSERT_TRUE(runtime::parse_plan_json(free.out, straight).ok);
  EXPECT_FALSE(runtime::plan_clearance(straight, set, runtime::ObstacleClearances{},
                                       runtime::default_limits(model.value().get(), -1))
                   .clear());
}

TEST(ObstacleCli, EveryRowOfABatchKeepsClear) {
  const std::string dir = temp_dir("obstacle-cli-batch");
  write(dir + "/obs.json", kObstacles);
  write(dir + "/reqs.csv", "dx_m,dy_m,gamma_deg\n0,0.8,0\n-0.2,0.7,30\n0,0.4,0\n0.1,0.7,-20\n");
  const CliRun r = run_holostep({"plan", "--requests", dir + "/reqs.csv", "--out",
                                 dir + "/plans.jsonl", "--obstacles", dir + "/obs.json"},
                                dir);
  // The third goal stands on the post: its row is an error line, the others are plans.
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("reqs.csv:4: no_clear_plan"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(obstacles[0].pelvis)"), std::string::npos) << r.err;
  std::istringstream lines(slurp(dir + "/plans.jsonl"));
  runtime::ObstacleSet set;
  ASSERT_TRUE(runtime::parse_obstacles_json(kObstacles, set).ok);
  int plans = 0;
  int errors = 0;
  for (std::string line; std::getline(lines, line);) {
    runtime::Plan plan;
    if (line.find("holostep.plan-error/1") != std::string::npos) {
      ++errors;
      continue;
    }
    ASSERT_TRUE(runtime::parse_plan_json(line, plan).ok) << line;
    EXPECT_TRUE(
        runtime::plan_clearance(plan, set, runtime::ObstacleClearances{}, runtime::HumanLimits{})
            .clear())
        << line;
    ++plans;
  }
  EXPECT_EQ(plans, 3);
  EXPECT_EQ(errors, 1);
}

TEST(ObstacleCli, BadFilesAreNamed) {
  const std::string dir = temp_dir("obstacle-cli-bad");
  write(dir + "/bad.json",
        R"({"schema": "holostep.obstacles/1", "obstacles": [{"shape": "circle",
           "centre_m": [0, 0.4], "radius_m": 0.1}, {"shape": "polygon", "vertices_m": [[0, 0]]}]})");
  CliRun r = run_holostep({"plan", "--to", "0,0.8,0", "--obstacles", dir + "/bad.json"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.json: obstacles[1].vertices_m: expected 3 to 8"), std::string::npos)
      << r.err;
  r = run_holostep({"plan", "--to", "0,0.8,0", "--obstacles", dir + "/none.json"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("none.json: cannot open"), std::string::npos) << r.err;
  write(dir + "/obs.json", kObstacles);
  write(dir + "/req.json", R"({"to": [0, 0.8, 0], "obstacles": []})");
  r = run_holostep({"plan", "--request", dir + "/req.json", "--obstacles", dir + "/obs.json"}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("req.json: the request has obstacles of its own"), std::string::npos)
      << r.err;
  r = run_holostep(
      {"step", "--to", "0,0.8,0", "--obstacles", dir + "/bad.json", "--out", dir + "/out.glb"},
      dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.json: obstacles[1].vertices_m"), std::string::npos) << r.err;
}

TEST(ObstacleCli, StepAnimatesTheClearPlan) {
  const std::string dir = temp_dir("obstacle-cli-step");
  write(dir + "/obs.json", kObstacles);
  const CliRun r = run_holostep({"step", "--to", "0,0.8,0", "--obstacles", dir + "/obs.json",
                                 "--out", dir + "/out.glb", "--plan-out", dir + "/plan.json"},
                                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  runtime::Plan plan;
  ASSERT_TRUE(runtime::parse_plan_json(slurp(dir + "/plan.json"), plan).ok);
  runtime::ObstacleSet set;
  ASSERT_TRUE(runtime::parse_obstacles_json(kObstacles, set).ok);
  EXPECT_TRUE(
      runtime::plan_clearance(plan, set, runtime::ObstacleClearances{}, runtime::HumanLimits{})
          .clear());
  bool detour = false;
  for (int k = 0; k < plan.override_count; ++k) {
    detour = detour || plan.overrides[k].what == runtime::Override::kObstacleDetour;
  }
  EXPECT_TRUE(detour);
}

}  // namespace
}  // namespace holostep::test
