// The fit's choice among its candidates (issue 18): it never chooses a candidate that its own
// cross-validation scores below the head's baseline (a property, on synthetic episodes of several
// shapes and on the developer trials), and on the developer trials the model's nested
// cross-validated and held-out-half figures stand beside the baselines' as the data gives them:
// never significantly below, and with a better proper score.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/model/corpus.h"
#include "analysis/model/evaluation.h"
#include "analysis/model/synthetic_episodes.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

const CandidateScore* find(const std::vector<CandidateScore>& cv, const std::string& name) {
  for (const CandidateScore& c : cv) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// One head: the chosen candidate is storable, admissible, and no worse than the baseline (the
// first candidate) on the cross-validated point prediction and loss.
void expect_head_not_below_baseline(const std::vector<CandidateScore>& cv,
                                    const std::string& chosen, bool counts,
                                    const std::string& what) {
  ASSERT_FALSE(cv.empty()) << what;
  const CandidateScore& base = cv.front();
  EXPECT_EQ(base.family, "baseline") << what;
  const CandidateScore* c = find(cv, chosen);
  ASSERT_NE(c, nullptr) << what << ": chose '" << chosen << "', which is no candidate";
  EXPECT_TRUE(c->storable) << what << ": " << chosen;
  if (c != &base) {
    EXPECT_TRUE(c->admissible) << what << ": " << chosen;
  }
  EXPECT_GE(c->accuracy, base.accuracy - 1e-12) << what << ": " << chosen;
  if (counts) {
    EXPECT_LE(c->mae, base.mae + 1e-12) << what << ": " << chosen;
  }
  EXPECT_LE(c->loss, base.loss + 1e-12) << what << ": " << chosen;
  // Admissible means it beats the baseline's hit rate by more than one corrected standard error
  // (or predicts exactly as the baseline): its paired difference is then not negative.
  if (c != &base) {
    EXPECT_GE(c->accuracy_vs_baseline.mean, -1e-12) << what << ": " << chosen;
  }
}

void expect_not_below_baseline(const SubModelFit& m, const std::string& what) {
  expect_head_not_below_baseline(m.foot.cv, m.foot.chosen, false, what + " starting foot");
  expect_head_not_below_baseline(m.count.cv, m.count.chosen, true, what + " step count");
  expect_head_not_below_baseline(m.strategy.cv, m.strategy.chosen, false, what + " strategy");
}

std::vector<EpisodeSample> synthetic_samples(int n, std::uint64_t seed, int extra_moves,
                                             double line_of_sight, double left_bias) {
  SyntheticEpisodeSettings s;
  s.count = n;
  s.seed = seed;
  s.extra_moves = extra_moves;
  s.line_of_sight_share = line_of_sight;
  s.left_bias = left_bias;
  std::vector<EpisodeSample> out;
  for (const stance::Take& t : synthetic_episodes(s)) {
    TakeRecord r;
    r.take = t;
    std::string why;
    if (auto e = make_sample(r, SampleSettings{}, why)) out.push_back(*e);
  }
  return out;
}

TEST(ModelSelection, NeverChoosesBelowItsBaselineOnSyntheticEpisodes) {
  FitSettings settings;
  settings.cv_repeats = 1;
  struct Shape {
    int n;
    std::uint64_t seed;
    int extra_moves;
    double line_of_sight, left_bias;
  };
  // Small and larger sets, a rule that the baselines fit well and ones they do not.
  for (const Shape& sh : {Shape{40, 1, 0, 0.1, 0.0}, Shape{120, 2, 3, 0.5, 1.5},
                          Shape{250, 3, 1, 0.3, -1.0}, Shape{250, 4, 0, 0.0, 0.0}}) {
    int dup = 0;
    const ModelFit fit =
        fit_model(synthetic_samples(sh.n, sh.seed, sh.extra_moves, sh.line_of_sight, sh.left_bias),
                  settings, dup);
    expect_not_below_baseline(fit.population, "synthetic seed " + std::to_string(sh.seed));
  }
}

// The developer trials analysed once for the tests below (episodes, every target).
const std::vector<EpisodeSample>& developer_samples() {
  static const std::vector<EpisodeSample> samples = [] {
    std::vector<EpisodeSample> out;
    const std::string c3d = test::shared_path("epfl-stepping-subject12");
    if (c3d.empty()) return out;
    const std::string dir = test::temp_dir("selection_takes");
    const std::string cmd = test::shell_quote(test::holostep_binary()) + " analyze " +
                            test::shell_quote(c3d) + "/[0-9]*.c3d --episodes --quiet --jobs 2 " +
                            "--out " + test::shell_quote(dir + "/takes") + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return out;
    Corpus c = load_corpus({dir + "/takes"}, CorpusOptions{});
    return c.samples;
  }();
  return samples;
}

TEST(ModelSelection, NeverChoosesBelowItsBaselineOnTheDeveloperTrials) {
  HOLOSTEP_SHARED_FILE(trials, "epfl-stepping-subject12/trials.csv");
  const std::vector<EpisodeSample>& all = developer_samples();
  ASSERT_GE(all.size(), 180u);
  std::map<std::string, int> halves;
  std::string error;
  ASSERT_TRUE(read_halves(trials, halves, error)) << error;
  FitSettings settings;
  settings.cv_repeats = 1;
  std::array<std::vector<EpisodeSample>, 2> half;
  for (const EpisodeSample& e : all) half[halves.at(e.take)].push_back(e);
  int dup = 0;
  expect_not_below_baseline(fit_model(all, settings, dup).population, "all developer trials");
  for (int h = 0; h < 2; ++h) {
    expect_not_below_baseline(fit_model(half[h], settings, dup).population,
                              "half " + std::to_string(h));
  }
}

// The split over design entries: every position and every orientation of the seed's design in
// both halves, a repeated trial with its entry.
TEST(ModelSelection, HalvesSplitTheDesignEntriesLikeACheckerboard) {
  HOLOSTEP_SHARED_FILE(trials, "epfl-stepping-subject12/trials.csv");
  std::map<std::string, int> halves;
  std::string error;
  ASSERT_TRUE(read_halves(trials, halves, error)) << error;
  EXPECT_EQ(halves.size(), 195u);
  std::ifstream in(trials);
  std::string line;
  std::getline(in, line);
  std::array<std::set<std::string>, 2> positions, orientations;
  std::map<std::string, int> entry_half;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) f.push_back(v);
    const int h = halves.at(f[0].substr(0, f[0].rfind('.')));
    positions[h].insert(f[2] + "," + f[3]);
    orientations[h].insert(f[4]);
    const auto [it, fresh] = entry_half.emplace(f[1], h);
    EXPECT_EQ(it->second, h) << "entry " << f[1] << " split across the halves";
  }
  for (int h = 0; h < 2; ++h) {
    EXPECT_EQ(positions[h].size(), 45u);
    EXPECT_EQ(orientations[h].size(), 8u);
  }
  const std::string dir = test::temp_dir("selection_halves");
  std::ofstream(dir + "/bad.csv") << "take,half\n101,2\n";
  EXPECT_FALSE(read_halves(dir + "/bad.csv", halves, error));
  EXPECT_NE(error.find("bad.csv: line 2: '2' is not a half (0 or 1)"), std::string::npos) << error;
}

