// The built-in default model: it loads, it is what scripts/refit_default_model.sh makes from
// ../shared/data today (byte for byte), it holds no per-trial value of the seed's trials, and it
// says that only one subject of the seed study is public.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "runtime/model/model_loader.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

using nlohmann::json;

TEST(DefaultModel, RefitFromTheSharedDataGivesTheCommittedBytes) {
  HOLOSTEP_SHARED_FILE(trials, "epfl-stepping-subject12/trials.csv");
  const std::string dir = test::temp_dir("default_refit");
  const std::string out = dir + "/default_model.json";
  const std::string cmd = "bash " +
                          test::shell_quote(test::source_path("scripts/refit_default_model.sh")) +
                          " --bin " + test::shell_quote(test::holostep_binary()) + " --data " +
                          test::shell_quote(test::shared_path("")) + " --out " +
                          test::shell_quote(out) + " 2>" + test::shell_quote(dir + "/err.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::slurp(dir + "/err.txt");
  const std::string committed = test::slurp(test::source_path("runtime/model/default_model.json"));
  const std::string refit = test::slurp(out);
  if (committed != refit) {
    // Say where they part, then fail: the analysis or the fit changed, so the default model must
    // be refitted (scripts/refit_default_model.sh) and committed.
    std::size_t i = 0;
    while (i < committed.size() && i < refit.size() && committed[i] == refit[i]) ++i;
    FAIL() << "runtime/model/default_model.json differs from a refit at byte " << i << ": ..."
           << committed.substr(i > 60 ? i - 60 : 0, 120) << "... vs ..."
           << refit.substr(i > 60 ? i - 60 : 0, 120)
           << "...; run scripts/refit_default_model.sh and commit the result";
  }
  // The embedded copy is the committed file.
  EXPECT_EQ(std::string(runtime::default_model_json()), committed);
}

TEST(DefaultModel, LoadsAndSaysWhatItIs) {
  auto m = runtime::load_default_model();
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_NE(m.value()->provenance().note.find("Only one subject of the seed study is public"),
            std::string::npos);
  const json d = json::parse(runtime::default_model_json());
  EXPECT_EQ(d["schema"], "holostep.model/1");
  EXPECT_GE(d["provenance"]["episodes"].get<int>(), 150);
  EXPECT_TRUE(d["provenance"]["aggregate_only_data"].get<bool>());
  // No per-trial value of the seed's trials: no exemplar of them, no kNN points, no QDA class or
  // distribution of fewer than 5 trials.
  for (const json& item : d["exemplars"]["items"]) {
    EXPECT_NE(d["exemplars"]["subjects"][item[1].get<int>()], "epfl-subject12");
  }
  EXPECT_EQ(d["population"]["step_count"]["predictor"].find("points"),
            d["population"]["step_count"]["predictor"].end());
  for (const json& bin : d["population"]["starting_foot"]["qda"]["bins"]) {
    if (!bin["fitted"].get<bool>()) continue;
    for (const json& c : bin["classes"]) EXPECT_GE(c["count"].get<int>(), 5);
  }
  // Its answers: a target to the right starts with the right foot; a half turn takes 2-4 steps.
  const runtime::SteppingModel& model = *m.value();
  EXPECT_LT(runtime::predict_p_left(model, runtime::kPopulation, {0.25, 0.1, 0.0}), 0.2);
  std::array<double, runtime::kMaxStepCount + 1> p{};
  runtime::predict_step_count(model, runtime::kPopulation, {0.0, 0.05, 180.0}, p);
  const int half_turn = runtime::most_likely_step_count(p);
  EXPECT_GE(half_turn, 2);
  EXPECT_LE(half_turn, 4);
}

}  // namespace
}  // namespace holostep::model
