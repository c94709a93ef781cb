// Predictions through the runtime (runtime/model): what `holostep predict` prints and what
// `holostep evaluate` scores, so both measure the code an engine runs.
#pragma once

#include <string>
#include <vector>

#include "analysis/model/evaluation.h"
#include "runtime/model/model_loader.h"

namespace holostep::cli {

model::Prediction runtime_prediction(const runtime::SteppingModel& m, int subject, double dx_bh,
                                     double dy_bh, double gamma_deg);

// evaluate()'s callback: loads the fold's model text with the runtime loader and predicts.
bool predict_through_runtime(const std::string& model_json,
                             const std::vector<const model::EpisodeSample*>& test,
                             std::vector<model::Prediction>& out, std::string& error);

}  // namespace holostep::cli
