// The fit's choice among a head's candidates (docs/model-format.md §How holostep fit makes it).
// Every candidate is scored on the same repeated K folds; per fold the mean loss, hit rate and
// absolute error of its held-out episodes. The choice prefers what generalises and never what
// does worse than the head's baseline:
// 1. admissible are the baseline and the candidates no worse than it on the point prediction
//    (paired mean differences of the hit rate and, for counts, of the absolute error) that beat
//    it by more than the noise (mean minus admission_z standard errors >= 0) on one of those or
//    on the loss;
// 2. of those, the lowest loss (a proper score: log-loss, ranked probability score);
// 3. then the first admissible candidate in the head's list (simplest first) whose loss is
//    within noise_z standard errors of that one's (paired over the folds).
//
// The noise is the corrected resampled standard error of the paired fold differences (Nadeau
// and Bengio, "Inference for the Generalization Error", Machine Learning 52, 2003): repeated
// K-fold folds share training episodes, so the plain s/sqrt(J) is too small; the correction
// replaces 1/J by 1/J + n_test/n_train.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "analysis/model/model_fit.h"

namespace holostep::model {

// The heads' selection losses for one episode: the starting foot's and the strategy's log-loss
// (probabilities clipped to [floor, 1 - floor]) and the step count's ranked probability score
// sum_c (F(c) - [y <= c])^2 (for a sure prediction, the absolute error).
double foot_log_loss(double p_left, int foot, double floor);
double class_log_loss(double p_of_label, double floor);
double ranked_probability_score(std::span<const double> p, int count);

// Sums over one fold's held-out episodes.
struct FoldScore {
  double loss = 0.0;
  double hits = 0.0;
  double abs_error = 0.0;
  int n = 0;
};
using FoldScores = std::vector<FoldScore>;  // one per (repeat, fold), the same folds for all

struct SelectionSettings {
  double admission_z = 1.0;     // admissible: hit-rate gain - admission_z * SE >= 0
  double noise_z = 1.0;         // "within the noise": mean paired loss excess <= noise_z * SE
  double test_train_ratio = 0;  // n_test / n_train of a fold (1 / (K - 1))
  bool has_mae = false;         // counts: the absolute error is a point metric too
};

// Fills each score's means (per episode over all folds) and its intervals against
// scores[baseline], then returns the chosen index (the baseline when no candidate qualifies).
// Candidates with storable == false are scored but never chosen.
int choose_candidate(const std::vector<FoldScores>& folds, std::vector<CandidateScore>& scores,
                     int baseline, const SelectionSettings& settings);

// Per family (in order of first appearance), the storable candidate with the lowest loss.
std::vector<int> family_representatives(const std::vector<CandidateScore>& scores);

// Mean and 95 % interval of paired differences d (corrected as above with `test_train_ratio`;
// 0 for independent samples such as the episodes of a held-out half).
Interval paired_interval(const std::vector<double>& d, double test_train_ratio);

}  // namespace holostep::model
