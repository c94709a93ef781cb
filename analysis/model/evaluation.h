// `holostep evaluate`: K-fold or leave-one-subject-out cross-validation of the whole fit. Each
// fold refits the model on the other folds (its own model selection included), writes it as
// holostep.model/1 and has the caller predict the held-out episodes from that text (the CLI
// predicts through the runtime loader and queries, exactly as an engine would), beside trivial
// baselines fitted on the same folds.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "analysis/model/model_fit.h"

namespace holostep::model {

struct Prediction {
  double p_left = 0.5;
  CountProbabilities p_count{};
  std::array<double, 3> p_strategy{};
};

// Predicts `test` from the model text into `out` (one each); false with `error` on failure.
using PredictFromModel =
    std::function<bool(const std::string& model_json, const std::vector<const EpisodeSample*>& test,
                       std::vector<Prediction>& out, std::string& error)>;

struct EvaluationSettings {
  int folds = 10;
  bool leave_one_subject_out = false;
  std::uint64_t seed = 2016;  // outer folds (the fit's own selection has FitSettings::cv_seed)
  FitSettings fit;
};

struct Metrics {
  int n = 0;
  double foot_accuracy = 0.0;
  double count_exact = 0.0;
  double count_within_one = 0.0;
  double count_mae = 0.0;
  double strategy_accuracy = 0.0;
};

struct EvaluationReport {
  Metrics model;
  Metrics majority;                // the training folds' most frequent foot, count and strategy
  Metrics same_side;               // foot on the target's side (turn side when straight ahead)
  Metrics per_bin_median;          // the training folds' median count of the target's bin
  std::vector<std::string> folds;  // per fold: its name and size
  // Per sample (in the order given): the model's predicted foot and count.
  std::vector<int> predicted_foot;
  std::vector<int> predicted_count;
  std::vector<std::string> chosen;  // per fold: the heads the fit chose
};

// `samples` in any order (they are sorted as the fit sorts them); false with `error` when a fold
// cannot be predicted or there is nothing to hold out.
bool evaluate(const std::vector<EpisodeSample>& samples, const EvaluationSettings& settings,
              const PredictFromModel& predict, EvaluationReport& report, std::string& error);

// The same-side rule: 0 left / 1 right.
int same_side_foot(double dx_bh, double gamma_deg);

}  // namespace holostep::model
