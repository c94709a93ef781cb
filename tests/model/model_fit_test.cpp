// The fit on synthetic episodes with known rules: it recovers them, its file does not depend on
// the order or sharding of its inputs, it is compact, aggregate-only data leaves no per-episode
// value in it, and the runtime answers from the file exactly as the fitter's own heads do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "analysis/model/corpus.h"
#include "analysis/model/model_writer.h"
#include "analysis/model/synthetic_episodes.h"
#include "analysis/model/target_terms.h"
#include "analysis/stance/take_json.h"
#include "runtime/model/model_loader.h"
#include "runtime/model/model_terms.h"
#include "runtime/model/predictors.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

std::vector<EpisodeSample> samples_of(const std::vector<stance::Take>& takes,
                                      const std::string& subject = "", bool aggregate = false) {
  std::vector<EpisodeSample> out;
  for (const stance::Take& t : takes) {
    TakeRecord r;
    r.take = t;
    std::string why;
    auto s = make_sample(r, SampleSettings{}, why);
    EXPECT_TRUE(s.has_value()) << t.name << ": " << why;
    if (!s) continue;
    s->subject = subject;
    s->aggregate_only = aggregate;
    out.push_back(*s);
  }
  return out;
}

std::vector<stance::Take> synthetic(int n, std::uint64_t seed, const std::string& prefix = "syn",
                                    int extra_moves = 0, double line_of_sight = 0.1,
                                    double left_bias = 0.0) {
  SyntheticEpisodeSettings s;
  s.left_bias = left_bias;
  s.extra_moves = extra_moves;
  s.line_of_sight_share = line_of_sight;
  s.count = n;
  s.seed = seed;
  s.name_prefix = prefix;
  return synthetic_episodes(s);
}

FitSettings quick() {
  FitSettings f;
  f.cv_repeats = 1;
  return f;
}

// The term sets are the runtime's terms with the parity their heads need: a target mirrored
// left-right, (dx, dy, g) -> (-dx, dy, -g), changes the sign of every starting-foot term but the
// intercept's (the other foot) and of no step-count or strategy term (the same count).
TEST(ModelFit, TermSetsHaveTheirMirrorParity) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double dx = u(rng), dy = u(rng), g = 3.2 * u(rng);
    const runtime::TermValues a = runtime::compute_terms(dx, dy, g);
    const runtime::TermValues b = runtime::compute_terms(-dx, dy, -g);
    for (int t : odd_terms()) {
      if (t == static_cast<int>(runtime::Term::kOne)) continue;
      EXPECT_NEAR(a[t], -b[t], 1e-12) << runtime::term_name(static_cast<runtime::Term>(t));
    }
    for (const TermSet& set : {even_terms(), strategy_terms()}) {
      for (int t : set) {
        EXPECT_NEAR(a[t], b[t], 1e-12) << runtime::term_name(static_cast<runtime::Term>(t));
      }
    }
  }
}

TEST(ModelFit, RecoversTheSyntheticRules) {
  int dup = 0;
  const ModelFit fit = fit_model(samples_of(synthetic(600, 7)), quick(), dup);
  EXPECT_EQ(dup, 0);
  ASSERT_EQ(fit.samples.size(), 600u);
  // The starting foot: close to the generating probability over the space.
  double err = 0.0;
  int n = 0;
  for (double dx = -0.3; dx <= 0.3; dx += 0.05) {
    for (double dy = -0.3; dy <= 0.3; dy += 0.1) {
      for (double g = -135; g <= 180; g += 45) {
        err += std::fabs(head_p_left(fit.population.foot, dx, dy, g) - synthetic_p_left(dx, g));
        ++n;
      }
    }
  }
  EXPECT_LT(err / n, 0.08) << fit.population.foot.chosen;
  // The step count: the generating rule's rounded mean in most places.
  int hits = 0;
  int total = 0;
  for (double r = 0.05; r <= 0.35; r += 0.1) {
    for (double g = 0; g <= 180; g += 45) {
      const int want = static_cast<int>(
          std::lround(2.0 + 4.0 * r + 1.5 * std::fabs(std::sin(0.5 * g * 3.14159265358979 / 180))));
      const CountProbabilities p = head_count(fit.population.count, 0.0, r, g);
      hits += most_likely_count(p) == want;
      ++total;
    }
  }
  EXPECT_GE(hits, total * 3 / 4) << fit.population.count.chosen;
}

// Writes `takes` as take files into `dir`.
void write_takes(const std::vector<stance::Take>& takes, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (const stance::Take& t : takes) {
    ASSERT_TRUE(stance::write_take_json(t, dir + "/" + t.name + ".take.json").ok());
  }
}

