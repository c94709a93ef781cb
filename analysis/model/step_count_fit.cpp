// The step-count head: the prior, the per-bin frequencies (whose median is the seed's per-bin
// median), k nearest neighbours, and penalised multinomial regressions; the lowest
// cross-validated ranked probability score wins among those the model may hold (kNN needs the
// episodes' own targets, which an aggregate-only model must not store: it is scored, reported
// and not chosen).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/softmax_regression.h"

namespace holostep::model {
namespace {

// Ranked probability score: sum over c of (F(c) - [y <= c])^2; for a sure prediction it is the
// absolute error.
double rps(const CountProbabilities& p, int y) {
  double f = 0.0;
  double s = 0.0;
  for (int c = 0; c <= kMaxCount; ++c) {
    f += p[c];
    const double o = c >= y ? 1.0 : 0.0;
    s += (f - o) * (f - o);
  }
  return s;
}

struct Candidate {
  std::string name;
  CountHead::Kind kind = CountHead::Kind::kPrior;
  int k = 0;
  double scale = 0.0;
  double penalty = 0.0;
};

CountHead fit_on(const Candidate& c, const Samples& s, const Eigen::MatrixXd& terms,
                 const std::vector<int>& train) {
  CountHead h;
  h.kind = c.kind;
  if (c.kind == CountHead::Kind::kPerBin) {
    std::array<std::array<int, kMaxCount + 1>, kBinCount> counts{};
    std::array<int, kMaxCount + 1> overall{};
    for (int i : train) {
      ++counts[gamma_bin_of(s[i]->gamma_deg)][s[i]->step_count];
      ++overall[s[i]->step_count];
    }
    for (int b = 0; b < kBinCount; ++b) {
      int n = 0;
      for (int v : counts[b]) n += v;
      const auto& use = n > 0 ? counts[b] : overall;
      const int total = n > 0 ? n : static_cast<int>(train.size());
      for (int k = 0; k <= kMaxCount; ++k) h.per_bin[b][k] = static_cast<double>(use[k]) / total;
    }
  } else if (c.kind == CountHead::Kind::kKnn) {
    h.knn_k = c.k;
    h.knn_gamma_scale_bh = c.scale;
    for (int i : train) {
      h.knn_points.push_back(
          {s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg, static_cast<double>(s[i]->step_count)});
    }
  } else if (c.kind == CountHead::Kind::kMultinomial) {
    std::map<int, int> index;
    for (int i : train) index[s[i]->step_count] = 0;
    for (auto& [count, idx] : index) {
      idx = static_cast<int>(h.classes.size());
      h.classes.push_back(count);
    }
    std::vector<int> y;
    for (int i : train) y.push_back(index[s[i]->step_count]);
    h.terms = even_terms();
    const SoftmaxFit f = fit_softmax(design(terms, train, h.terms), y,
                                     static_cast<int>(h.classes.size()), c.penalty);
    for (std::size_t k = 0; k < h.classes.size(); ++k) {
      std::vector<double> row(h.terms.size());
      for (std::size_t j = 0; j < h.terms.size(); ++j)
        row[j] = f.coef(static_cast<Eigen::Index>(k), j);
      h.coef.push_back(row);
    }
  }
  return h;
}

std::string name_of(const char* f, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

CountHead fit_count_head(const Samples& s, const Eigen::MatrixXd& terms,
                         const FitSettings& settings, bool aggregate_only) {
  const int n = static_cast<int>(s.size());
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);
  std::vector<Candidate> cands;
  cands.push_back({"prior", CountHead::Kind::kPrior});
  cands.push_back({"per_bin", CountHead::Kind::kPerBin});
  for (int k : settings.knn_ks) {
    for (double sc : settings.knn_gamma_scales_bh) {
      cands.push_back({name_of("knn k %g gamma_scale_bh %g", k, sc), CountHead::Kind::kKnn, k, sc});
    }
  }
  for (double l : settings.logistic_penalties) {
    cands.push_back({name_of("multinomial even-terms penalty %g", l), CountHead::Kind::kMultinomial,
                     0, 0.0, l});
  }
  CountHead head;
  int best = -1;
  for (const Candidate& c : cands) {
    CandidateScore sc;
    sc.name = c.name;
    sc.storable = !(c.kind == CountHead::Kind::kKnn && aggregate_only);
    const int m = static_cast<int>(sel.size());
    double loss = 0.0;
    double hits = 0.0;
    double err = 0.0;
    int count = 0;
    for (int rep = 0; rep < settings.cv_repeats; ++rep) {
      const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
      for (int f = 0; f < settings.cv_folds; ++f) {
        std::vector<int> train;
        std::vector<int> test;
        for (int r = 0; r < m; ++r) (fold[r] == f ? test : train).push_back(sel[r]);
        if (test.empty() || train.empty()) continue;
        const CountHead h = fit_on(c, s, terms, train);
        for (int i : test) {
          const CountProbabilities p = head_count(h, s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg);
          const int y = s[i]->step_count;
          const int med = median_count(p);
          loss += rps(p, y);
          hits += med == y ? 1.0 : 0.0;
          err += std::abs(med - y);
          ++count;
        }
      }
    }
    sc.loss = count > 0 ? loss / count : 0.0;
    sc.accuracy = count > 0 ? hits / count : 0.0;
    sc.mae = count > 0 ? err / count : 0.0;
    head.cv.push_back(sc);
    const int i = static_cast<int>(head.cv.size()) - 1;
    if (sc.storable && (best < 0 || sc.loss < head.cv[best].loss)) best = i;
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const Candidate& c = cands[best];
  CountHead fitted = fit_on(c, s, terms, all);
  fitted.cv = std::move(head.cv);
  fitted.chosen = c.name;
  return fitted;
}

}  // namespace holostep::model
