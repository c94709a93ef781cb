// A fitted stepping model on the analysis side: what `holostep fit` computes from the episode
// samples and the writer (model_writer.h) turns into holostep.model/1. Field for field the
// content of docs/model-format.md; the runtime never sees these types, only the file.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "analysis/model/episode_sample.h"
#include "analysis/model/fit_settings.h"
#include "analysis/model/qda.h"
#include "analysis/model/section_fits.h"
#include "analysis/model/target_terms.h"
#include "runtime/model/gamma_bins.h"
#include "runtime/model/stepping_model.h"

namespace holostep::model {

inline constexpr int kBinCount = runtime::kGammaBinCount;
inline constexpr int kMaxCount = runtime::kMaxStepCount;
using CountProbabilities = std::array<double, kMaxCount + 1>;

// A mean with its 95 % interval.
struct Interval {
  double mean = 0.0;
  double low = 0.0;
  double high = 0.0;
};

// One candidate predictor's cross-validated scores (mean per episode over folds and repeats),
// and its paired difference from the head's baseline over the same folds (this minus baseline).
struct CandidateScore {
  std::string name;
  std::string family;       // "baseline", "prior", "knn", "kernel", "logistic", "qda", ...
  double loss = 0.0;        // the head's selection loss (log-loss or ranked probability score)
  double accuracy = 0.0;    // hit rate of the point prediction
  double mae = 0.0;         // step count only
  bool storable = true;     // false: the model may not hold it (aggregate-only data)
  bool admissible = false;  // beats the baseline by more than the noise (candidate_selection.h)
  Interval loss_vs_baseline, accuracy_vs_baseline, mae_vs_baseline;
};

// A family's best member (lowest cross-validated loss among its storable candidates) fitted on
// every episode: what `holostep evaluate` scores beside the chosen predictor.
template <class Predictor>
struct FamilyFit {
  std::string family;
  std::string member;
  Predictor predictor;
  TermSet terms;         // a regression's terms (as the head's `terms`)
  std::string smoother;  // a grid's smoother (as the head's `smoother`)
};

// Each head holds the runtime's own predictor (runtime/model/stepping_model.h), which is what the
// fit's cross-validation scores (runtime/model/predictors.h) and what the writer writes.
struct FootHead {
  runtime::StartingFootModel predictor;  // the chosen predictor and, always, the plain QDA
  TermSet terms;                         // kLogistic: the terms of predictor.logit, file order
  std::array<std::string, kBinCount> qda_reason{};  // why a plain QDA bin is not fitted
  std::string smoother;                             // kGrid: what the grid smooths
  std::vector<CandidateScore> cv;
  std::string chosen;
  std::vector<FamilyFit<runtime::StartingFootModel>> families;
};

struct CountHead {
  runtime::StepCountModel predictor;
  TermSet terms;  // kMultinomial
  std::string smoother;
  std::vector<CandidateScore> cv;
  std::string chosen;
  std::vector<FamilyFit<runtime::StepCountModel>> families;
};

struct StrategyHead {
  runtime::StrategyModel predictor;  // counts (observed labels per bin) always
  TermSet terms;                     // kSoftmax
  std::string smoother;
  std::vector<CandidateScore> cv;
  std::string chosen;
  std::vector<FamilyFit<runtime::StrategyModel>> families;
};

struct FeatureHead {
  bool fitted = false;
  TermSet terms;
  std::vector<double> coef;
  std::array<double, kBinCount> sd_by_bin{};
  double penalty = 0.0;
  double cv_rmse = 0.0;
};

struct QuantileSummary {
  int count = 0;  // 0: no data (the prior)
  std::array<double, 9> q{};
};

struct StatisticsFit {
  QuantileSummary swing_s, double_support_s, first_lift_s, settle_s, rest_foot_gap_bh;
  std::array<int, kMoveKindCount> kind_count{};
  std::array<QuantileSummary, kMoveKindCount> length_bh{}, width_bh{}, heading_change_deg{};
};

struct CoverageFit {
  std::vector<double> ring_outer_bh;
  int sectors = 8;
  int neighbourhood = 1;
  int min_count = 1;
  std::vector<int> counts;  // [bin][ring][sector], row-major
  int& at(int bin, int ring, int sector) {
    return counts[(bin * ring_outer_bh.size() + ring) * sectors + sector];
  }
  int at(int bin, int ring, int sector) const {
    return counts[(bin * ring_outer_bh.size() + ring) * sectors + sector];
  }
};

struct SubModelFit {
  std::string id;  // "" for the population
  int episodes = 0;
  bool has_heads = true;  // false: a subject that answers with the population's heads
  CoverageFit coverage;
  FootHead foot;
  CountHead count;
  StrategyHead strategy;
  std::array<FeatureHead, kFeatureCount> features{};
  StatisticsFit statistics;
  LimitsFit limits;        // section_fits.h
  PlacementFit placement;  // (fitted false: the section is left out)
  TimingFit timing;
};

struct ModelFit {
  SubModelFit population;
  std::vector<SubModelFit> subjects;
  std::vector<const EpisodeSample*> exemplars;  // into `samples`
  std::vector<EpisodeSample> samples;           // the fitted episodes, sorted
  bool aggregate_only_data = false;             // some episode gave no per-episode values
  FitSettings settings;
};

// The fit of every head of a sub-model from `samples` (each head chosen by cross-validation).
SubModelFit fit_sub_model(const std::vector<const EpisodeSample*>& samples,
                          const FitSettings& settings, bool aggregate_only);

// Sorts the samples (by take, then content: the result does not depend on input order), drops
// exact duplicates (counted in `duplicates`), fits the population and each subject.
ModelFit fit_model(std::vector<EpisodeSample> samples, const FitSettings& settings,
                   int& duplicates);

// Predictions of the heads, by the runtime's own formulas (runtime/model/predictors.h); no
// coverage or prior fallback here.
double head_p_left(const FootHead& h, double dx, double dy, double gamma_deg);
CountProbabilities head_count(const CountHead& h, double dx, double dy, double gamma_deg);
std::array<double, 3> head_strategy(const StrategyHead& h, double dx, double dy, double gamma_deg);

// The runtime's definitions under the fit's names.
inline int gamma_bin_of(double gamma_deg) { return runtime::gamma_bin(gamma_deg); }
int most_likely_count(const CountProbabilities& p);

}  // namespace holostep::model