std::string fit_text(const std::vector<std::string>& inputs) {
  Corpus c = load_corpus(inputs, CorpusOptions{});
  EXPECT_TRUE(c.errors.empty());
  int dup = 0;
  const ModelFit fit = fit_model(std::move(c.samples), quick(), dup);
  FitProvenance p;
  p.holostep_version = "test";
  p.skipped = c.skipped_by_reason;
  p.duplicates = dup;
  return model_to_json(fit, p);
}

TEST(ModelFit, SameTakesGiveTheSameBytesWhateverTheOrderOrSharding) {
  const std::string dir = test::temp_dir("fit_shards");
  std::vector<stance::Take> takes = synthetic(150, 11);
  write_takes(takes, dir + "/all");
  std::mt19937 rng(3);
  std::shuffle(takes.begin(), takes.end(), rng);
  for (std::size_t i = 0; i < takes.size(); ++i) {
    write_takes({takes[i]}, dir + "/shard" + std::to_string(i % 3));
  }
  const std::string one = fit_text({dir + "/all"});
  const std::string three = fit_text({dir + "/shard2", dir + "/shard0", dir + "/shard1"});
  EXPECT_EQ(one, three);
  // A take given twice (in two shards) is dropped once and counted.
  write_takes({takes[0]}, dir + "/again");
  const std::string doubled = fit_text({dir + "/all", dir + "/again"});
  EXPECT_NE(doubled.find("\"duplicates_dropped\":1"), std::string::npos);
  // The provenance names takes, never the folders.
  EXPECT_EQ(one.find(dir), std::string::npos);
}

TEST(ModelFit, CompactFor400Episodes) {
  int dup = 0;
  const ModelFit fit = fit_model(samples_of(synthetic(400, 5)), quick(), dup);
  FitProvenance p;
  p.holostep_version = "0.1.0";
  const std::string text = model_to_json(fit, p);
  EXPECT_EQ(fit.exemplars.size(), 400u);
  EXPECT_LE(text.size(), 100u * 1024u) << "model of 400 episodes is " << text.size() << " bytes";
  auto m = runtime::load_model_buffer(text, "400.json");
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(runtime::exemplars(*m.value()).size(), 400u);
}

TEST(ModelFit, AggregateOnlyHoldsNoPerEpisodeValue) {
  int dup = 0;
  const ModelFit fit = fit_model(samples_of(synthetic(200, 9), "s", true), quick(), dup);
  EXPECT_TRUE(fit.aggregate_only_data);
  EXPECT_TRUE(fit.exemplars.empty());
  EXPECT_NE(fit.population.count.predictor.predictor, runtime::CountPredictor::kKnn);
  const std::string text = model_to_json(fit, FitProvenance{});
  EXPECT_EQ(text.find("\"points\""), std::string::npos);
  EXPECT_NE(text.find("\"items\":[]"), std::string::npos);
  // No QDA class and no distribution of fewer than 5 episodes.
  for (const runtime::QdaBin& q : fit.population.foot.predictor.qda) {
    if (q.fitted) {
      EXPECT_GE(q.classes[0].count, 5);
      EXPECT_GE(q.classes[1].count, 5);
    }
  }
  const StatisticsFit& st = fit.population.statistics;
  for (int k = 0; k < kMoveKindCount; ++k) {
    EXPECT_TRUE(st.length_bh[k].count == 0 || st.length_bh[k].count >= 5);
  }
}

// Compares the runtime's answers from the file with the fitter's heads over random targets;
// returns how many (target, sub-model) pairs were covered.
int compare_with_runtime(const ModelFit& fit) {
  auto m = runtime::load_model_buffer(model_to_json(fit, FitProvenance{}), "agree.json");
  EXPECT_TRUE(m.ok()) << m.error().message();
  if (!m.ok()) return 0;
  const runtime::SteppingModel& model = *m.value();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  int covered = 0;
  for (int i = 0; i < 300; ++i) {
    const double dx = u(rng), dy = u(rng), g = u(rng) * 514.0;
    const runtime::ModelTarget t{dx, dy, g};
    if (!runtime::covers(model, runtime::kPopulation, t)) continue;
    ++covered;
    const SubModelFit& head = fit.population;
    EXPECT_NEAR(runtime::predict_p_left(model, runtime::kPopulation, t),
                head_p_left(head.foot, dx, dy, g), 1e-12);
    std::array<double, runtime::kMaxStepCount + 1> p{};
    runtime::predict_step_count(model, runtime::kPopulation, t, p);
    const CountProbabilities q = head_count(head.count, dx, dy, g);
    for (int c = 0; c <= kMaxCount; ++c) EXPECT_NEAR(p[c], q[c], 1e-12);
    const auto sp = runtime::predict_strategy(model, runtime::kPopulation, t);
    const auto sq = head_strategy(head.strategy, dx, dy, g);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sp[k], sq[k], 1e-12);
  }
  return covered;
}

