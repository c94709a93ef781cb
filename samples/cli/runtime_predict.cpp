#include "samples/cli/runtime_predict.h"

namespace holostep::cli {

model::Prediction runtime_prediction(const runtime::SteppingModel& m, int subject, double dx_bh,
                                     double dy_bh, double gamma_deg) {
  const runtime::ModelTarget t{dx_bh, dy_bh, gamma_deg};
  model::Prediction p;
  p.p_left = runtime::predict_p_left(m, subject, t);
  std::array<double, runtime::kMaxStepCount + 1> counts{};
  runtime::predict_step_count(m, subject, t, counts);
  for (int c = 0; c <= runtime::kMaxStepCount && c <= model::kMaxCount; ++c)
    p.p_count[c] = counts[c];
  const auto s = runtime::predict_strategy(m, subject, t);
  for (int i = 0; i < 3; ++i) p.p_strategy[i] = s[i];
  return p;
}

bool predict_through_runtime(const std::string& model_json,
                             const std::vector<const model::EpisodeSample*>& test,
                             std::vector<model::Prediction>& out, std::string& error) {
  auto loaded = runtime::load_model_buffer(model_json, "<fold model>");
  if (!loaded.ok()) {
    error = loaded.error().message();
    return false;
  }
  out.clear();
  for (const model::EpisodeSample* e : test) {
    out.push_back(runtime_prediction(*loaded.value(), runtime::kPopulation, e->dx_bh, e->dy_bh,
                                     e->gamma_deg));
  }
  return true;
}

}  // namespace holostep::cli
