// How long people's steps take, as functions of the step (holostep.model/1 `timing`,
// docs/model-format.md): each swing (lift-off to touch-down) and each double support (a landing to
// the other foot's lift-off) as a linear form over the move's displacement and turn, and the
// spread of the captured durations about it split into a per-episode part (one person's tempo in
// one trial) and a per-move part. Fitted by analysis/model/timing_fit.cpp; the planner's step
// timing (runtime/planner/step_timing.cpp) evaluates it.
#pragma once

#include <array>

#include "runtime/model/model_queries.h"

namespace holostep::runtime {

class SteppingModel;

// The terms of one move: its reference point's displacement d in body heights and its heading
// change |t| in radians, as the model measures moves (support_pose.h measure_move).
inline constexpr int kMoveTermCount = 6;  // 1, d, |t|, d |t|, d^2, t^2
std::array<double, kMoveTermCount> move_terms(double displacement_bh, double turn_rad);

struct DurationModel {
  bool fitted = false;  // false: the planner's step statistics or priors
  // swing: over the move's terms; double support: over the coming move's terms, then the
  // previous move's (without its intercept): kMoveTermCount + kMoveTermCount - 1 coefficients.
  std::array<double, 2 * kMoveTermCount - 1> coef{};
  Quantiles episode_residual;  // the mean residual of each fitted episode
  Quantiles move_residual;     // each move's residual less its episode's mean
};

struct TimingModel {
  DurationModel swing_s;
  DurationModel double_support_s;
};

// The timing of a sub-model (subject index or kPopulation; a subject without its own answers with
// the population's).
const TimingModel& timing_model(const SteppingModel& model, int subject);

// The mean duration (seconds) of a swing with the move's terms, and of the double support before
// a move with the coming and the previous move's terms.
double mean_swing_s(const DurationModel& m, const std::array<double, kMoveTermCount>& move);
double mean_double_support_s(const DurationModel& m, const std::array<double, kMoveTermCount>& next,
                             const std::array<double, kMoveTermCount>& previous);

}  // namespace holostep::runtime
