// The strategy head. Candidates, simplest first: the per-bin frequencies (the baseline: with a
// pseudo-count per class their most probable strategy is the bin's mode), the prior, penalised
// softmax regressions, and the smoothers (k nearest targets, kernel-weighted means) on a grid;
// by the cross-validated log-loss through the runtime's own formulas (candidate_selection.h).
// Every episode is fitted: the label's turn-in-place rule measures the translation over the
// movement, not between the rests' mean poses as the target does, so near 0.1 bh the two disagree
// (10 of the seed's 188 trials) and a hard rule on the target would be wrong there.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/model/candidate_selection.h"
#include "analysis/model/cv_folds.h"
#include "analysis/model/head_fits.h"
#include "analysis/model/softmax_regression.h"
#include "analysis/model/target_smoothers.h"
#include "runtime/model/predictors.h"

namespace holostep::model {
namespace {

using runtime::StrategyModel;
using runtime::StrategyPredictor;

// Score of a class that was never observed: it keeps a probability of about e^-20 relative to
// the others (an unobserved class cannot be fitted; a finite score keeps the file's maths finite).
constexpr double kUnseenClassScore = -20.0;

struct Candidate {
  std::string name;
  std::string family;
  StrategyPredictor kind = StrategyPredictor::kPrior;
  int smoother = -1;
  double penalty = 0.0;
  bool storable = true;
};

class StrategyCandidates {
 public:
  StrategyCandidates(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                     const std::vector<SmootherSpec>& specs, const runtime::TargetGrid& frame,
                     bool aggregate_only, NeighbourCache& near)
      : s_(s),
        terms_(terms),
        settings_(settings),
        specs_(specs),
        frame_(frame),
        aggregate_only_(aggregate_only),
        near_(near) {
    for (const EpisodeSample* e : s) labels_.push_back(e->strategy);
  }

  StrategyModel fit(const Candidate& c, const std::vector<int>& train, int key) {
    StrategyModel h;
    h.predictor = c.kind;
    h.turn_in_place_bh = settings_.turn_in_place_bh;
    for (int i : train) ++h.counts[gamma_bin_of(s_[i]->gamma_deg)][s_[i]->strategy];
    if (c.kind == StrategyPredictor::kPerBin) {
      const double a = settings_.strategy_pseudo_count;
      for (int b = 0; b < kBinCount; ++b) {
        const double total = h.counts[b][0] + h.counts[b][1] + h.counts[b][2] + 3.0 * a;
        for (int k = 0; k < 3; ++k) h.per_bin[b][k] = (h.counts[b][k] + a) / total;
      }
    } else if (c.kind == StrategyPredictor::kSoftmax) {
      const TermSet t = strategy_terms();
      std::array<int, 3> index{-1, -1, -1};
      std::vector<int> present;
      for (int i : train) index[s_[i]->strategy] = 0;
      for (int k = 0; k < 3; ++k) {
        if (index[k] == 0) {
          index[k] = static_cast<int>(present.size());
          present.push_back(k);
        }
      }
      for (int k = 0; k < 3; ++k) {
        if (index[k] < 0) h.score[k].coef[t[0]] = kUnseenClassScore;
      }
      if (present.size() >= 2) {
        std::vector<int> y;
        y.reserve(train.size());
        for (int i : train) y.push_back(index[s_[i]->strategy]);
        Eigen::MatrixXd* warm = key >= 0 ? &warm_[key] : nullptr;
        const SoftmaxFit f = fit_softmax(design(terms_, train, t), y,
                                         static_cast<int>(present.size()), c.penalty, warm);
        for (std::size_t k = 0; k < present.size(); ++k) {
          for (std::size_t j = 0; j < t.size(); ++j) {
            h.score[present[k]].coef[t[j]] = f.coef(static_cast<Eigen::Index>(k), j);
          }
        }
      }
    } else if (c.kind == StrategyPredictor::kGrid) {
      auto it = grids_.find(key);
      if (it == grids_.end()) {
        it = grids_
                 .insert_or_assign(key, smooth_grids(specs_, frame_, s_, labels_, 3, train,
                                                     settings_, aggregate_only_,
                                                     &near_.lists(key, specs_, frame_, s_, train)))
                 .first;
      }
      h.grid = it->second[c.smoother];
    }
    return h;
  }

