// The heads' predictions: the runtime's own formulas (runtime/model/predictors.h) on the
// runtime predictor each head holds, so the fit, its tests and an engine compute alike.
#include "runtime/model/predictors.h"

#include <span>

#include "analysis/model/model_fit.h"

namespace holostep::model {

int most_likely_count(const CountProbabilities& p) {
  return runtime::most_likely_step_count(std::span<const double, kMaxCount + 1>(p));
}

double head_p_left(const FootHead& h, double dx, double dy, double gamma_deg) {
  return runtime::starting_foot_p_left(h.predictor, {dx, dy, gamma_deg});
}

CountProbabilities head_count(const CountHead& h, double dx, double dy, double gamma_deg) {
  CountProbabilities p{};
  runtime::step_count_probabilities(h.predictor, {dx, dy, gamma_deg}, p);
  return p;
}

std::array<double, 3> head_strategy(const StrategyHead& h, double dx, double dy, double gamma_deg) {
  return runtime::strategy_probabilities(h.predictor, {dx, dy, gamma_deg});
}

}  // namespace holostep::model
