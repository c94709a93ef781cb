// How long people's steps take, as functions of the step (holostep.model/1 `timing`,
// docs/model-format.md): each swing (lift-off to touch-down) and each double support (a landing to
// the other foot's lift-off) as a linear form over the move's displacement and turn, and the
// spread of the captured durations about it split into a per-episode part (one person's tempo in
// one trial) and a per-move part. Fitted by analysis/model/timing_fit.cpp; the planner's step
// timing (runtime/planner/step_timing.cpp) evaluates it.
#pragma once

#include <algorithm>
#include <array>

#include "runtime/model/model_queries.h"

namespace holostep::runtime {

class SteppingModel;

// The terms of one move: its reference point's displacement d in body heights and its heading
// change |t| in radians, as the model measures moves (support_pose.h measure_move).
inline constexpr int kMoveTermCount = 6;  // 1, d, |t|, d |t|, d^2, t^2
std::array<double, kMoveTermCount> move_terms(double displacement_bh, double turn_rad);

// A swing: the move's terms, then 1 for the plan's first move, 1 for its last, and the first
// move's displacement and turn, the last move's (people's first and last moves take their turns
// and lengths at another rate than the others). A double support
// (before a move): the coming move's terms, the previous move's without their intercept, then 1
// when the previous move is the first, 1 when the coming one is the last (people pause longer
// before they close the stance).
inline constexpr int kSwingTermCount = kMoveTermCount + 6;
inline constexpr int kDoubleSupportTermCount = 2 * kMoveTermCount - 1 + 2;
inline constexpr int kPlacesInPlan = 3;  // first, between, last

struct DurationModel {
  bool fitted = false;  // false: the planner's step statistics or priors
  std::array<double, std::max(kSwingTermCount, kDoubleSupportTermCount)> coef{};
  Quantiles episode_residual;  // the mean residual of each fitted episode
  // Each move's residual less its episode's mean, by where the move stands (people's first and
  // last moves vary less than those between): a swing's of the first move, the last and the
  // others; a double support's after the first move, before the last (the only pause of a
  // two-move plan counts as before the last) and the others.
  std::array<Quantiles, kPlacesInPlan> move_residual{};
  // Double support: the correlation of an episode's part with the swings' (a trial with slow
  // swings has short pauses), with which a plan draws the two (Gaussian copula).
  double tempo_correlation = 0.0;
};

// Which move_residual a move's duration draws from.
int place_in_plan(bool first, bool last);

struct TimingModel {
  DurationModel swing_s;
  DurationModel double_support_s;
};

// The timing of a sub-model (subject index or kPopulation; a subject without its own answers with
// the population's).
const TimingModel& timing_model(const SteppingModel& model, int subject);

// The mean duration (seconds) of a swing with the move's terms, and of the double support before
// a move with the coming and the previous move's terms.
double mean_swing_s(const DurationModel& m, const std::array<double, kMoveTermCount>& move,
                    bool first, bool last);
double mean_double_support_s(const DurationModel& m, const std::array<double, kMoveTermCount>& next,
                             const std::array<double, kMoveTermCount>& previous, bool after_first,
                             bool before_last);

}  // namespace holostep::runtime
