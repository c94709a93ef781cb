// The step-count head: the prior, the per-bin frequencies (the seed's per-bin counts as a
// distribution), k nearest neighbours, and penalised multinomial regressions; the lowest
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
                 const std::vector<int>& train, Eigen::MatrixXd* warm = nullptr) {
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
    // Targets at the file's resolution (integers of kKnnPositionUnit_bh and kKnnHeadingUnit_deg),
    // so the fitter and the runtime measure the same distances.
    for (int i : train) {
      h.knn_points.push_back(
          {static_cast<double>(std::lround(s[i]->dx_bh / kKnnPositionUnit_bh)),
           static_cast<double>(std::lround(s[i]->dy_bh / kKnnPositionUnit_bh)),
           static_cast<double>(std::lround(s[i]->gamma_deg / kKnnHeadingUnit_deg)),
           static_cast<double>(s[i]->step_count)});
    }
  } else if (c.kind == CountHead::Kind::kMultinomial) {
    std::map<int, int> index;
    for (int i : train) index[s[i]->step_count] = 0;
    for (auto& [count, idx] : index) {
      idx = static_cast<int>(h.classes.size());
      h.classes.push_back(count);
    }
    std::vector<int> y;
    y.reserve(train.size());
    for (int i : train) y.push_back(index[s[i]->step_count]);
    h.terms = even_terms();
    const SoftmaxFit f = fit_softmax(design(terms, train, h.terms), y,
                                     static_cast<int>(h.classes.size()), c.penalty, warm);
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

// Scores of every kNN candidate: for each gamma scale and fold the neighbours of each held-out
// episode are sorted once, and every k reads the same list.
void score_knn(const Samples& s, const std::vector<int>& sel, const FitSettings& settings,
               int repeats, std::vector<CandidateScore>& scores, std::size_t first) {
  const int m = static_cast<int>(sel.size());
  const int kmax = *std::max_element(settings.knn_ks.begin(), settings.knn_ks.end());
  const std::size_t nk = settings.knn_ks.size();
  std::vector<double> loss(scores.size(), 0.0), hits(scores.size(), 0.0), err(scores.size(), 0.0);
  int count_per = 0;
  // Points at the file's resolution, as fit_on stores them.
  struct P {
    double x, y, c, s;
  };
  std::vector<P> pts(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double g = std::lround(s[i]->gamma_deg / kKnnHeadingUnit_deg) * kKnnHeadingUnit_deg *
                     3.14159265358979323846 / 180.0;
    pts[i] = {std::lround(s[i]->dx_bh / kKnnPositionUnit_bh) * kKnnPositionUnit_bh,
              std::lround(s[i]->dy_bh / kKnnPositionUnit_bh) * kKnnPositionUnit_bh, std::cos(g),
              std::sin(g)};
  }
  for (int rep = 0; rep < repeats; ++rep) {
    const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
    for (int f = 0; f < settings.cv_folds; ++f) {
      std::vector<int> train;
      std::vector<int> test;
      for (int r = 0; r < m; ++r) (fold[r] == f ? test : train).push_back(sel[r]);
      if (test.empty() || train.empty()) continue;
      const int k_cap = std::min<int>(kmax, static_cast<int>(train.size()));
      std::vector<std::pair<double, int>> d(train.size());
      for (int i : test) {
        const double tg = s[i]->gamma_deg * 3.14159265358979323846 / 180.0;
        const double tc = std::cos(tg);
        const double ts = std::sin(tg);
        for (std::size_t gi = 0; gi < settings.knn_gamma_scales_bh.size(); ++gi) {
          const double s2 = settings.knn_gamma_scales_bh[gi] * settings.knn_gamma_scales_bh[gi];
          for (std::size_t t = 0; t < train.size(); ++t) {
            const P& q = pts[train[t]];
            const double ex = s[i]->dx_bh - q.x;
            const double ey = s[i]->dy_bh - q.y;
            const double dc = tc - q.c;
            const double ds = ts - q.s;
            d[t] = {ex * ex + ey * ey + s2 * (dc * dc + ds * ds), static_cast<int>(t)};
          }
          std::partial_sort(d.begin(), d.begin() + k_cap, d.end());
          for (std::size_t ki = 0; ki < nk; ++ki) {
            const int k = std::min(settings.knn_ks[ki], k_cap);
            CountProbabilities p{};
            for (int j = 0; j < k; ++j) p[s[train[d[j].second]]->step_count] += 1.0 / k;
            const std::size_t c = first + ki * settings.knn_gamma_scales_bh.size() + gi;
            const int y = s[i]->step_count;
            const int med = most_likely_count(p);
            loss[c] += rps(p, y);
            hits[c] += med == y ? 1.0 : 0.0;
            err[c] += std::abs(med - y);
          }
        }
        ++count_per;
      }
    }
  }
  for (std::size_t c = first; c < first + nk * settings.knn_gamma_scales_bh.size(); ++c) {
    scores[c].loss = count_per > 0 ? loss[c] / count_per : 0.0;
    scores[c].accuracy = count_per > 0 ? hits[c] / count_per : 0.0;
    scores[c].mae = count_per > 0 ? err[c] / count_per : 0.0;
  }
}

}  // namespace