// Every family's predictor (same side, prior, logistic, k nearest and kernel grids, QDA plain
// and shrunk; per-bin median and frequencies, multinomial; softmax), written into the file as
// the head's predictor, answers through the runtime loader as the fitter scored it.
TEST(ModelFit, RuntimeAnswersAsEveryFamilysPredictor) {
  int dup = 0;
  FitSettings settings = quick();
  settings.family_fits = true;
  const ModelFit fit = fit_model(samples_of(synthetic(300, 31, "q", 3, 0.5, 1.5)), settings, dup);
  std::set<std::string> kinds;
  const SubModelFit& pop = fit.population;
  for (const auto& f : pop.foot.families) {
    ModelFit one = fit;
    one.population.foot.predictor = f.predictor;
    one.population.foot.terms = f.terms;
    one.population.foot.smoother = f.smoother;
    EXPECT_GT(compare_with_runtime(one), 150) << f.member;
    kinds.insert("foot " + f.family);
  }
  for (const auto& f : pop.count.families) {
    ModelFit one = fit;
    one.population.count.predictor = f.predictor;
    one.population.count.terms = f.terms;
    one.population.count.smoother = f.smoother;
    EXPECT_GT(compare_with_runtime(one), 150) << f.member;
    kinds.insert("count " + f.family);
  }
  for (const auto& f : pop.strategy.families) {
    ModelFit one = fit;
    one.population.strategy.predictor = f.predictor;
    one.population.strategy.terms = f.terms;
    one.population.strategy.smoother = f.smoother;
    EXPECT_GT(compare_with_runtime(one), 150) << f.member;
    kinds.insert("strategy " + f.family);
  }
  for (const char* k :
       {"foot baseline", "foot prior", "foot logistic", "foot knn", "foot kernel", "foot qda",
        "foot qda_shrunk", "count baseline", "count prior", "count per_bin", "count multinomial",
        "count knn", "count kernel", "strategy baseline", "strategy prior", "strategy softmax",
        "strategy knn", "strategy kernel"}) {
    EXPECT_EQ(kinds.count(k), 1u) << k;
  }
}

TEST(ModelFit, RuntimeAnswersAsTheFittersHeads) {
  int dup = 0;
  std::vector<EpisodeSample> s = samples_of(synthetic(300, 21));
  std::vector<EpisodeSample> other = samples_of(synthetic(60, 22, "b"), "b");
  for (EpisodeSample& e : s) e.subject = "a";
  s.insert(s.end(), other.begin(), other.end());
  FitSettings settings = quick();
  settings.min_subject_episodes = 100;
  const ModelFit fit = fit_model(std::move(s), settings, dup);
  ASSERT_EQ(fit.subjects.size(), 2u);
  EXPECT_TRUE(fit.subjects[0].has_heads);   // a: 300 episodes
  EXPECT_FALSE(fit.subjects[1].has_heads);  // b: 60 < 100, answers as the population
  auto m = runtime::load_model_buffer(model_to_json(fit, FitProvenance{}), "agree.json");
  ASSERT_TRUE(m.ok()) << m.error().message();
  const runtime::SteppingModel& model = *m.value();
  const int a = runtime::find_subject(model, "a");
  const int b = runtime::find_subject(model, "b");
  ASSERT_EQ(a, 0);
  ASSERT_EQ(b, 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  int covered = 0;
  for (int i = 0; i < 300; ++i) {
    const double dx = u(rng), dy = u(rng), g = u(rng) * 514.0;
    const runtime::ModelTarget t{dx, dy, g};
    for (const auto& [subject, head] :
         {std::pair{runtime::kPopulation, &fit.population}, std::pair{a, &fit.subjects[0]},
          std::pair{b, &fit.population}}) {
      if (!runtime::covers(model, subject, t)) continue;
      ++covered;
      EXPECT_NEAR(runtime::predict_p_left(model, subject, t), head_p_left(head->foot, dx, dy, g),
                  1e-12);
      std::array<double, runtime::kMaxStepCount + 1> p{};
      runtime::predict_step_count(model, subject, t, p);
      const CountProbabilities q = head_count(head->count, dx, dy, g);
      for (int c = 0; c <= kMaxCount; ++c) EXPECT_NEAR(p[c], q[c], 1e-12);
      const auto sp = runtime::predict_strategy(model, subject, t);
      const auto sq = head_strategy(head->strategy, dx, dy, g);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(sp[k], sq[k], 1e-12);
    }
  }
  EXPECT_GT(covered, 500);
}

}  // namespace
}  // namespace holostep::model
