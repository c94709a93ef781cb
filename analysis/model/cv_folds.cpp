#include "analysis/model/cv_folds.h"

#include "analysis/model/fit_settings.h"

#include <algorithm>
#include <numeric>

namespace holostep::model {
namespace {

// splitmix64: a small generator whose output is fixed by its definition.
std::uint64_t next(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<int> assign_folds(int n, int folds, std::uint64_t seed, int repeat) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::uint64_t state = seed * 0x100000001B3ULL + static_cast<std::uint64_t>(repeat) + 1;
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(next(state) % static_cast<std::uint64_t>(i + 1));
    std::swap(order[i], order[j]);
  }
  std::vector<int> fold(n);
  for (int r = 0; r < n; ++r) fold[order[r]] = r % std::max(1, folds);
  return fold;
}

std::vector<int> selection_subset(int n, int max_count) {
  std::vector<int> out;
  const int step = n <= max_count ? 1 : (n + max_count - 1) / max_count;
  for (int i = 0; i < n; i += step) out.push_back(i);
  return out;
}

int selection_repeats(int n, const FitSettings& settings) {
  return n > settings.selection_max_episodes ? 1 : settings.cv_repeats;
}

std::vector<FoldSplit> selection_splits(int n, const FitSettings& settings) {
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);
  const int m = static_cast<int>(sel.size());
  std::vector<FoldSplit> out;
  for (int rep = 0; rep < selection_repeats(n, settings); ++rep) {
    const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
    for (int f = 0; f < settings.cv_folds; ++f) {
      FoldSplit split;
      for (int r = 0; r < m; ++r) (fold[r] == f ? split.test : split.train).push_back(sel[r]);
      if (!split.test.empty() && !split.train.empty()) out.push_back(std::move(split));
    }
  }
  return out;
}

double selection_test_train_ratio(const FitSettings& settings) {
  return settings.cv_folds > 1 ? 1.0 / (settings.cv_folds - 1) : 1.0;
}

}  // namespace holostep::model
