// `holostep evaluate`: the whole fit judged on episodes it never saw, two ways.
// - Nested cross-validation: outer K folds (repeated with other draws); each outer fold refits
//   the model on the others (its own model selection by repeated inner CV included), writes it
//   as holostep.model/1 and predicts the held-out episodes through the runtime loader and
//   queries, exactly as an engine would.
// - A fixed held-out half (`--split`): fit on one half, score the other, then the other way round.
// Beside the model's choice, every candidate family of each head (its member the inner CV ranks
// best, fitted on the same training episodes) is scored on the same held-out episodes through the
// runtime's formulas, with the interval of its paired difference from the head's baseline.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "analysis/model/model_fit.h"

namespace holostep::model {

struct EvaluationSettings {
  int folds = 10;
  int repeats = 1;  // outer draws of the folds (seed, seed + 1, ...)
  bool leave_one_subject_out = false;
  std::uint64_t seed = 2016;  // outer folds (the fit's own selection has FitSettings::cv_seed)
  // Instead of cross-validation: take -> half (0 or 1); fit on each half, score the other.
  std::map<std::string, int> halves;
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

// One row of a head's table: the model's choice ("model"), or a candidate family.
struct FamilyFigures {
  std::string family;
  int n = 0;
  double hit = 0.0;     // accuracy (foot, strategy) or exact rate (count)
  double within = 0.0;  // count: within one
  double mae = 0.0;     // count
  double loss = 0.0;    // the head's selection loss, per episode
  Interval hit_vs_baseline, mae_vs_baseline, loss_vs_baseline;  // this minus the baseline
  std::map<std::string, int> members;  // which member stood for the family, how many folds
};

inline constexpr int kHeadCount = 3;  // starting foot, step count, strategy
const char* head_name(int head);

struct EvaluationReport {
  std::string protocol;  // "10-fold cross-validation, 1 draw", "held-out halves"
  Metrics model;
  Metrics majority;  // the training folds' most frequent foot, count and strategy
  std::array<std::vector<FamilyFigures>, kHeadCount> heads;  // "model" first, then families
  std::vector<std::string> folds;                            // per fold: its name and size
  // Per sample (in the order given; the last draw): the model's predicted foot and count.
  std::vector<int> predicted_foot;
  std::vector<int> predicted_count;
  std::vector<std::string> chosen;  // per fold: the heads the fit chose
};

// `samples` in any order (they are sorted as the fit sorts them); false with `error` when a fold
// cannot be fitted or predicted, or there is nothing to hold out.
bool evaluate(const std::vector<EpisodeSample>& samples, const EvaluationSettings& settings,
              EvaluationReport& report, std::string& error);

// The halves of a design split: CSV with a take column (`take`, or `file` whose extension is
// dropped) and either `half` (0/1) or the seed's `target_index` (8 orientations per position:
// position p = index / 8, orientation o = index % 8, half = (p + o / 2) mod 2, so every position
// and every orientation is in both halves and a repeated trial stays with its entry).
bool read_halves(const std::string& path, std::map<std::string, int>& halves, std::string& error);

}  // namespace holostep::model
