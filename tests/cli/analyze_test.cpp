// `holostep analyze` end to end: takes in parallel, a bad take reported while the rest go on,
// exit status 1 at the end, outputs written atomically, --dump-criteria.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_run.h"

namespace holostep::test {
namespace {

namespace fs = std::filesystem;

std::string make_take(const std::string& dir, const std::string& scenario, const char* rate) {
  const std::string path = dir + "/" + scenario + ".c3d";
  const CliRun r =
      run_holostep({"synth", "--out", path, "--scenario", scenario, "--rate", rate}, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return path;
}

TEST(AnalyzeCli, BadTakeIsReportedAndTheOthersAreWritten) {
  const std::string dir = temp_dir("analyze_cli");
  const std::string a = make_take(dir, "side-step-right", "480");
  const std::string b = make_take(dir, "back-step", "120");
  const std::string bad = dir + "/broken.c3d";
  std::ofstream(bad, std::ios::binary) << "not a c3d file at all";
  const std::string out = dir + "/out";

  const CliRun r = run_holostep({"analyze", a, bad, b, "--out", out, "--jobs", "2"}, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("broken.c3d"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 takes failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[3/3]"), std::string::npos) << "progress line: " << r.err;

  for (const char* name : {"side-step-right", "back-step"}) {
    const std::string path = out + "/" + name + ".take.json";
    ASSERT_TRUE(fs::exists(path)) << path;
    const auto j = nlohmann::json::parse(slurp(path));
    EXPECT_EQ(j["schema"], "holostep.take/1");
    EXPECT_GE(j["stances"].size(), 4u);
    EXPECT_EQ(j["step_count"].get<int>(), static_cast<int>(j["stances"].size()) - 2);
    for (const auto& s : j["stances"]) {
      EXPECT_LE(s["contact_start_s"].get<double>(), s["start_s"].get<double>());
      EXPECT_GE(s["contact_end_s"].get<double>(), s["end_s"].get<double>());
    }
  }
  EXPECT_FALSE(fs::exists(out + "/broken.take.json"));
  // Atomic writes leave no temporary files behind.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().rfind('.', 0), std::string::npos) << e.path();
  }
}

TEST(AnalyzeCli, DumpCriteriaWritesPerFrameValuesAndStates) {
  const std::string dir = temp_dir("analyze_cli_dump");
  const std::string take = make_take(dir, "forward-3-steps", "120");
  const CliRun r = run_holostep({"analyze", take, "--out", dir, "--dump-criteria", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(dir + "/forward-3-steps.criteria.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "frame,time_s,v_left,v_right,c_left,c_right,state_left,state_right");
  std::size_t rows = 0;
  std::size_t stance = 0;
  for (std::string line; std::getline(csv, line); ++rows) {
    stance += line.find(",stance,") != std::string::npos ? 1 : 0;
  }
  const auto j = nlohmann::json::parse(slurp(dir + "/forward-3-steps.take.json"));
  EXPECT_EQ(rows, j["frames"].get<std::size_t>());
  EXPECT_GT(stance, rows / 4);  // the left foot is in stance for much of the take
}

TEST(AnalyzeCli, AbsurdParametersAreRefusedBeforeAnyWork) {
  const std::string dir = temp_dir("analyze_cli_args");
  const std::string take = make_take(dir, "back-step", "120");
  EXPECT_NE(run_holostep({"analyze", take, "--body-height", "12", "--out", dir}, dir).status, 0);
  EXPECT_NE(run_holostep({"analyze", take, "--threshold", "-1", "--out", dir}, dir).status, 0);
  const CliRun cal = run_holostep({"analyze", take, "--calibration", "50:10", "--out", dir}, dir);
  EXPECT_EQ(cal.status, 2);
  EXPECT_NE(cal.err.find("--calibration takes FIRST:LAST"), std::string::npos) << cal.err;
  EXPECT_FALSE(fs::exists(dir + "/back-step.take.json"));
}

// analyze reads only the points its marker set can use: with a user's JSON set those are the
// JSON's labels, so the take still finds every marker the set names.
TEST(AnalyzeCli, JsonMarkerSetDecidesWhichPointsAreRead) {
  const std::string dir = temp_dir("analyze_cli_json_set");
  const std::string take = make_take(dir, "side-step-right", "120");
  const std::string set = dir + "/seed-feet.json";
  std::ofstream(set) << R"({"schema": "holostep.markerset/1", "name": "seed-feet",
    "left_foot": ["M000", "M001", "M002", "M003"], "right_foot": ["M006", "M007", "M008", "M009"],
    "pelvis": ["M012", "M013"], "left_back": "M003", "right_back": "M009"})";
  const std::string out = dir + "/out";
  const CliRun r = run_holostep({"analyze", take, "--markers", set, "--out", out}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out + "/side-step-right.take.json"));
  EXPECT_EQ(j["preset"], "seed-feet");
  EXPECT_EQ(j["stances"].size(), 4u);
  // The same take with the built-in preset gives the same stances.
  const std::string out2 = dir + "/out2";
  ASSERT_EQ(run_holostep({"analyze", take, "--out", out2}, dir).status, 0);
  const auto k = nlohmann::json::parse(slurp(out2 + "/side-step-right.take.json"));
  ASSERT_EQ(k["stances"].size(), j["stances"].size());
  for (std::size_t i = 0; i < j["stances"].size(); ++i) {
    EXPECT_EQ(j["stances"][i]["start_frame"], k["stances"][i]["start_frame"]);
    EXPECT_EQ(j["stances"][i]["end_frame"], k["stances"][i]["end_frame"]);
  }
}

}  // namespace
}  // namespace holostep::test

namespace holostep::test {
namespace {

// holostep calibrate on the dev gait files against groundtruth-dev.json: the seed threshold keeps
// the plate contacts holding one stance each, a gait-tuned one does not (docs/validation.md).
TEST(CalibrateCli, SweepScoresTheSeedThresholdAboveAGaitTunedOne) {
  HOLOSTEP_SHARED_FILE(truth, "groundtruth-dev.json");
  HOLOSTEP_SHARED_FILE(walk, "btkdata-c3d/FunctionalWalk.c3d");
  HOLOSTEP_SHARED_FILE(pig, "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d");
  const std::string dir = temp_dir("calibrate_cli");
  const CliRun r = run_holostep(
      {"calibrate", walk, pig, "--truth", truth, "--thresholds", "0.0002", "0.0025", "--json"},
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["contacts"].get<int>(), 9);
  EXPECT_EQ(rows[0]["contained"].get<int>(), 9);
  EXPECT_EQ(rows[0]["spanning"].get<int>(), 0);
  EXPECT_LT(rows[1]["contained"].get<int>(), 3);
  EXPECT_LT(rows[0]["median_abs_start_error_ms"].get<double>(), 30.0);
  EXPECT_LT(rows[0]["median_abs_end_error_ms"].get<double>(), 30.0);
}

}  // namespace
}  // namespace holostep::test
