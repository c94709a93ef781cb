// The starting-foot head. Candidates, simplest first (the order the choice prefers): the same-side
// rule (the baseline: the foot on the target's side, right as often as it is on the training
// folds), the prior, penalised logistic regressions on the odd terms, the smoothers (k nearest
// targets, kernel-weighted means) on a grid, logistic regressions on all terms, the plain per-bin
// QDA (its reg_param) and that QDA shrunk toward the prior. Scored by the cross-validated
// log-loss through the runtime's own formulas; candidate_selection.h chooses.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "analysis/model/candidate_selection.h"
#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/softmax_regression.h"
#include "analysis/model/target_smoothers.h"
#include "runtime/model/predictors.h"

namespace holostep::model {
namespace {

using runtime::FootPredictor;
using runtime::StartingFootModel;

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

void set_bins(StartingFootModel& m, const std::array<QdaFit, kBinCount>& bins) {
  for (int b = 0; b < kBinCount; ++b) m.qda[b] = bins[b];
}

struct Candidate {
  std::string name;
  std::string family;
  FootPredictor kind = FootPredictor::kPrior;
  int smoother = -1;  // kGrid: index into the smoother specs
  double reg = 0.0;   // QDA
  double m = 0.0;     // kQdaShrunk
  TermSet terms{};    // kLogistic
  double penalty = 0.0;
  bool storable = true;
};

runtime::ModelTarget target_of(const EpisodeSample& e) { return {e.dx_bh, e.dy_bh, e.gamma_deg}; }

// P(the same-side rule is right) on `rows`, with half a pseudo-count each way (never 0 or 1).
double same_side_rate(const Samples& s, const std::vector<int>& rows) {
  double hits = 0.0;
  for (int i : rows) {
    const int rule = runtime::same_side_foot(target_of(*s[i])) == runtime::Foot::kLeft ? 0 : 1;
    hits += rule == s[i]->starting_foot ? 1.0 : 0.0;
  }
  return (hits + 0.5) / (static_cast<double>(rows.size()) + 1.0);
}

class FootCandidates {
 public:
  FootCandidates(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                 const QdaSettings& q_base, const std::vector<SmootherSpec>& specs,
                 const runtime::TargetGrid& frame, bool aggregate_only, NeighbourCache& near)
      : s_(s),
        terms_(terms),
        settings_(settings),
        q_base_(q_base),
        specs_(specs),
        frame_(frame),
        aggregate_only_(aggregate_only),
        near_(near) {
    for (const EpisodeSample* e : s) labels_.push_back(e->starting_foot);
  }

  // Fits on `train`; `key` keys the warm starts of the regressions (one per fold) and the
  // smoother grids (computed once per fold for every spec).
  StartingFootModel fit(const Candidate& c, const std::vector<int>& train, int key) {
    StartingFootModel m;
    m.predictor = c.kind;
    switch (c.kind) {
      case FootPredictor::kPrior:
        break;
      case FootPredictor::kSameSide:
        m.p_same = same_side_rate(s_, train);
        break;
      case FootPredictor::kGrid:
        m.grid = first_class(grids(train, key)[c.smoother]);
        break;
      case FootPredictor::kLogistic: {
        std::vector<int> y;
        y.reserve(train.size());
        for (int i : train) y.push_back(s_[i]->starting_foot);
        Eigen::MatrixXd* warm = key >= 0 ? &warm_[{c.terms.size(), key}] : nullptr;
        const SoftmaxFit f = fit_softmax(design(terms_, train, c.terms), y, 2, c.penalty, warm);
        for (std::size_t j = 0; j < c.terms.size(); ++j) {
          m.logit.coef[c.terms[j]] = f.coef(0, j) - f.coef(1, j);
        }
        break;
      }
      case FootPredictor::kQda:
      case FootPredictor::kQdaShrunk: {
        QdaSettings q = q_base_;
        q.reg_param = c.reg;
        set_bins(m, fit_bins(s_, train, q));
        m.reg_param = c.reg;
        m.prior_episodes = c.m;
        break;
      }
    }
    return m;
  }

 private:
  const std::vector<runtime::TargetGrid>& grids(const std::vector<int>& train, int key) {
    auto it = grids_.find(key);
    if (it == grids_.end()) {
      it = grids_
               .insert_or_assign(
                   key, smooth_grids(specs_, frame_, s_, labels_, 2, train, settings_,
                                     aggregate_only_, &near_.lists(key, specs_, frame_, s_, train)))
               .first;
    }
    return it->second;
  }

