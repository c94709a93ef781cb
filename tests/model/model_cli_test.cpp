// `holostep fit`, `predict` and `evaluate` as a user runs them: the output contracts of issue 11,
// bad input (a bad take reported and the rest used, nothing usable, a corrupt model), atomic
// model files, and the same bytes from shards in any order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/io/writers.h"
#include "analysis/model/synthetic_episodes.h"
#include "analysis/stance/take_json.h"
#include "analysis/synth/synthetic_take.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

using nlohmann::json;
using test::run_holostep;

std::vector<stance::Take> takes(int n, std::uint64_t seed) {
  SyntheticEpisodeSettings s;
  s.count = n;
  s.seed = seed;
  return synthetic_episodes(s);
}

void write_all(const std::vector<stance::Take>& t, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (const stance::Take& x : t) {
    ASSERT_TRUE(stance::write_take_json(x, dir + "/" + x.name + ".take.json").ok());
  }
}

TEST(ModelCli, FitPredictContract) {
  const std::string dir = test::temp_dir("cli_fit");
  const auto t = takes(60, 3);
  write_all(t, dir + "/takes");
  auto fit = run_holostep(
      {"fit", dir + "/takes", "--out", dir + "/m.json", "--cv-repeats", "1", "--quiet"}, dir);
  ASSERT_EQ(fit.status, 0) << fit.err;
  auto pred = run_holostep({"predict", "--model", dir + "/m.json", dir + "/takes", "--json"}, dir);
  ASSERT_EQ(pred.status, 0) << pred.err;
  const json out = json::parse(pred.out);  // stdout holds only the array
  ASSERT_TRUE(out.is_array());
  ASSERT_EQ(out.size(), t.size());
  for (const json& o : out) {
    ASSERT_TRUE(o["take"].is_string());
    EXPECT_TRUE(o["starting_foot"] == "left" || o["starting_foot"] == "right");
    const double p = o["p_left"].get<double>();
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    EXPECT_EQ(o["starting_foot"] == "left", p >= 0.5);
    ASSERT_TRUE(o["step_count"].is_number_integer());
    double sum = 0.0;
    int best = -1;
    double best_p = -1.0;
    for (const auto& [k, v] : o["p_steps"].items()) {
      sum += v.get<double>();
      const int c = std::stoi(k);
      if (v.get<double>() > best_p || (v.get<double>() == best_p && c < best)) {
        best_p = v.get<double>();
        best = c;
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_EQ(o["step_count"].get<int>(), best);  // the most probable count
    EXPECT_TRUE(o["strategy"] == "line_of_sight" || o["strategy"] == "shortest_path" ||
                o["strategy"] == "other");
  }
  EXPECT_EQ(out[0]["take"], "syn00000");
}

TEST(ModelCli, PredictUsesOnlyTheTarget) {
  const std::string dir = test::temp_dir("cli_target");
  auto t = takes(2, 5);
  // The same target with different observed results must get the same prediction.
  t[1] = t[0];
  t[1].name = "twin";
  t[1].starting_foot =
      *t[0].starting_foot == stance::Foot::kLeft ? stance::Foot::kRight : stance::Foot::kLeft;
  t[1].strategy = stance::Strategy::kOther;
  write_all(t, dir + "/takes");
  auto pred = run_holostep({"predict", dir + "/takes", "--json"}, dir);  // the built-in model
  ASSERT_EQ(pred.status, 0) << pred.err;
  const json out = json::parse(pred.out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0]["p_left"], out[1]["p_left"]);
  EXPECT_EQ(out[0]["p_steps"], out[1]["p_steps"]);
}

TEST(ModelCli, BadTakeIsReportedAndTheOthersUsed) {
  const std::string dir = test::temp_dir("cli_bad");
  write_all(takes(40, 7), dir + "/takes");
  json bad = stance::take_to_json(takes(1, 8)[0]);
  bad["take"] = "bad";
  bad["target"]["dx_bh"] = nullptr;  // a NaN
  std::ofstream(dir + "/takes/bad.take.json") << bad.dump();
  std::ofstream(dir + "/takes/other.take.json") << R"({"schema": "holostep.plan/1"})";
  auto fit = run_holostep(
      {"fit", dir + "/takes", "--out", dir + "/m.json", "--cv-repeats", "1", "--quiet"}, dir);
  EXPECT_EQ(fit.status, 1) << fit.err;
  EXPECT_NE(fit.err.find(dir + "/takes/bad.take.json: field target.dx_bh"), std::string::npos)
      << fit.err;
  EXPECT_NE(fit.err.find("other.take.json: field schema"), std::string::npos) << fit.err;
  ASSERT_TRUE(std::filesystem::exists(dir + "/m.json"));
  const json m = json::parse(test::slurp(dir + "/m.json"));
  EXPECT_EQ(m["provenance"]["episodes"], 40);
  // predict: every readable take answered, the bad one an error on stderr, status 1.
  auto pred = run_holostep({"predict", "--model", dir + "/m.json", dir + "/takes", "--json"}, dir);
  EXPECT_EQ(pred.status, 1);
  EXPECT_EQ(json::parse(pred.out).size(), 40u);
  EXPECT_NE(pred.err.find("bad.take.json: field target.dx_bh"), std::string::npos) << pred.err;
}

TEST(ModelCli, NothingUsableExitsTwoAndWritesNothing) {
  const std::string dir = test::temp_dir("cli_nothing");
  std::filesystem::create_directories(dir + "/takes");
  std::ofstream(dir + "/takes/x.take.json") << "{ not json";
  auto t = takes(1, 9)[0];
  t.ends_at_rest = false;
  write_all({t}, dir + "/takes");
  auto fit = run_holostep({"fit", dir + "/takes", "--out", dir + "/m.json"}, dir);
  EXPECT_EQ(fit.status, 2);
  EXPECT_NE(fit.err.find("nothing usable"), std::string::npos) << fit.err;
  EXPECT_NE(fit.err.find("not rest to rest"), std::string::npos) << fit.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.json"));
  auto empty = run_holostep({"fit", dir + "/none", "--out", dir + "/m.json"}, dir);
  EXPECT_EQ(empty.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.json"));
}

TEST(ModelCli, NoHalfWrittenModel) {
  const std::string dir = test::temp_dir("cli_atomic");
  write_all(takes(20, 10), dir + "/takes");
  // An output folder that does not exist: an error, and nothing left behind.
  auto fit = run_holostep(
      {"fit", dir + "/takes", "--out", dir + "/missing/m.json", "--cv-repeats", "1"}, dir);
  EXPECT_EQ(fit.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/missing"));
  // Refitting over an existing model replaces it whole.
  ASSERT_EQ(
      run_holostep({"fit", dir + "/takes", "--out", dir + "/m.json", "--cv-repeats", "1"}, dir)
          .status,
      0);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST(ModelCli, CorruptModelExitsTwoNamingTheField) {
  const std::string dir = test::temp_dir("cli_corrupt");
  write_all(takes(20, 12), dir + "/takes");
  ASSERT_EQ(
      run_holostep({"fit", dir + "/takes", "--out", dir + "/m.json", "--cv-repeats", "1"}, dir)
          .status,
      0);
  json m = json::parse(test::slurp(dir + "/m.json"));
  m["population"]["starting_foot"]["qda"]["reg_param"] = 2.5;
  std::ofstream(dir + "/bad.json") << m.dump();
  auto pred =
      run_holostep({"predict", "--model", dir + "/bad.json", dir + "/takes", "--json"}, dir);
  EXPECT_EQ(pred.status, 2);
  EXPECT_NE(pred.err.find("field population.starting_foot.qda.reg_param"), std::string::npos)
      << pred.err;
  EXPECT_TRUE(pred.out.empty());
  std::ofstream(dir + "/cut.json") << test::slurp(dir + "/m.json").substr(0, 500);
  EXPECT_EQ(run_holostep({"predict", "--model", dir + "/cut.json", dir + "/takes"}, dir).status, 2);
}

TEST(ModelCli, ShardsGiveTheSameModelBytes) {
  const std::string dir = test::temp_dir("cli_shards");
  const auto t = takes(90, 14);
  write_all(t, dir + "/all");
  for (std::size_t i = 0; i < t.size(); ++i) {
    write_all({t[(i * 37) % t.size()]}, dir + "/shard" + std::to_string(i % 4));
  }
  ASSERT_EQ(run_holostep({"fit", dir + "/all", "--out", dir + "/a.json", "--quiet"}, dir).status,
            0);
  ASSERT_EQ(run_holostep({"fit", dir + "/shard3", dir + "/shard1", dir + "/shard0", dir + "/shard2",
                          "--out", dir + "/b.json", "--quiet"},
                         dir)
                .status,
            0);
  EXPECT_EQ(test::slurp(dir + "/a.json"), test::slurp(dir + "/b.json"));
}

TEST(ModelCli, EvaluateReportsTheModelBesideTheBaselines) {
  const std::string dir = test::temp_dir("cli_eval");
  write_all(takes(80, 15), dir + "/takes");
  auto ev = run_holostep({"evaluate", dir + "/takes", "--folds", "5", "--cv-repeats", "1"}, dir);
  ASSERT_EQ(ev.status, 0) << ev.err;
  for (const char* row : {"| model |", "| majority class |", "| same side as the target |",
                          "| per-bin median count |"}) {
    EXPECT_NE(ev.out.find(row), std::string::npos) << ev.out;
  }
  auto loso = run_holostep({"evaluate", dir + "/takes", "--leave-one-subject-out"}, dir);
  EXPECT_EQ(loso.status, 2);
  EXPECT_NE(loso.err.find("at least two subjects"), std::string::npos) << loso.err;
}

TEST(ModelCli, SubjectsCsvMakesSubModels) {
  const std::string dir = test::temp_dir("cli_subjects");
  write_all(takes(70, 16), dir + "/takes");
  std::ofstream(dir + "/subjects.csv") << "pattern,subject,aggregate_only,attribution\n"
                                          "syn0000*,early,1,\"Early, tested\"\n"
                                          "syn*,late,0,Late\n";
  auto fit = run_holostep({"fit", dir + "/takes", "--out", dir + "/m.json", "--subjects",
                           dir + "/subjects.csv", "--cv-repeats", "1", "--quiet"},
                          dir);
  ASSERT_EQ(fit.status, 0) << fit.err;
  const json m = json::parse(test::slurp(dir + "/m.json"));
  ASSERT_EQ(m["subjects"].size(), 2u);
  EXPECT_EQ(m["subjects"][0]["id"], "early");
  EXPECT_EQ(m["subjects"][0]["episodes"], 10);
  EXPECT_EQ(m["subjects"][1]["id"], "late");
  EXPECT_EQ(m["provenance"]["attribution"]["early"], "Early, tested");
  // The aggregate-only subject's episodes are no exemplars.
  EXPECT_EQ(m["exemplars"]["items"].size(), 60u);
  auto pred = run_holostep({"predict", "--model", dir + "/m.json", "--subject", "late",
                            dir + "/takes/syn00001.take.json", "--json"},
                           dir);
  EXPECT_EQ(pred.status, 0) << pred.err;
  auto none = run_holostep(
      {"predict", "--model", dir + "/m.json", "--subject", "nobody", dir + "/takes"}, dir);
  EXPECT_EQ(none.status, 2);
}

TEST(ModelCli, AnalyzeEpisodesWritesEachEpisodeAndSaysWhy) {
  const std::string dir = test::temp_dir("cli_episodes");
  // Two episodes 2.5 s apart: a step forward (left first), then 0.9 m forward (beyond 0.4 bh).
  synth::StepScript s;
  s.name = "two";
  s.steps = {synth::step_to(synth::Foot::kLeft, 0.8, 0.5, -0.1, 0.3, 0.0),
             synth::step_to(synth::Foot::kRight, 1.45, 0.5, 0.1, 0.3, 0.0),
             synth::step_to(synth::Foot::kRight, 4.0, 0.5, 0.1, 0.6, 0.0),
             synth::step_to(synth::Foot::kLeft, 4.65, 0.5, -0.1, 0.9, 0.0),
             synth::step_to(synth::Foot::kRight, 5.3, 0.5, 0.1, 1.2, 0.0),
             synth::step_to(synth::Foot::kLeft, 5.95, 0.5, -0.1, 1.2, 0.0)};
  auto take = synth::generate_take(s);
  ASSERT_TRUE(take.ok()) << take.error().message();
  ASSERT_TRUE(io::write_c3d(take->capture, dir + "/two.c3d").ok());
  auto run =
      run_holostep({"analyze", dir + "/two.c3d", "--episodes", "--out", dir + "/takes"}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/takes/two.ep1.take.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/takes/two.ep2.take.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/takes/two.take.json"));  // nothing fitted twice
  EXPECT_NE(run.out.find("episodes: 2 rest to rest (1 in range)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("two.ep2: out of range: target"), std::string::npos) << run.out;
  const json ep1 = json::parse(test::slurp(dir + "/takes/two.ep1.take.json"));
  EXPECT_EQ(ep1["take"], "two.ep1");
  EXPECT_EQ(ep1["starting_foot"], "left");
  EXPECT_EQ(ep1["step_count"], 2);
  EXPECT_EQ(ep1["episode"]["in_range"], true);
  // fit uses every episode the data gives by default (its coverage reaches as far as they do);
  // with --max-reach it counts the episode beyond it with its reason.
  auto all = run_holostep({"fit", dir + "/takes", "--out", dir + "/all.json"}, dir);
  EXPECT_EQ(all.status, 0) << all.err;
  const json whole = json::parse(test::slurp(dir + "/all.json"));
  EXPECT_EQ(whole["provenance"]["episodes"], 2);
  const double reach = whole["population"]["coverage"]["ring_outer_bh"].back().get<double>();
  const json ep2 = json::parse(test::slurp(dir + "/takes/two.ep2.take.json"));
  const double far =
      std::hypot(ep2["target"]["dx_bh"].get<double>(), ep2["target"]["dy_bh"].get<double>());
  EXPECT_GT(reach, far);
  EXPECT_LT(reach, far + 0.051);
  auto fit =
      run_holostep({"fit", dir + "/takes", "--max-reach", "0.4", "--out", dir + "/m.json"}, dir);
  EXPECT_EQ(fit.status, 0) << fit.err;
  EXPECT_NE(fit.err.find("out of range 1"), std::string::npos) << fit.err;
  EXPECT_EQ(json::parse(test::slurp(dir + "/m.json"))["provenance"]["skipped"]["out of range"], 1);
}

}  // namespace
}  // namespace holostep::model