 private:
  const Samples& s_;
  const Eigen::MatrixXd& terms_;
  const FitSettings& settings_;
  const std::vector<SmootherSpec>& specs_;
  const runtime::TargetGrid& frame_;
  bool aggregate_only_;
  NeighbourCache& near_;
  std::vector<int> labels_;
  std::map<int, Eigen::MatrixXd> warm_;
  std::map<int, std::vector<runtime::TargetGrid>> grids_;
};

FoldScores score(StrategyCandidates& fits, const Candidate& c, const Samples& s,
                 const std::vector<FoldSplit>& splits, const FitSettings& settings) {
  FoldScores out(splits.size());
  for (std::size_t j = 0; j < splits.size(); ++j) {
    const StrategyModel m = fits.fit(c, splits[j].train, static_cast<int>(j));
    for (int i : splits[j].test) {
      const auto p =
          runtime::strategy_probabilities(m, {s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg});
      const int y = s[i]->strategy;
      out[j].loss += class_log_loss(p[y], settings.probability_floor);
      const int arg = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
      out[j].hits += arg == y ? 1.0 : 0.0;
      ++out[j].n;
    }
  }
  return out;
}

}  // namespace

StrategyHead fit_strategy_head(const Samples& s, const Eigen::MatrixXd& terms,
                               const FitSettings& settings, bool aggregate_only,
                               NeighbourCache& near) {
  const int n = static_cast<int>(s.size());
  const std::vector<FoldSplit> splits = selection_splits(n, settings);
  const std::vector<SmootherSpec> specs = smoother_specs(settings);
  const runtime::TargetGrid frame = grid_frame(s, settings);
  std::vector<Candidate> cands = {{"per_bin (baseline)", "baseline", StrategyPredictor::kPerBin},
                                  {"prior", "prior", StrategyPredictor::kPrior}};
  std::vector<double> penalties = settings.logistic_penalties;
  std::sort(penalties.rbegin(), penalties.rend());
  for (double l : penalties) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "softmax penalty %g", l);
    Candidate c{buf, "softmax", StrategyPredictor::kSoftmax};
    c.penalty = l;
    cands.push_back(c);
  }
  for (std::size_t k = 0; k < specs.size(); ++k) {
    Candidate c{specs[k].name(), specs[k].family(), StrategyPredictor::kGrid};
    c.smoother = static_cast<int>(k);
    c.storable = smoother_storable(specs[k], settings, aggregate_only);
    cands.push_back(c);
  }
  StrategyCandidates fits(s, terms, settings, specs, frame, aggregate_only, near);
  std::vector<FoldScores> folds;
  std::vector<CandidateScore> scores;
  for (const Candidate& c : cands) {
    folds.push_back(score(fits, c, s, splits, settings));
    CandidateScore sc;
    sc.name = c.name;
    sc.family = c.family;
    sc.storable = c.storable;
    scores.push_back(sc);
  }
  SelectionSettings sel;
  sel.admission_z = settings.admission_noise_z;
  sel.noise_z = settings.selection_noise_z;
  sel.test_train_ratio = selection_test_train_ratio(settings);
  const int best = choose_candidate(folds, scores, 0, sel);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  StrategyHead head;
  head.predictor = fits.fit(cands[best], all, -1);
  if (cands[best].kind == StrategyPredictor::kSoftmax) head.terms = strategy_terms();
  if (cands[best].kind == StrategyPredictor::kGrid) head.smoother = cands[best].name;
  head.cv = std::move(scores);
  head.chosen = cands[best].name;
  for (int c : settings.family_fits ? family_representatives(head.cv) : std::vector<int>{}) {
    head.families.push_back(
        {head.cv[c].family, head.cv[c].name, fits.fit(cands[c], all, -1),
         cands[c].kind == StrategyPredictor::kSoftmax ? strategy_terms() : TermSet{},
         cands[c].kind == StrategyPredictor::kGrid ? cands[c].name : ""});
  }
  return head;
}

}  // namespace holostep::model