  const Samples& s_;
  const Eigen::MatrixXd& terms_;
  const FitSettings& settings_;
  const QdaSettings& q_base_;
  const std::vector<SmootherSpec>& specs_;
  const runtime::TargetGrid& frame_;
  bool aggregate_only_;
  NeighbourCache& near_;
  std::vector<int> labels_;
  std::map<std::pair<std::size_t, int>, Eigen::MatrixXd> warm_;
  std::map<int, std::vector<runtime::TargetGrid>> grids_;
};

// Per fold the summed log-loss and hits of `c` on the held-out episodes.
FoldScores score(FootCandidates& fits, const Candidate& c, const Samples& s,
                 const std::vector<FoldSplit>& splits, const FitSettings& settings) {
  FoldScores out(splits.size());
  for (std::size_t j = 0; j < splits.size(); ++j) {
    const StartingFootModel m = fits.fit(c, splits[j].train, static_cast<int>(j));
    for (int i : splits[j].test) {
      const double p = runtime::starting_foot_p_left(m, target_of(*s[i]));
      const bool left = s[i]->starting_foot == 0;
      out[j].loss += foot_log_loss(p, s[i]->starting_foot, settings.probability_floor);
      out[j].hits += ((p >= 0.5) == left) ? 1.0 : 0.0;
      ++out[j].n;
    }
  }
  return out;
}

}  // namespace

FootHead fit_foot_head(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                       bool aggregate_only, NeighbourCache& near) {
  QdaSettings q_base;
  q_base.min_class_count = aggregate_only ? std::max(2, settings.min_aggregate_count) : 2;
  const int n = static_cast<int>(s.size());
  const std::vector<FoldSplit> splits = selection_splits(n, settings);
  const std::vector<SmootherSpec> specs = smoother_specs(settings);
  const runtime::TargetGrid frame = grid_frame(s, settings);

  std::vector<Candidate> cands;
  cands.push_back({"same_side (baseline)", "baseline", FootPredictor::kSameSide});
  cands.push_back({"prior", "prior", FootPredictor::kPrior});
  std::vector<double> penalties = settings.logistic_penalties;
  std::sort(penalties.rbegin(), penalties.rend());  // the most penalised (simplest) first
  for (double l : penalties) {
    Candidate c{name_of("logistic odd-terms penalty", l), "logistic", FootPredictor::kLogistic};
    c.terms = odd_terms();
    c.penalty = l;
    cands.push_back(c);
  }
  for (std::size_t k = 0; k < specs.size(); ++k) {
    Candidate c{specs[k].name(), specs[k].family(), FootPredictor::kGrid};
    c.smoother = static_cast<int>(k);
    c.storable = smoother_storable(specs[k], settings, aggregate_only);
    cands.push_back(c);
  }
  for (double l : penalties) {
    Candidate c{name_of("logistic all-terms penalty", l), "logistic", FootPredictor::kLogistic};
    c.terms = all_terms();
    c.penalty = l;
    cands.push_back(c);
  }
  std::vector<double> regs = settings.qda_reg_params;
  std::sort(regs.rbegin(), regs.rend());
  for (double r : regs) {
    Candidate c{name_of("qda reg_param", r), "qda", FootPredictor::kQda};
    c.reg = r;
    cands.push_back(c);
  }

  FootCandidates fits(s, terms, settings, q_base, specs, frame, aggregate_only, near);
  std::vector<FoldScores> folds;
  std::vector<CandidateScore> scores;
  auto add_score = [&](const Candidate& c) {
    folds.push_back(score(fits, c, s, splits, settings));
    CandidateScore sc;
    sc.name = c.name;
    sc.family = c.family;
    sc.storable = c.storable;
    double loss = 0.0;
    int count = 0;
    for (const FoldScore& f : folds.back()) {
      loss += f.loss;
      count += f.n;
    }
    sc.loss = count > 0 ? loss / count : 0.0;
    scores.push_back(sc);
  };
  for (const Candidate& c : cands) add_score(c);
  // The plain QDA's reg_param: the best of the QDA candidates; then its shrunk versions.
  int best_qda = -1;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (cands[i].kind == FootPredictor::kQda &&
        (best_qda < 0 || scores[i].loss < scores[best_qda].loss)) {
      best_qda = static_cast<int>(i);
    }
  }
  const double reg = best_qda >= 0 ? cands[best_qda].reg : 0.0;
  std::vector<double> ms = settings.qda_prior_episodes;
  std::sort(ms.rbegin(), ms.rend());  // the most shrunk (simplest) first
  for (double m : ms) {
    Candidate c{name_of("qda_shrunk prior_episodes", m), "qda_shrunk", FootPredictor::kQdaShrunk};
    c.reg = reg;
    c.m = m;
    cands.push_back(c);
    add_score(c);
  }
  SelectionSettings sel;
  sel.admission_z = settings.admission_noise_z;
  sel.noise_z = settings.selection_noise_z;
  sel.test_train_ratio = selection_test_train_ratio(settings);
  const int best = choose_candidate(folds, scores, 0, sel);

  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  FootHead head;
  head.cv = scores;
  head.chosen = cands[best].name;
  head.predictor = fits.fit(cands[best], all, -1);
  if (cands[best].kind == FootPredictor::kLogistic) head.terms = cands[best].terms;
  if (cands[best].kind == FootPredictor::kGrid) head.smoother = cands[best].name;
  // The plain per-bin QDA (its best reg_param) is kept whatever the predictor, for the figures.
  QdaSettings q = q_base;
  q.reg_param = reg;
  const std::array<QdaFit, kBinCount> bins = fit_bins(s, all, q);
  set_bins(head.predictor, bins);
  head.predictor.reg_param = reg;
  for (int b = 0; b < kBinCount; ++b) head.qda_reason[b] = bins[b].reason;
  for (int c : settings.family_fits ? family_representatives(scores) : std::vector<int>{}) {
    head.families.push_back({scores[c].family, scores[c].name, fits.fit(cands[c], all, -1),
                             cands[c].kind == FootPredictor::kLogistic ? cands[c].terms : TermSet{},
                             cands[c].kind == FootPredictor::kGrid ? cands[c].name : ""});
  }
  return head;
}

Eigen::MatrixXd term_matrix(const Samples& s) {
  Eigen::MatrixXd m(s.size(), kTermCount);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const runtime::TermValues v = runtime::compute_terms(
        s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg * 3.14159265358979323846 / 180.0);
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
