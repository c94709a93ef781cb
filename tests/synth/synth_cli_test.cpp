// `holostep synth` end to end: the files it writes, its summary line and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "analysis/io/readers.h"
#include "analysis/synth/scenarios.h"
#include "tests/cli/cli_run.h"

namespace holostep::synth {
namespace {

using ::holostep::test::run_holostep;

TEST(SynthCli, WritesTheTakeAndItsTruth) {
  const std::string dir = ::holostep::test::temp_dir("synth_cli");
  const std::string c3d = dir + "/back.c3d";
  const std::string json = dir + "/back.json";
  const auto r = run_holostep({"synth", "--out", c3d, "--scenario", "back-step", "--rate", "120",
                               "--noise-mm", "0.5", "--seed", "9", "--truth", json},
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("back-step"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 steps"), std::string::npos) << r.out;

  const auto cap = io::read_c3d(c3d);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  EXPECT_EQ(cap.value().rate_hz, 120.0);
  EXPECT_EQ(cap.value().markers.size(), 19u);
  EXPECT_NE(cap.value().find_marker("M018"), nullptr);

  std::ifstream in(json);
  const nlohmann::json truth = nlohmann::json::parse(in);
  EXPECT_EQ(truth.at("schema"), "holostep.synth-truth/1");
  EXPECT_EQ(truth.at("scenario"), "back-step");
  EXPECT_EQ(truth.at("generator").at("frames"), cap.value().frames);
  EXPECT_EQ(truth.at("generator").at("seed"), 9u);
  EXPECT_EQ(truth.at("step_count"), 3);
  EXPECT_EQ(truth.at("starting_foot"), "left");
}

TEST(SynthCli, DefaultsToTheProductStory) {
  const std::string dir = ::holostep::test::temp_dir("synth_cli_default");
  const auto r = run_holostep({"synth", "--out", dir + "/t.c3d"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(kDefaultScenario), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/t.c3d"));
}

TEST(SynthCli, ListsEveryScenario) {
  const std::string dir = ::holostep::test::temp_dir("synth_cli_list");
  const auto r = run_holostep({"synth", "--list"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const ScenarioInfo& s : scenario_list()) {
    EXPECT_NE(r.out.find(s.name + "\t"), std::string::npos) << s.name;
  }
}

TEST(SynthCli, BadArgumentsFailWithAReasonAndWriteNothing) {
  const std::string dir = ::holostep::test::temp_dir("synth_cli_bad");
  const std::string out = dir + "/never.c3d";
  auto r = run_holostep({"synth", "--out", out, "--scenario", "moonwalk"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("moonwalk"), std::string::npos) << r.err;
  r = run_holostep({"synth", "--out", out, "--gap", "M003:1.0"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--gap"), std::string::npos) << r.err;
  r = run_holostep({"synth", "--out", out, "--gap", "Q999:1.0:0.1"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("Q999"), std::string::npos) << r.err;
  r = run_holostep({"synth"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = run_holostep({"synth", "--out", dir + "/no-such-dir/x.c3d"}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(r.err.empty());
}

}  // namespace
}  // namespace holostep::synth
