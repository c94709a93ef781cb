#include "analysis/model/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "analysis/model/cv_folds.h"
#include "analysis/model/model_writer.h"

namespace holostep::model {
namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

struct Tally {
  int n = 0;
  double foot = 0, exact = 0, within = 0, err = 0, strategy = 0;
  void add(const EpisodeSample& e, int foot_pred, int count_pred, int strategy_pred) {
    ++n;
    foot += foot_pred == e.starting_foot;
    exact += count_pred == e.step_count;
    within += std::abs(count_pred - e.step_count) <= 1;
    err += std::abs(count_pred - e.step_count);
    strategy += strategy_pred == e.strategy;
  }
  Metrics metrics(bool has_foot, bool has_count, bool has_strategy) const {
    Metrics m;
    m.n = n;
    const double d = std::max(1, n);
    m.foot_accuracy = has_foot ? foot / d : kNotApplicable;
    m.count_exact = has_count ? exact / d : kNotApplicable;
    m.count_within_one = has_count ? within / d : kNotApplicable;
    m.count_mae = has_count ? err / d : kNotApplicable;
    m.strategy_accuracy = has_strategy ? strategy / d : kNotApplicable;
    return m;
  }
};

int lower_median(std::vector<int> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];
}

template <std::size_t N>
int mode_of(const std::array<int, N>& counts) {
  return static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
}

}  // namespace

int same_side_foot(double dx_bh, double gamma_deg) {
  if (dx_bh > 1e-9) return 1;
  if (dx_bh < -1e-9) return 0;
  return gamma_deg >= 0.0 ? 0 : 1;
}

bool evaluate(const std::vector<EpisodeSample>& samples, const EvaluationSettings& settings,
              const PredictFromModel& predict, EvaluationReport& report, std::string& error) {
  const int n = static_cast<int>(samples.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const EpisodeSample& x = samples[a];
    const EpisodeSample& y = samples[b];
    return std::tie(x.take, x.subject, x.dx_bh, x.dy_bh, x.gamma_deg) <
           std::tie(y.take, y.subject, y.dx_bh, y.dy_bh, y.gamma_deg);
  });
  std::vector<int> fold(n, 0);
  std::vector<std::string> names;
  if (settings.leave_one_subject_out) {
    std::set<std::string> subjects;
    for (const EpisodeSample& e : samples) subjects.insert(e.subject);
    if (subjects.size() < 2) {
      error = "leave-one-subject-out needs episodes of at least two subjects (--subjects); found " +
              std::to_string(subjects.size());
      return false;
    }
    names.assign(subjects.begin(), subjects.end());
    for (int i = 0; i < n; ++i) {
      fold[i] = static_cast<int>(std::find(names.begin(), names.end(), samples[i].subject) -
                                 names.begin());
    }
  } else {
    if (settings.folds < 2 || settings.folds > n) {
      error = "--folds must be between 2 and the number of episodes (" + std::to_string(n) + ")";
      return false;
    }
    const std::vector<int> f = assign_folds(n, settings.folds, settings.seed, 0);
    for (int r = 0; r < n; ++r) fold[order[r]] = f[r];
    for (int k = 0; k < settings.folds; ++k) names.push_back("fold " + std::to_string(k + 1));
  }
  report = EvaluationReport{};
  report.predicted_foot.assign(n, -1);
  report.predicted_count.assign(n, -1);
  Tally model, majority, same_side, per_bin;
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    std::vector<EpisodeSample> train;
    std::vector<int> test_index;
    for (int i = 0; i < n; ++i) {
      if (fold[i] == k) {
        test_index.push_back(i);
      } else {
        train.push_back(samples[i]);
      }
    }
    if (test_index.empty()) continue;
    if (train.size() < 2) {
      error = names[k] + ": fewer than 2 episodes to fit on";
      return false;
    }
    // Baselines from the training folds.
    std::array<int, 2> feet{};
    std::array<int, kMaxCount + 1> counts{};
    std::array<int, 3> strategies{};
    std::array<std::vector<int>, kBinCount> by_bin;
    std::vector<int> all_counts;
    for (const EpisodeSample& e : train) {
      ++feet[e.starting_foot];
      ++counts[e.step_count];
      ++strategies[e.strategy];
      by_bin[gamma_bin_of(e.gamma_deg)].push_back(e.step_count);
      all_counts.push_back(e.step_count);
    }
    int dup = 0;
    const ModelFit fit = fit_model(std::move(train), settings.fit, dup);
    report.chosen.push_back(names[k] + ": foot " + fit.population.foot.chosen + "; count " +
                            fit.population.count.chosen + "; strategy " +
                            fit.population.strategy.chosen);
    const std::string text = model_to_json(fit, FitProvenance{});
    std::vector<const EpisodeSample*> test;
    test.reserve(test_index.size());
    for (int i : test_index) test.push_back(&samples[i]);
    std::vector<Prediction> pred;
    if (!predict(text, test, pred, error)) {
      error.insert(0, names[k] + ": ");
      return false;
    }
    if (pred.size() != test.size()) {
      error = names[k] + ": the predictor returned " + std::to_string(pred.size()) +
              " predictions for " + std::to_string(test.size()) + " episodes";
      return false;
    }
    const int foot_major = feet[1] > feet[0] ? 1 : 0;
    const int count_major = mode_of(counts);
    const int strategy_major = mode_of(strategies);
    const int overall_median = lower_median(all_counts);
    for (std::size_t t = 0; t < test.size(); ++t) {
      const EpisodeSample& e = *test[t];
      const Prediction& p = pred[t];
      const int foot = p.p_left >= 0.5 ? 0 : 1;
      const int count = most_likely_count(p.p_count);
      const int strategy = static_cast<int>(
          std::max_element(p.p_strategy.begin(), p.p_strategy.end()) - p.p_strategy.begin());
      model.add(e, foot, count, strategy);
      report.predicted_foot[test_index[t]] = foot;
      report.predicted_count[test_index[t]] = count;
      majority.add(e, foot_major, count_major, strategy_major);
      same_side.add(e, same_side_foot(e.dx_bh, e.gamma_deg), count_major, strategy_major);
      const auto& bin = by_bin[gamma_bin_of(e.gamma_deg)];
      per_bin.add(e, foot_major, bin.empty() ? overall_median : lower_median(bin), strategy_major);
    }
    report.folds.push_back(names[k] + ": " + std::to_string(test.size()) + " held out");
  }
  report.model = model.metrics(true, true, true);
  report.majority = majority.metrics(true, true, true);
  report.same_side = same_side.metrics(true, false, false);
  report.per_bin_median = per_bin.metrics(false, true, false);
  return true;
}

}  // namespace holostep::model
