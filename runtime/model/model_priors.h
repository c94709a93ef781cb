// The documented priors (docs/model-format.md §Priors): what the model answers where it has no
// data (a sub-model fitted on nothing, a head the file marks "prior", a target outside the
// coverage). They come from published facts (../shared/reference/stepping.md) and the seed's
// same-side rule, not from any capture.
#pragma once

#include "runtime/model/model_queries.h"
#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

// Starting foot: logit P(left) = -kPriorDxWeight * dx_bh + kPriorTurnWeight * sin(gamma): the
// foot on the target's side (the seed's same-side rule), and for a turn in place the foot on the
// turn's side (step turns, stepping.md item 7).
inline constexpr double kPriorDxWeightPerBh = 20.0;
inline constexpr double kPriorTurnWeight = 1.0;
double prior_logit_left(const ModelTarget& t);

// Step count: P(c) proportional to exp(-(c - mu)^2 / (2 sd^2)) for c in 1 .. kMaxStepCount with
// mu = kPriorCountBase + kPriorCountPerBh * distance + kPriorCountPerHalfTurn * |sin(gamma/2)|:
// two moves for a small adjustment, ~3.4 for a half turn in place (at most 4, item 4), one
// more per third of a body height (a move covers up to about that), never fewer for a larger
// turn (item 5).
inline constexpr double kPriorCountBase = 1.6;
inline constexpr double kPriorCountPerBh = 3.0;
inline constexpr double kPriorCountPerHalfTurn = 1.8;
inline constexpr double kPriorCountSd = 0.6;
void prior_step_count(const ModelTarget& t, std::span<double, kMaxStepCount + 1> p);

// Strategy: "other" below the turn-in-place translation, else these fixed shares.
inline constexpr StrategyDistribution kPriorStrategy = {0.15, 0.75, 0.10};
StrategyDistribution prior_strategy(const ModelTarget& t, double turn_in_place_bh);

// Strategy features: fixed means and spreads (the mean step rotation and the step length follow
// the target: |gamma| and the distance shared over the prior's modal count).
StrategyFeatures prior_strategy_features(const ModelTarget& t);

// Step timing and geometry (count 0 in every Quantiles): a 2 Hz small-step rhythm (item 17),
// a weight shift of at least 0.3 s before the first lift (item 12), back steps shorter than
// forward steps (item 15), feet about shoulder width apart (item 16).
StepStatistics prior_step_statistics();

}  // namespace holostep::runtime
