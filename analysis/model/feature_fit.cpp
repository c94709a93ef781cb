// A strategy feature's mean over the target space: ridge regression on the even terms (the
// features do not change when a target is mirrored), penalty by cross-validated squared error;
// its spread: the residuals' standard deviation per bin (all residuals where a bin has too few).
#include <cmath>

#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/ridge_regression.h"

namespace holostep::model {

FeatureHead fit_feature_head(const Samples& s, const Eigen::MatrixXd& terms, int feature,
                             const FitSettings& settings, bool aggregate_only) {
  FeatureHead h;
  const int n = static_cast<int>(s.size());
  const int need = aggregate_only ? settings.min_aggregate_count : 2;
  if (n < std::max(need, 2)) return h;
  h.terms = even_terms();
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);
  double best_mse = 0.0;
  for (std::size_t li = 0; li < settings.feature_penalties.size(); ++li) {
    const double l = settings.feature_penalties[li];
    const int m = static_cast<int>(sel.size());
    double se = 0.0;
    int count = 0;
    for (int rep = 0; rep < selection_repeats(n, settings); ++rep) {
      const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
      for (int f = 0; f < settings.cv_folds; ++f) {
        std::vector<int> train;
        std::vector<int> test;
        for (int r = 0; r < m; ++r) (fold[r] == f ? test : train).push_back(sel[r]);
        if (test.empty() || train.size() < 2) continue;
        Eigen::VectorXd y(train.size());
        for (std::size_t r = 0; r < train.size(); ++r) y(r) = s[train[r]]->features[feature];
        const Eigen::VectorXd w = ridge(design(terms, train, h.terms), y, l).col(0);
        const Eigen::VectorXd pred = design(terms, test, h.terms) * w;
        for (std::size_t r = 0; r < test.size(); ++r) {
          const double e = pred(r) - s[test[r]]->features[feature];
          se += e * e;
          ++count;
        }
      }
    }
    const double mse = count > 0 ? se / count : 0.0;
    if (li == 0 || mse < best_mse) {
      best_mse = mse;
      h.penalty = l;
    }
  }
  h.cv_rmse = std::sqrt(best_mse);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y(i) = s[i]->features[feature];
  const Eigen::MatrixXd x = design(terms, all, h.terms);
  const Eigen::VectorXd w = ridge(x, y, h.penalty).col(0);
  h.coef.assign(w.data(), w.data() + w.size());
  const Eigen::VectorXd res = y - x * w;
  std::array<double, kBinCount> ss{};
  std::array<int, kBinCount> nb{};
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const int b = gamma_bin_of(s[i]->gamma_deg);
    ss[b] += res(i) * res(i);
    ++nb[b];
    total += res(i) * res(i);
  }
  const double overall = std::sqrt(total / std::max(1, n - 1));
  for (int b = 0; b < kBinCount; ++b) {
    h.sd_by_bin[b] = nb[b] >= std::max(need, 3) ? std::sqrt(ss[b] / (nb[b] - 1)) : overall;
  }
  h.fitted = true;
  return h;
}

}  // namespace holostep::model