// Nested cross-validation (lean: 5 outer folds, one repeat of the inner selection; the documented
// figure uses more, docs/validation.md) and the held-out halves on the developer trials: for
// every head the model is not significantly below its baseline (the 95 % interval of model minus
// baseline reaches 0 or above) and scores a better proper loss; the starting foot beats the
// same-side rule on both.
TEST(ModelSelection, DeveloperTrialsNestedAndHeldOutFiguresBesideTheBaselines) {
  HOLOSTEP_SHARED_FILE(trials, "epfl-stepping-subject12/trials.csv");
  const std::vector<EpisodeSample>& all = developer_samples();
  ASSERT_GE(all.size(), 180u);
  EvaluationSettings nested;
  nested.folds = 5;
  nested.fit.cv_repeats = 1;
  EvaluationSettings held = nested;
  std::string error;
  ASSERT_TRUE(read_halves(trials, held.halves, error)) << error;
  for (const EvaluationSettings& settings : {nested, held}) {
    EvaluationReport r;
    ASSERT_TRUE(evaluate(all, settings, r, error)) << error;
    EXPECT_EQ(r.model.n, static_cast<int>(all.size()));
    for (int h = 0; h < kHeadCount; ++h) {
      const std::string what = r.protocol + ", " + head_name(h);
      ASSERT_GE(r.heads[h].size(), 3u) << what;
      const FamilyFigures& model = r.heads[h][0];
      ASSERT_EQ(model.family, "model") << what;
      std::printf("%s: model %.3f (baseline %+.3f [%+.3f, %+.3f]), loss %+.3f\n", what.c_str(),
                  model.hit, model.hit_vs_baseline.mean, model.hit_vs_baseline.low,
                  model.hit_vs_baseline.high, model.loss_vs_baseline.mean);
      EXPECT_GE(model.hit_vs_baseline.high, 0.0) << what;
      if (h == 1) {
        EXPECT_LE(model.mae_vs_baseline.low, 0.0) << what;
      }
      EXPECT_LT(model.loss_vs_baseline.mean, 0.0) << what;
      if (h == 0) {
        EXPECT_GT(model.hit_vs_baseline.mean, 0.0) << what;
      }
      // Every family was scored on the same episodes.
      for (const FamilyFigures& f : r.heads[h]) EXPECT_EQ(f.n, model.n) << what << " " << f.family;
    }
  }
}

}  // namespace
}  // namespace holostep::model
