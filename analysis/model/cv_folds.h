// The folds of the fit's model selection: repeated K-fold over episodes in take order, each
// repeat a seeded Fisher-Yates permutation (the same on every platform: no std::shuffle).
#pragma once

#include <cstdint>
#include <vector>

namespace holostep::model {

// fold[i] in [0, folds) for i in [0, n): fold sizes differ by at most one.
std::vector<int> assign_folds(int n, int folds, std::uint64_t seed, int repeat);

// Every `step`-th index of [0, n) so that at most `max_count` remain (all when n <= max_count).
std::vector<int> selection_subset(int n, int max_count);

// Repeats of the selection: settings.cv_repeats, or 1 when the episodes are more than the
// selection subset holds (a subset that large gives stable scores from one repeat).
struct FitSettings;
int selection_repeats(int n, const FitSettings& settings);

// The model selection's folds over n episodes: for every repeat and fold, the training and the
// held-out indices (of the selection subset), the same for every candidate of every head.
struct FoldSplit {
  std::vector<int> train;
  std::vector<int> test;
};
std::vector<FoldSplit> selection_splits(int n, const FitSettings& settings);
// n_test / n_train of those folds (the resampled-t correction, candidate_selection.h).
double selection_test_train_ratio(const FitSettings& settings);

}  // namespace holostep::model
