// The step-count head. Candidates, simplest first: the per-bin median count (the baseline: all of
// a bin's probability on the training folds' lower median count of that gamma bin), the prior,
// the per-bin frequencies, penalised multinomial regressions on the even terms, and the smoothers
// (k nearest targets, kernel-weighted means) on a grid. Scored by the cross-validated ranked
// probability score through the runtime's own formulas; candidate_selection.h chooses (no worse
// than the baseline in exact rate and absolute error).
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

using runtime::CountPredictor;
using runtime::StepCountModel;

struct Candidate {
  std::string name;
  std::string family;
  CountPredictor kind = CountPredictor::kPrior;
  bool median = false;  // kPerBin: the lower median as a sure count (the baseline)
  int smoother = -1;    // kGrid
  TermSet terms{};      // kMultinomial
  double penalty = 0.0;
  bool storable = true;
};

int lower_median(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];
}

class CountCandidates {
 public:
  CountCandidates(const Samples& s, const Eigen::MatrixXd& terms, const FitSettings& settings,
                  const std::vector<SmootherSpec>& specs, const runtime::TargetGrid& frame,
                  bool aggregate_only, NeighbourCache& near)
      : s_(s),
        terms_(terms),
        settings_(settings),
        specs_(specs),
        frame_(frame),
        aggregate_only_(aggregate_only),
        near_(near) {}

  StepCountModel fit(const Candidate& c, const std::vector<int>& train, int key) {
    StepCountModel h;
    h.predictor = c.kind;
    // The counts the training episodes took, increasing: the regression's and the grid's classes.
    std::map<int, int> index;
    for (int i : train) index[s_[i]->step_count] = 0;
    h.class_count = 0;
    for (auto& [count, idx] : index) {
      idx = h.class_count;
      h.classes[h.class_count++] = count;
    }
    if (c.kind == CountPredictor::kPerBin) {
      std::array<std::vector<int>, kBinCount> by_bin;
      std::vector<int> overall;
      for (int i : train) {
        by_bin[gamma_bin_of(s_[i]->gamma_deg)].push_back(s_[i]->step_count);
        overall.push_back(s_[i]->step_count);
      }
      for (int b = 0; b < kBinCount; ++b) {
        const std::vector<int>& use = by_bin[b].empty() ? overall : by_bin[b];
        h.per_bin[b].fill(0.0);
        if (c.median) {
          h.per_bin[b][lower_median(use)] = 1.0;
          continue;
        }
        for (int v : use) h.per_bin[b][v] += 1.0;
        for (double& p : h.per_bin[b]) p /= static_cast<double>(use.size());
      }
    } else if (c.kind == CountPredictor::kMultinomial && h.class_count < 2) {
      // One count only: a softmax over one class is that count (all scores 0).
    } else if (c.kind == CountPredictor::kMultinomial) {
      std::vector<int> y;
      y.reserve(train.size());
      for (int i : train) y.push_back(index[s_[i]->step_count]);
      Eigen::MatrixXd* warm = key >= 0 ? &warm_[{c.terms.size(), key}] : nullptr;
      const SoftmaxFit f =
          fit_softmax(design(terms_, train, c.terms), y, h.class_count, c.penalty, warm);
      const TermSet& t = c.terms;
      for (int k = 0; k < h.class_count; ++k) {
        for (std::size_t j = 0; j < t.size(); ++j) h.class_score[k].coef[t[j]] = f.coef(k, j);
      }
    } else if (c.kind == CountPredictor::kGrid) {
      std::vector<int> labels(s_.size(), 0);
      for (int i : train) labels[i] = index[s_[i]->step_count];
      // The grids depend on the class list, which is the same for every smoother of a fold.
      auto it = grids_.find(key);
      if (it == grids_.end()) {
        it = grids_
                 .insert_or_assign(key, smooth_grids(specs_, frame_, s_, labels, h.class_count,
                                                     train, settings_, aggregate_only_,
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
  std::map<std::pair<std::size_t, int>, Eigen::MatrixXd> warm_;
  std::map<int, std::vector<runtime::TargetGrid>> grids_;
};

FoldScores score(CountCandidates& fits, const Candidate& c, const Samples& s,
                 const std::vector<FoldSplit>& splits) {
  FoldScores out(splits.size());
  std::array<double, kMaxCount + 1> p{};
  for (std::size_t j = 0; j < splits.size(); ++j) {
    const StepCountModel m = fits.fit(c, splits[j].train, static_cast<int>(j));
    for (int i : splits[j].test) {
      runtime::step_count_probabilities(m, {s[i]->dx_bh, s[i]->dy_bh, s[i]->gamma_deg}, p);
      const int y = s[i]->step_count;
      const int mode = runtime::most_likely_step_count(p);
      out[j].loss += ranked_probability_score(p, y);
      out[j].hits += mode == y ? 1.0 : 0.0;
      out[j].abs_error += std::abs(mode - y);
      ++out[j].n;
    }
  }
  return out;
}

std::string name_of(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

}  // namespace

CountHead fit_count_head(const Samples& s, const Eigen::MatrixXd& terms,
                         const FitSettings& settings, bool aggregate_only, NeighbourCache& near) {
  const int n = static_cast<int>(s.size());
  const std::vector<FoldSplit> splits = selection_splits(n, settings);
  const std::vector<SmootherSpec> specs = smoother_specs(settings);
  const runtime::TargetGrid frame = grid_frame(s, settings);
  std::vector<Candidate> cands;
  {
    Candidate median{"per_bin_median (baseline)", "baseline", CountPredictor::kPerBin};
    median.median = true;
    cands.push_back(median);
  }
  cands.push_back({"prior", "prior", CountPredictor::kPrior});
  cands.push_back({"per_bin", "per_bin", CountPredictor::kPerBin});
  std::vector<double> penalties = settings.logistic_penalties;
  std::sort(penalties.rbegin(), penalties.rend());
  for (double l : penalties) {
    Candidate c{name_of("multinomial even-terms penalty %g", l), "multinomial",
                CountPredictor::kMultinomial};
    c.terms = even_terms();
    c.penalty = l;
    cands.push_back(c);
  }
  for (std::size_t k = 0; k < specs.size(); ++k) {
    Candidate c{specs[k].name(), specs[k].family(), CountPredictor::kGrid};
    c.smoother = static_cast<int>(k);
    c.storable = smoother_storable(specs[k], settings, aggregate_only);
    cands.push_back(c);
  }
  CountCandidates fits(s, terms, settings, specs, frame, aggregate_only, near);
  std::vector<FoldScores> folds;
  std::vector<CandidateScore> scores;
  for (const Candidate& c : cands) {
    folds.push_back(score(fits, c, s, splits));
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
  sel.has_mae = true;
  const int best = choose_candidate(folds, scores, 0, sel);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  CountHead head;
  head.predictor = fits.fit(cands[best], all, -1);
  if (cands[best].kind == CountPredictor::kMultinomial) head.terms = cands[best].terms;
  if (cands[best].kind == CountPredictor::kGrid) head.smoother = cands[best].name;
  head.cv = std::move(scores);
  head.chosen = cands[best].name;
  for (int c : settings.family_fits ? family_representatives(head.cv) : std::vector<int>{}) {
    head.families.push_back(
        {head.cv[c].family, head.cv[c].name, fits.fit(cands[c], all, -1),
         cands[c].kind == CountPredictor::kMultinomial ? cands[c].terms : TermSet{},
         cands[c].kind == CountPredictor::kGrid ? cands[c].name : ""});
  }
  return head;
}

}  // namespace holostep::model
