// Every tunable of `holostep fit`, named once with its unit; provenance.settings of the model
// records them.
#pragma once

#include <cstdint>
#include <vector>

namespace holostep::model {

struct FitSettings {
  // > 0: episodes with a farther target are out of range; 0: every episode is fitted and the
  // coverage reaches as far as the fitted targets do (the range the data covers).
  double max_reach_bh = 0.0;
  double pivot_max_bh = 0.07;     // moves shorter than this are pivots (the seed's micro-step)
  double turn_in_place_bh = 0.1;  // the strategy label's own turn-in-place translation
  // Model selection: repeated K-fold cross-validation inside the fitted episodes, folds drawn
  // from the episodes sorted by take name with this seed (so the same takes give the same model).
  int cv_folds = 10;
  int cv_repeats = 3;
  std::uint64_t cv_seed = 12;
  // Above this many episodes the candidates are compared on a deterministic subset of this size
  // (every ⌈n/size⌉-th episode in take order) and the chosen one is fitted on all.
  int selection_max_episodes = 1500;
  // Candidate grids.
  std::vector<double> qda_reg_params = {0.0, 0.0003, 0.001, 0.003, 0.01, 0.03};
  std::vector<double> qda_prior_episodes = {1.0, 2.0, 5.0, 10.0, 20.0};
  std::vector<double> logistic_penalties = {0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0};
  // Smoothers (target_smoothers.h): k nearest targets, kernel bandwidths, gamma scales, and the
  // grid they are stored on.
  std::vector<int> smoother_ks = {10, 5};
  std::vector<double> smoother_bandwidths_bh = {0.15, 0.1};
  std::vector<double> smoother_gamma_scales_bh = {0.5, 0.2};
  double smoother_pseudo_count = 1.0;  // toward the training shares, per node
  double grid_step_bh = 0.1;
  double grid_unit = 0.001;  // node values are stored as integers of this
  // The choice (candidate_selection.h): admissible are the candidates whose hit rate beats the
  // baseline's by more than admission_noise_z corrected standard errors; of those, the first
  // (simplest first) whose loss is within selection_noise_z standard errors of the best one's.
  double admission_noise_z = 1.645;
  // Also fit each candidate family's best member on every episode (what `holostep evaluate`
  // scores beside the choice); a plain fit does not need them.
  bool family_fits = false;
  double selection_noise_z = 1.0;
  std::vector<double> feature_penalties = {0.1, 1.0, 10.0, 100.0};
  double strategy_pseudo_count = 0.5;  // per class and bin, for the per-bin strategy frequencies
  double probability_floor = 1e-6;     // log-losses clip probabilities to [floor, 1 - floor]
  // Sub-models and aggregate-only data.
  int min_subject_episodes = 30;  // fewer: the subject answers with the population's heads
  // In a model that holds aggregate-only data, no statistic (class mean and covariance,
  // quantiles, residual spread) of fewer episodes or steps than this is stored.
  int min_aggregate_count = 5;
  // Coverage grid: rings 0.05 bh (in place), then every 0.1 bh up to the farthest fitted target
  // (rounded up to 0.05 bh; at most max_reach_bh when it is set).
  int coverage_sectors = 8;
  int coverage_neighbourhood = 1;
  int coverage_min_count = 1;
  double exemplar_gamma_scale_bh = 0.2;

  // Support limits (limits_fit.cpp): the extremes of the captured support poses, each widened by
  // this much so that the captured poses themselves pass the planner's check (it keeps 1e-4 m
  // and 1e-4 rad inside every limit). The gap is measured between capsules of Drillis &
  // Contini's foot size, as the planner's HumanLimits.
  double limit_margin_bh = 0.0005;
  double limit_margin_deg = 0.05;
  double limit_margin_s = 0.005;
  double foot_length_bh = 0.152;
  double foot_width_bh = 0.055;
  // Placement (placement_fit.cpp): per step count and intermediate move, with at least this many
  // episodes of that count; the progress w of the frame the footprint is expressed in and the
  // ridge penalty chosen by cross-validation among these; a left-footed plan's turn goes round
  // the left way beyond -wide_turn_deg (the planner's wide_turn_deg).
  int min_placement_episodes = 15;
  std::vector<double> placement_progress = {0.25, 0.375, 0.5, 0.625, 0.75};
  std::vector<double> placement_penalties = {1.0, 3.0, 10.0, 30.0, 100.0};
  double placement_wide_turn_deg = 160.0;
  // The placement's selection loss per footprint: distance plus this much per radian of heading
  // error (the stance criterion's rotation weight, as the planner's turn_travel_bh_per_rad).
  double placement_turn_bh_per_rad = 0.11;
  // Timing (timing_fit.cpp): ridge penalties of the swing and double-support regressions.
  std::vector<double> timing_penalties = {0.01, 0.1, 1.0, 10.0};
};

}  // namespace holostep::model
