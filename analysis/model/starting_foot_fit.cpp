// The starting-foot head: the prior, the plain per-bin QDA (its reg_param by cross-validation),
// the QDA shrunk toward the prior, and penalised logistic regressions on two term sets; the
// lowest cross-validated log-loss wins.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/softmax_regression.h"

namespace holostep::model {
namespace {

double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

std::string name_of(const char* kind, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %g", kind, v);
  return buf;
}

std::array<QdaFit, kBinCount> fit_bins(const Samples& s, const std::vector<int>& rows,
                                       const QdaSettings& q) {
  std::array<std::vector<QdaSample>, kBinCount> by_bin;
  for (int i : rows) {
    by_bin[gamma_bin_of(s[i]->gamma_deg)].push_back(
        {s[i]->dx_bh, s[i]->dy_bh, s[i]->starting_foot});
  }
  std::array<QdaFit, kBinCount> out;
  for (int b = 0; b < kBinCount; ++b) out[b] = fit_qda(by_bin[b], q);
  return out;
}

// A candidate: fits on train rows and fills p_left for the test rows.
struct Candidate {
  std::string name;
  int kind = 0;  // 0 prior, 1 qda, 2 qda shrunk, 3 logistic
  double reg = 0.0;
  double m = 0.0;
  TermSet terms;
  double penalty = 0.0;
};

void predict_fold(const Candidate& c, const Samples& s, const Eigen::MatrixXd& terms,
                  const std::vector<int>& train, const std::vector<int>& test,
                  const QdaSettings& q_base, std::vector<double>& p_left, Eigen::MatrixXd* warm) {
  if (c.kind == 0) {
    for (int i : test) p_left[i] = sigmoid(prior_logit_left(s[i]->dx_bh, s[i]->gamma_deg));
    return;
  }
  if (c.kind == 1 || c.kind == 2) {
    QdaSettings q = q_base;
    q.reg_param = c.reg;
    FootHead h;
    h.kind = c.kind == 1 ? FootHead::Kind::kQda : FootHead::Kind::kQdaShrunk;
    h.prior_episodes = c.m;
    h.qda = fit_bins(s, train, q);
    for (int i : test) p_left[i] = head_p_left(h, s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg);
    return;
  }
  std::vector<int> y;
  y.reserve(train.size());
  for (int i : train) y.push_back(s[i]->starting_foot);
  const SoftmaxFit f = fit_softmax(design(terms, train, c.terms), y, 2, c.penalty, warm);
  const Eigen::MatrixXd xt = design(terms, test, c.terms);
  for (std::size_t r = 0; r < test.size(); ++r) {
    p_left[test[r]] = sigmoid((f.coef.row(0) - f.coef.row(1)).dot(xt.row(r)));
  }
}

}  // namespace

FootHead fit_foot_head(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                       bool aggregate_only) {
  QdaSettings q_base;
  q_base.min_class_count = aggregate_only ? std::max(2, settings.min_aggregate_count) : 2;
  const int n = static_cast<int>(s.size());
  const std::vector<int> sel = selection_subset(n, settings.selection_max_episodes);

  std::vector<Candidate> cands;
  cands.push_back({"prior", 0, 0.0, 0.0, {}, 0.0});
  for (double r : settings.qda_reg_params)
    cands.push_back({name_of("qda reg_param", r), 1, r, 0.0, {}, 0.0});
  for (double l : settings.logistic_penalties) {
    cands.push_back({name_of("logistic odd-terms penalty", l), 3, 0, 0, odd_terms(), l});
    cands.push_back({name_of("logistic all-terms penalty", l), 3, 0, 0, all_terms(), l});
  }
  const int repeats = selection_repeats(n, settings);
  // Regressions warm-start from the last solution of the same terms and fold.
  std::map<std::tuple<std::size_t, int, int>, Eigen::MatrixXd> warm;
  // Scores over the selection subset, folds in its order.
  auto score = [&](const Candidate& c) {
    CandidateScore out;
    out.name = c.name;
    const int m = static_cast<int>(sel.size());
    std::vector<double> p(n, 0.5);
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
        predict_fold(c, s, terms, train, test, q_base, p, &warm[{c.terms.size(), rep, f}]);
        for (int i : test) {
          const double pl =
              std::clamp(p[i], settings.probability_floor, 1.0 - settings.probability_floor);
          const bool left = s[i]->starting_foot == 0;
          loss += -std::log(left ? pl : 1.0 - pl);
          hits += ((p[i] >= 0.5) == left) ? 1.0 : 0.0;
          ++count;
        }
      }
    }
    out.loss = count > 0 ? loss / count : 0.0;
    out.accuracy = count > 0 ? hits / count : 0.0;
    return out;
  };
  FootHead head;
  std::vector<CandidateScore> scores;
  scores.reserve(cands.size());
  for (const Candidate& c : cands) scores.push_back(score(c));
  // The plain QDA's reg_param: the best of the QDA candidates; then its shrunk versions.
  int best_qda = -1;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (cands[i].kind == 1 && (best_qda < 0 || scores[i].loss < scores[best_qda].loss)) {
      best_qda = static_cast<int>(i);
    }
  }
  const double reg = best_qda >= 0 ? cands[best_qda].reg : 0.0;
  for (double m : settings.qda_prior_episodes) {
    Candidate c{name_of("qda_shrunk prior_episodes", m), 2, reg, m, {}, 0.0};
    cands.push_back(c);
    scores.push_back(score(c));
  }
  int best = 0;
  for (std::size_t i = 1; i < cands.size(); ++i) {
    if (scores[i].loss < scores[best].loss) best = static_cast<int>(i);
  }
  head.cv = scores;
  head.chosen = cands[best].name;

  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  QdaSettings q = q_base;
  q.reg_param = reg;
  head.qda_reg_param = reg;
  head.qda = fit_bins(s, all, q);
  const Candidate& c = cands[best];
  switch (c.kind) {
    case 0:
      head.kind = FootHead::Kind::kPrior;
      break;
    case 1:
      head.kind = FootHead::Kind::kQda;
      break;
    case 2:
      head.kind = FootHead::Kind::kQdaShrunk;
      head.prior_episodes = c.m;
      break;
    default: {
      head.kind = FootHead::Kind::kLogistic;
      std::vector<int> y;
      y.reserve(all.size());
      for (int i : all) y.push_back(s[i]->starting_foot);
      const SoftmaxFit f = fit_softmax(design(terms, all, c.terms), y, 2, c.penalty);
      head.terms = c.terms;
      for (std::size_t j = 0; j < c.terms.size(); ++j) {
        head.coef.push_back(f.coef(0, j) - f.coef(1, j));
      }
    }
  }
  return head;
}

Eigen::MatrixXd term_matrix(const Samples& s) {
  Eigen::MatrixXd m(s.size(), kTermCount);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto v =
        target_terms(s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg * 3.14159265358979323846 / 180.0);
    for (int j = 0; j < kTermCount; ++j) m(i, j) = v[j];
  }
  return m;
}

Eigen::MatrixXd design(const Eigen::MatrixXd& terms, const std::vector<int>& rows,
                       const TermSet& set) {
  Eigen::MatrixXd x(rows.size(), set.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t j = 0; j < set.size(); ++j) x(r, j) = terms(rows[r], set[j]);
  }
  return x;
}

}  // namespace holostep::model
