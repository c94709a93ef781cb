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

namespace holostep::model {

inline constexpr int kBinCount = 8;
inline constexpr int kMaxCount = 16;
using CountProbabilities = std::array<double, kMaxCount + 1>;
inline constexpr double kKnnPositionUnit_bh = 0.001;
inline constexpr double kKnnHeadingUnit_deg = 0.1;

// One candidate predictor's cross-validated scores (mean per episode over folds and repeats).
struct CandidateScore {
  std::string name;
  double loss = 0.0;      // the head's selection loss (log-loss or ranked probability score)
  double accuracy = 0.0;  // hit rate of the point prediction
  double mae = 0.0;       // step count only
  bool storable = true;   // false: the model may not hold it (kNN over aggregate-only episodes)
};

struct FootHead {
  enum class Kind { kPrior, kLogistic, kQda, kQdaShrunk } kind = Kind::kPrior;
  TermSet terms;
  std::vector<double> coef;  // kLogistic: logit P(left), per term
  double prior_episodes = 0.0;
  double qda_reg_param = 0.0;
  std::array<QdaFit, kBinCount> qda{};  // always: the plain per-bin QDA (figures)
  std::vector<CandidateScore> cv;
  std::string chosen;
};

struct CountHead {
  enum class Kind { kPrior, kPerBin, kKnn, kMultinomial } kind = Kind::kPrior;
  std::array<CountProbabilities, kBinCount> per_bin{};
  int knn_k = 0;
  double knn_gamma_scale_bh = 0.0;
  // dx, dy in kKnnPositionUnit_bh, gamma in kKnnHeadingUnit_deg (integers), count.
  std::vector<std::array<double, 4>> knn_points;
  std::vector<int> classes;
  TermSet terms;
  std::vector<std::vector<double>> coef;  // per class, per term
  std::vector<CandidateScore> cv;
  std::string chosen;
};

struct StrategyHead {
  enum class Kind { kPrior, kPerBin, kSoftmax } kind = Kind::kPrior;
  double turn_in_place_bh = 0.1;
  std::array<std::array<double, 3>, kBinCount> per_bin{};
  TermSet terms;
  std::array<std::vector<double>, 3> coef;
  std::array<std::array<int, 3>, kBinCount> counts{};
  std::vector<CandidateScore> cv;
  std::string chosen;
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

// Predictions of the analysis-side heads (cross-validation inside the fit, and tests that compare
// them with the runtime's); no coverage or prior fallback here.
double head_p_left(const FootHead& h, double dx, double dy, double gamma_deg);
CountProbabilities head_count(const CountHead& h, double dx, double dy, double gamma_deg);
std::array<double, 3> head_strategy(const StrategyHead& h, double dx, double dy, double gamma_deg);

// The documented priors (docs/model-format.md §Priors), as the runtime computes them.
double prior_logit_left(double dx, double gamma_deg);
CountProbabilities prior_count(double dx, double dy, double gamma_deg);

int gamma_bin_of(double gamma_deg);
int most_likely_count(const CountProbabilities& p);

}  // namespace holostep::model
