// The formulas of holostep.model/1's predictors (docs/model-format.md), defined once: the queries
// (model_queries.h) answer with them inside a sub-model's coverage, and the fit's
// cross-validation (analysis/model) scores its candidates with them, so what the fit chooses on
// is what an engine evaluates. No coverage test here (the queries answer the prior outside it);
// pure functions, no allocation.
#pragma once

#include <array>
#include <span>

#include "runtime/model/model_queries.h"
#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

// 1 / (1 + e^-z) without overflow for either sign: a logit to a probability.
double logistic(double z);

// The model's terms (model_terms.h) at a target given in degrees.
TermValues target_terms(const ModelTarget& t);

// The trivial rule of the seed: the foot on the target's side (dx > 0: right, dx < 0: left),
// for a target straight ahead or behind the foot on the turn's side (gamma >= 0: left).
Foot same_side_foot(const ModelTarget& t);

// scikit-learn's QDA decision values d_left, d_right of a fitted bin at (dx, dy).
std::array<double, 2> qda_decision(const QdaBin& bin, double dx_bh, double dy_bh);

// P(left) of the head's predictor (the prior for kPrior, and for a QDA bin that was not fitted).
double starting_foot_p_left(const StartingFootModel& m, const ModelTarget& t);
// P(count = c), c = 0 .. kMaxStepCount, of the head's predictor into p.
void step_count_probabilities(const StepCountModel& m, const ModelTarget& t,
                              std::span<double, kMaxStepCount + 1> p);
// P(strategy) of the head's predictor (indexed by Strategy).
StrategyDistribution strategy_probabilities(const StrategyModel& m, const ModelTarget& t);

// A kNN point with its cos and sin (the distance's terms) filled in.
KnnPoint knn_point(double dx_bh, double dy_bh, double gamma_rad, int count);
// Squared distance between a target (its gamma given as cos, sin) and a point: planar in body
// heights, plus the re-orientation as a point on a circle of radius gamma_scale_bh.
double target_distance2(const ModelTarget& t, double cos_g, double sin_g, const KnnPoint& p,
                        double gamma_scale_bh);

}  // namespace holostep::runtime
