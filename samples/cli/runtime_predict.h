// Predictions through the runtime (runtime/model): what `holostep predict` prints, the code an
// engine runs (`holostep evaluate` scores through the same queries, analysis/model/evaluation.h).
#pragma once

#include <array>

#include "analysis/model/model_fit.h"
#include "runtime/model/model_loader.h"

namespace holostep::cli {

struct Prediction {
  double p_left = 0.5;
  model::CountProbabilities p_count{};
  std::array<double, 3> p_strategy{};
};

Prediction runtime_prediction(const runtime::SteppingModel& m, int subject, double dx_bh,
                              double dy_bh, double gamma_deg);

}  // namespace holostep::cli
