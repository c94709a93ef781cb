#include "analysis/model/candidate_selection.h"

#include <algorithm>
#include <cmath>

namespace holostep::model {
namespace {

// Student's t 0.975 quantile with df degrees of freedom: the Cornish-Fisher expansion around the
// normal quantile (within 0.1 % of the exact value from 3 degrees of freedom; 0.8 % at 2).
double t975(int df) {
  constexpr double z = 1.959963984540054;
  if (df <= 0) return z;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  const double z9 = z7 * z * z;
  const double g[4] = {(z3 + z) / 4.0, (5 * z5 + 16 * z3 + 3 * z) / 96.0,
                       (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / 384.0,
                       (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / 92160.0};
  const double v = df;
  return z + g[0] / v + g[1] / (v * v) + g[2] / (v * v * v) + g[3] / (v * v * v * v);
}

struct Moments {
  double mean = 0.0;
  double se = 0.0;  // corrected standard error of the mean
  int n = 0;
};

Moments paired(const std::vector<double>& d, double ratio) {
  Moments m;
  m.n = static_cast<int>(d.size());
  if (m.n == 0) return m;
  double s = 0.0;
  for (double v : d) s += v;
  m.mean = s / m.n;
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double v : d) ss += (v - m.mean) * (v - m.mean);
  const double var = ss / (m.n - 1);
  m.se = std::sqrt((1.0 / m.n + ratio) * var);
  return m;
}

double fold_mean(const FoldScore& f, double FoldScore::*field) {
  return f.n > 0 ? f.*field / f.n : 0.0;
}

std::vector<double> differences(const FoldScores& a, const FoldScores& b,
                                double FoldScore::*field) {
  std::vector<double> d;
  d.reserve(a.size());
  for (std::size_t f = 0; f < a.size() && f < b.size(); ++f) {
    if (a[f].n == 0 || b[f].n == 0) continue;
    d.push_back(fold_mean(a[f], field) - fold_mean(b[f], field));
  }
  return d;
}

}  // namespace

double foot_log_loss(double p_left, int foot, double floor) {
  const double p = std::clamp(p_left, floor, 1.0 - floor);
  return -std::log(foot == 0 ? p : 1.0 - p);
}

double class_log_loss(double p_of_label, double floor) {
  return -std::log(std::clamp(p_of_label, floor, 1.0));
}

double ranked_probability_score(std::span<const double> p, int count) {
  double f = 0.0;
  double s = 0.0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    f += p[c];
    const double o = static_cast<int>(c) >= count ? 1.0 : 0.0;
    s += (f - o) * (f - o);
  }
  return s;
}

Interval paired_interval(const std::vector<double>& d, double test_train_ratio) {
  const Moments m = paired(d, test_train_ratio);
  const double half = t975(m.n - 1) * m.se;
  return {m.mean, m.mean - half, m.mean + half};
}

std::vector<int> family_representatives(const std::vector<CandidateScore>& scores) {
  std::vector<std::string> families;
  std::vector<int> best;
  for (int c = 0; c < static_cast<int>(scores.size()); ++c) {
    if (!scores[c].storable) continue;
    const auto it = std::find(families.begin(), families.end(), scores[c].family);
    if (it == families.end()) {
      families.push_back(scores[c].family);
      best.push_back(c);
    } else {
      int& b = best[it - families.begin()];
      if (scores[c].loss < scores[b].loss) b = c;
    }
  }
  return best;
}

int choose_candidate(const std::vector<FoldScores>& folds, std::vector<CandidateScore>& scores,
                     int baseline, const SelectionSettings& settings) {
  const int n = static_cast<int>(scores.size());
  for (int c = 0; c < n; ++c) {
    FoldScore total;
    for (const FoldScore& f : folds[c]) {
      total.loss += f.loss;
      total.hits += f.hits;
      total.abs_error += f.abs_error;
      total.n += f.n;
    }
    const double d = std::max(1, total.n);
    scores[c].loss = total.loss / d;
    scores[c].accuracy = total.hits / d;
    scores[c].mae = total.abs_error / d;
    const double r = settings.test_train_ratio;
    scores[c].loss_vs_baseline =
        paired_interval(differences(folds[c], folds[baseline], &FoldScore::loss), r);
    scores[c].accuracy_vs_baseline =
        paired_interval(differences(folds[c], folds[baseline], &FoldScore::hits), r);
    scores[c].mae_vs_baseline =
        paired_interval(differences(folds[c], folds[baseline], &FoldScore::abs_error), r);
  }
  // Admissible: the baseline, and every candidate that is no worse than it on the point
  // prediction (mean paired differences: hit rate, for counts also the absolute error) and beats
  // it by more than the noise (mean - z SE >= 0) on one of them or on the loss.
  const double r = settings.test_train_ratio;
  constexpr double kTie = 1e-12;
  std::vector<bool> admissible(n, false);
  for (int c = 0; c < n; ++c) {
    if (c == baseline) {
      admissible[c] = true;
      continue;
    }
    if (!scores[c].storable) continue;
    const Moments hit = paired(differences(folds[c], folds[baseline], &FoldScore::hits), r);
    bool beats = hit.mean - settings.admission_z * hit.se >= -kTie;
    bool no_worse = hit.mean >= -kTie;
    if (settings.has_mae) {
      const Moments err = paired(differences(folds[c], folds[baseline], &FoldScore::abs_error), r);
      beats = beats || -err.mean - settings.admission_z * err.se >= -kTie;
      no_worse = no_worse && err.mean <= kTie;
    }
    const Moments loss = paired(differences(folds[c], folds[baseline], &FoldScore::loss), r);
    beats = beats || -loss.mean - settings.admission_z * loss.se >= -kTie;
    admissible[c] = beats && no_worse;
  }
  for (int c = 0; c < n; ++c) scores[c].admissible = admissible[c];
  // Among them the lowest loss, then the first (simplest) whose loss is within the noise of it.
  int best = baseline;
  for (int c = 0; c < n; ++c) {
    if (admissible[c] && scores[c].loss < scores[best].loss) best = c;
  }
  for (int c = 0; c < n; ++c) {
    if (!admissible[c]) continue;
    if (c == best) return c;
    const Moments m = paired(differences(folds[c], folds[best], &FoldScore::loss), r);
    if (m.mean <= settings.noise_z * m.se) return c;
  }
  return best;
}

}  // namespace holostep::model
