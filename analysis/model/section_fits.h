// The fitted sections of a sub-model beside its heads: the support limits (limits_fit.cpp), the
// aggregate placement (placement_fit.cpp) and the step timing (timing_fit.cpp), as the writer
// turns them into holostep.model/1's `limits`, `placement` and `timing` (docs/model-format.md).
// None holds a per-episode value: extremes, coefficients and quantile summaries only.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/model/episode_sample.h"
#include "analysis/model/fit_settings.h"

namespace holostep::model {

struct LimitsFit {
  bool fitted = false;
  int support_poses = 0;
  int moves = 0;
  double margin_bh = 0.0;
  double margin_deg = 0.0;
  double foot_length_bh = 0.0;
  double foot_width_bh = 0.0;
  // The extremes, widened by the margins.
  double max_step_bh = 0.0;
  double max_step_length_bh = 0.0;
  double max_back_step_length_bh = 0.0;
  double max_step_width_bh = 0.0;
  double max_step_turn_deg = 0.0;
  double min_feet_gap_bh = 0.0;
  double max_feet_distance_bh = 0.0;
  double max_feet_yaw_deg = 0.0;
  double max_feet_toe_in_deg = 0.0;
  double max_feet_crossing_bh = 0.0;
  // Timing: the shortest swing, widened by margin_s, and the shortest double support (never
  // below 0: the feet move in turn).
  double margin_s = 0.0;
  double min_swing_s = 0.0;
  double min_double_support_s = 0.0;
};

// One intermediate move of plans with `count` moves (left-footed, the canonical frame).
struct MovePlacementFit {
  int count = 0;
  int move = 0;
  int episodes = 0;
  double progress = 0.5;
  double penalty = 0.0;                       // 0: the mean residual alone (no slope)
  std::array<std::vector<double>, 3> coef{};  // per output (x_bh, y_bh, heading_deg), per term
  std::array<double, 6> spread{};             // Cholesky factor of the residual covariance
  double cv_loss_bh = 0.0;                    // the chosen candidate's loss per footprint
  double cv_nominal_loss_bh = 0.0;            // the nominal frame's own (no residual)
};

struct PlacementFit {
  bool fitted = false;
  double wide_turn_deg = 160.0;
  int episodes = 0;          // episodes with an intermediate move that were fitted
  int turned_other_way = 0;  // left out: the person turned the other way round than the frame
  int not_alternating = 0;   // left out: a foot moved twice in a row
  std::vector<MovePlacementFit> moves;
  // The final footprints against the start relation carried to the goal (placement_model.h).
  int final_episodes = 0;
  std::array<double, 6> final_mean{};
  std::array<double, 21> final_spread{};
};

struct DurationFit {
  bool fitted = false;
  int episodes = 0;
  int samples = 0;
  double penalty = 0.0;
  std::vector<double> coef;
  double cv_rmse_s = 0.0;
  double sd_s = 0.0;  // of the durations themselves (what a constant would leave)
  std::array<double, 9> episode_residual_q{};
  int episode_residual_count = 0;
  // By place in the plan: first, between, last (runtime/model/timing_model.h place_in_plan).
  std::array<std::array<double, 9>, 3> move_residual_q{};
  std::array<int, 3> move_residual_count{};
  double tempo_correlation = 0.0;  // double support: with the swings' episode part
  // Each episode's mean residual (NaN without moves): for the correlation, never written.
  std::vector<double> episode_mean;
};

struct TimingFit {
  DurationFit swing_s;
  DurationFit double_support_s;
};

using SamplePointers = std::vector<const EpisodeSample*>;

LimitsFit fit_limits(const SamplePointers& s, const FitSettings& settings, bool aggregate_only);
PlacementFit fit_placement(const SamplePointers& s, const FitSettings& settings,
                           bool aggregate_only);
TimingFit fit_timing(const SamplePointers& s, const FitSettings& settings, bool aggregate_only);

}  // namespace holostep::model