CountHead fit_count_head(const Samples& s, const Eigen::MatrixXd& terms,
                         const FitSettings& settings, bool aggregate_only) {
  const int n = static_cast<int>(s.size());
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);
  const int repeats = selection_repeats(n, settings);
  std::vector<Candidate> cands;
  cands.push_back({"prior", CountHead::Kind::kPrior});
  cands.push_back({"per_bin", CountHead::Kind::kPerBin});
  const std::size_t first_knn = cands.size();
  for (int k : settings.knn_ks) {
    for (double sc : settings.knn_gamma_scales_bh) {
      cands.push_back({name_of("knn k %g gamma_scale_bh %g", k, sc), CountHead::Kind::kKnn, k, sc});
    }
  }
  for (double l : settings.logistic_penalties) {
    cands.push_back({name_of("multinomial even-terms penalty %g", l), CountHead::Kind::kMultinomial,
                     0, 0.0, l});
  }
  std::vector<CandidateScore> scores(cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i) {
    scores[i].name = cands[i].name;
    scores[i].storable = !(cands[i].kind == CountHead::Kind::kKnn && aggregate_only);
  }
  if (!settings.knn_ks.empty()) score_knn(s, sel, settings, repeats, scores, first_knn);
  // The others fold by fold; the regressions warm-start from the previous penalty's solution.
  const int m = static_cast<int>(sel.size());
  for (int rep = 0; rep < repeats; ++rep) {
    const std::vector<int> fold = assign_folds(m, settings.cv_folds, settings.cv_seed, rep);
    for (int f = 0; f < settings.cv_folds; ++f) {
      std::vector<int> train;
      std::vector<int> test;
      for (int r = 0; r < m; ++r) (fold[r] == f ? test : train).push_back(sel[r]);
      if (test.empty() || train.empty()) continue;
      Eigen::MatrixXd warm;
      for (std::size_t ci = 0; ci < cands.size(); ++ci) {
        const Candidate& c = cands[ci];
        if (c.kind == CountHead::Kind::kKnn) continue;
        const CountHead h = fit_on(c, s, terms, train, &warm);
        CandidateScore& sc = scores[ci];
        for (int i : test) {
          const CountProbabilities p = head_count(h, s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg);
          const int y = s[i]->step_count;
          const int med = most_likely_count(p);
          sc.loss += rps(p, y);
          sc.accuracy += med == y ? 1.0 : 0.0;
          sc.mae += std::abs(med - y);
        }
      }
    }
  }
  const double held_out = static_cast<double>(m) * repeats;
  int best = -1;
  for (std::size_t ci = 0; ci < cands.size(); ++ci) {
    CandidateScore& sc = scores[ci];
    if (cands[ci].kind != CountHead::Kind::kKnn && held_out > 0) {
      sc.loss /= held_out;
      sc.accuracy /= held_out;
      sc.mae /= held_out;
    }
    if (sc.storable && (best < 0 || sc.loss < scores[best].loss)) best = static_cast<int>(ci);
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const Candidate& c = cands[best];
  CountHead fitted = fit_on(c, s, terms, all);
  fitted.cv = std::move(scores);
  fitted.chosen = c.name;
  return fitted;
}

}  // namespace holostep::model
