// The strategy head: the prior, per-bin frequencies (with a pseudo-count per class) or a
// penalised softmax regression, by the cross-validated log-loss. Every episode is fitted: the
// label's turn-in-place rule measures the translation over the movement, not between the rests'
// mean poses as the target does, so near 0.1 bh the two disagree (10 of the seed's 188 trials)
// and a hard rule on the target would be wrong there.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/softmax_regression.h"

namespace holostep::model {
namespace {

// Score of a class that was never observed: it keeps a probability of about e^-20 relative to
// the others (an unobserved class cannot be fitted; a finite score keeps the file's maths finite).
constexpr double kUnseenClassScore = -20.0;

struct Candidate {
  std::string name;
  StrategyHead::Kind kind = StrategyHead::Kind::kPrior;
  double penalty = 0.0;
};

StrategyHead fit_on(const Candidate& c, const Samples& s, const Eigen::MatrixXd& terms,
                    const std::vector<int>& train, const FitSettings& settings,
                    Eigen::MatrixXd* warm = nullptr) {
  StrategyHead h;
  h.kind = c.kind;
  h.turn_in_place_bh = settings.turn_in_place_bh;
  const std::vector<int>& moved = train;
  for (int i : train) ++h.counts[gamma_bin_of(s[i]->gamma_deg)][s[i]->strategy];
  if (c.kind == StrategyHead::Kind::kPerBin) {
    std::array<std::array<double, 3>, kBinCount> n{};
    for (int i : moved) n[gamma_bin_of(s[i]->gamma_deg)][s[i]->strategy] += 1.0;
    const double a = settings.strategy_pseudo_count;
    for (int b = 0; b < kBinCount; ++b) {
      const double total = n[b][0] + n[b][1] + n[b][2] + 3.0 * a;
      for (int k = 0; k < 3; ++k) h.per_bin[b][k] = (n[b][k] + a) / total;
    }
  } else if (c.kind == StrategyHead::Kind::kSoftmax) {
    h.terms = strategy_terms();
    std::array<int, 3> index{-1, -1, -1};
    std::vector<int> present;
    for (int i : moved) index[s[i]->strategy] = 0;
    for (int k = 0; k < 3; ++k) {
      if (index[k] == 0) {
        index[k] = static_cast<int>(present.size());
        present.push_back(k);
      }
    }
    for (int k = 0; k < 3; ++k) {
      h.coef[k].assign(h.terms.size(), 0.0);
      if (index[k] < 0) h.coef[k][0] = kUnseenClassScore;
    }
    if (present.size() >= 2) {
      std::vector<int> y;
      y.reserve(moved.size());
      for (int i : moved) y.push_back(index[s[i]->strategy]);
      const SoftmaxFit f = fit_softmax(design(terms, moved, h.terms), y,
                                       static_cast<int>(present.size()), c.penalty, warm);
      for (std::size_t k = 0; k < present.size(); ++k) {
        for (std::size_t j = 0; j < h.terms.size(); ++j) {
          h.coef[present[k]][j] = f.coef(static_cast<Eigen::Index>(k), j);
        }
      }
    }
  }
  return h;
}

}  // namespace

StrategyHead fit_strategy_head(const Samples& s, const Eigen::MatrixXd& terms,
                               const FitSettings& settings) {
  const int n = static_cast<int>(s.size());
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);
  std::vector<Candidate> cands = {{"prior", StrategyHead::Kind::kPrior},
                                  {"per_bin", StrategyHead::Kind::kPerBin}};
  for (double l : settings.logistic_penalties) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "softmax penalty %g", l);
    cands.push_back({buf, StrategyHead::Kind::kSoftmax, l});
  }
  const int repeats = selection_repeats(n, settings);
  std::map<std::pair<int, int>, Eigen::MatrixXd> warm;  // per (repeat, fold)
  std::vector<CandidateScore> scores;
  int best = 0;
  for (const Candidate& c : cands) {
    CandidateScore sc;
    sc.name = c.name;
    const int m = static_cast<int>(sel.size());
    double loss = 0.0;
    double hits = 0.0;
    int count = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
      for (int f = 0; f < settings.cv_folds; ++f) {
        std::vector<int> train;
        std::vector<int> test;
        for (int r = 0; r < m; ++r) (fold[r] == f ? test : train).push_back(sel[r]);
        if (test.empty() || train.empty()) continue;
        const StrategyHead h = fit_on(c, s, terms, train, settings, &warm[{rep, f}]);
        for (int i : test) {
          const auto p = head_strategy(h, s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg);
          const int y = s[i]->strategy;
          loss += -std::log(std::clamp(p[y], settings.probability_floor, 1.0));
          const int arg = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
          hits += arg == y ? 1.0 : 0.0;
          ++count;
        }
      }
    }
    sc.loss = count > 0 ? loss / count : 0.0;
    sc.accuracy = count > 0 ? hits / count : 0.0;
    scores.push_back(sc);
    if (sc.loss < scores[best].loss) best = static_cast<int>(scores.size()) - 1;
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  StrategyHead h = fit_on(cands[best], s, terms, all, settings);
  h.cv = std::move(scores);
  h.chosen = cands[best].name;
  return h;
}

}  // namespace holostep::model
