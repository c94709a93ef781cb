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

}  // namespace holostep::model
