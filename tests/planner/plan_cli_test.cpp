// `holostep plan`: every mode goes through the request -> plan -> JSON path of the C plugin (same
// bytes), a CSV batch goes on past bad rows and reports them, --like replans a take.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "tests/cli/cli_run.h"

namespace holostep::test {
namespace {

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(PlanCli, ToRequestAndTheLibraryGiveTheSameBytes) {
  const std::string dir = temp_dir("plan-cli-same");
  const std::string req =
      R"({"to": [0.25, -0.1, -75], "foot": "left", "seed": 3, "variability": 0.4})";
  write(dir + "/req.json", req);
  const CliRun a = run_holostep(
      {"plan", "--to", "0.25,-0.1,-75", "--foot", "left", "--seed", "3", "--variability", "0.4"},
      dir);
  const CliRun b = run_holostep({"plan", "--request", dir + "/req.json"}, dir);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto model = runtime::load_default_model();
  ASSERT_TRUE(model.ok());
  const runtime::JsonPlanOutcome lib = runtime::plan_json_for_request(req, model.value().get());
  ASSERT_TRUE(lib.ok) << lib.error;
  EXPECT_EQ(lib.json, a.out);
  runtime::Plan plan;
  ASSERT_TRUE(runtime::parse_plan_json(a.out, plan).ok);
  EXPECT_EQ(plan.starting_foot, runtime::Foot::kLeft);
  EXPECT_TRUE(plan.model_used);
  // The same request again: the same bytes (nothing run-dependent in a plan).
  EXPECT_EQ(run_holostep({"plan", "--request", dir + "/req.json"}, dir).out, b.out);
}

TEST(PlanCli, NoModelAndBadOptions) {
  const std::string dir = temp_dir("plan-cli-options");
  const CliRun rule = run_holostep({"plan", "--to", "0.1,0.3,20", "--no-model"}, dir);
  ASSERT_EQ(rule.status, 0) << rule.err;
  EXPECT_FALSE(nlohmann::json::parse(rule.out)["model_used"].get<bool>());
  EXPECT_EQ(run_holostep({"plan", "--to", "0.1,0.3"}, dir).status, 2);
  EXPECT_EQ(run_holostep({"plan", "--to", "0.1,x,3"}, dir).status, 2);
  EXPECT_EQ(run_holostep({"plan"}, dir).status, 2);
  const CliRun far = run_holostep({"plan", "--to", "2,2,0"}, dir);
  EXPECT_EQ(far.status, 1);
  EXPECT_NE(far.err.find("goal_too_far"), std::string::npos) << far.err;
  const CliRun steps = run_holostep({"plan", "--to", "0.1,0.1,0", "--steps", "40"}, dir);
  EXPECT_EQ(steps.status, 1);
  EXPECT_NE(steps.err.find("steps"), std::string::npos) << steps.err;
  const CliRun model =
      run_holostep({"plan", "--to", "0.1,0.1,0", "--model", dir + "/none.json"}, dir);
  EXPECT_EQ(model.status, 1);
  EXPECT_NE(model.err.find("none.json"), std::string::npos) << model.err;
}

TEST(PlanCli, RequestsCsvGoesOnPastBadRowsAndWritesOneLineEach) {
  const std::string dir = temp_dir("plan-cli-csv");
  write(dir + "/r.csv",
        "# a comment\n"
        "id,dx_m,dy_m,gamma_deg,foot,steps,strategy,seed,variability\n"
        "a,0.2,0.3,45,,,,,\n"
        "b,abc,0.3,45,,,,,\n"
        "c,3.0,0.0,0,,,,,\n"
        "d,-0.2,0.1,-90,right,4,line_of_sight,7,1\n"
        "e,0.1,0.1\n");
  const CliRun r =
      run_holostep({"plan", "--requests", dir + "/r.csv", "--out", dir + "/p.jsonl"}, dir);
  EXPECT_EQ(r.status, 1) << "bad rows make the batch fail";
  EXPECT_NE(r.err.find("r.csv:4: dx_m: 'abc' is not a number"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("r.csv:5: goal_too_far"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 of 5 requests failed"), std::string::npos) << r.err;
  const std::vector<std::string> lines = lines_of(slurp(dir + "/p.jsonl"));
  ASSERT_EQ(lines.size(), 5u);
  runtime::Plan plan;
  EXPECT_TRUE(runtime::parse_plan_json(lines[0], plan).ok);
  EXPECT_EQ(nlohmann::json::parse(lines[1])["schema"], "holostep.plan-error/1");
  EXPECT_EQ(nlohmann::json::parse(lines[2])["schema"], "holostep.plan-error/1");
  ASSERT_TRUE(runtime::parse_plan_json(lines[3], plan).ok);
  EXPECT_EQ(plan.starting_foot, runtime::Foot::kRight);
  EXPECT_GE(plan.step_count, 4);
  EXPECT_EQ(plan.seed, 7u);
  EXPECT_EQ(nlohmann::json::parse(lines[4])["schema"], "holostep.plan-error/1");
  // Written atomically: nothing else left in the folder.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 4);  // r.csv, p.jsonl, stdout.txt, stderr.txt
  // An unknown column stops the batch before any plan.
  write(dir + "/bad.csv", "dx_m,dy_m,gamma_deg,speed\n0,0.1,0,1\n");
  EXPECT_EQ(
      run_holostep({"plan", "--requests", dir + "/bad.csv", "--out", dir + "/q.jsonl"}, dir).status,
      1);
  EXPECT_FALSE(std::filesystem::exists(dir + "/q.jsonl"));
}

TEST(PlanCli, LikeReplansATakeFromItsStartToItsEnd) {
  const std::string dir = temp_dir("plan-cli-like");
  ASSERT_EQ(run_holostep({"synth", "--out", dir + "/s.c3d", "--rate", "120"}, dir).status, 0);
  ASSERT_EQ(run_holostep({"analyze", "--quiet", "--out", dir, dir + "/s.c3d"}, dir).status, 0);
  const std::string take_path = dir + "/s.take.json";
  const auto take = nlohmann::json::parse(slurp(take_path));
  write(dir + "/broken.take.json", "{\"schema\": \"holostep.take/1\"}");
  const CliRun r =
      run_holostep({"plan", "--like", take_path, "--like", dir + "/broken.take.json"}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("broken.take.json"), std::string::npos) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u);
  runtime::Plan plan;
  ASSERT_TRUE(runtime::parse_plan_json(lines[0], plan).ok);
  EXPECT_NEAR(plan.final_pose.pelvis.position.x, take["final_pelvis"]["x_m"].get<double>(), 1e-5);
  EXPECT_NEAR(plan.final_pose.pelvis.position.y, take["final_pelvis"]["y_m"].get<double>(), 1e-5);
  EXPECT_NEAR(plan.body_height_m, take["body_height_m"].get<double>(), 1e-6);
  // The start is the take's first stance of each foot.
  double first_left_start = 1e9;
  for (const auto& s : take["stances"]) {
    if (s["foot"] == "left" && s["start_s"].get<double>() < first_left_start) {
      first_left_start = s["start_s"].get<double>();
      EXPECT_NEAR(plan.start.left.position.x, s["x_m"].get<double>(), 1e-5);
    }
  }
  EXPECT_EQ(nlohmann::json::parse(lines[1])["schema"], "holostep.plan-error/1");
}

TEST(PlanCli, CheckPlanNamesTheBadField) {
  const std::string dir = temp_dir("plan-cli-check");
  const CliRun p = run_holostep({"plan", "--to", "0.2,0.2,30"}, dir);
  ASSERT_EQ(p.status, 0);
  write(dir + "/good.json", p.out);
  auto j = nlohmann::json::parse(p.out);
  j["footprints"][0]["y_m"] = "north";
  write(dir + "/bad.jsonl", p.out + j.dump() + "\n");
  EXPECT_EQ(run_holostep({"plan", "--check-plan", dir + "/good.json"}, dir).status, 0);
  const CliRun bad = run_holostep({"plan", "--check-plan", dir + "/bad.jsonl"}, dir);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.jsonl:2: footprints[0].y_m"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace holostep::test
