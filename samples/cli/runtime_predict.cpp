#include "samples/cli/runtime_predict.h"

namespace holostep::cli {

Prediction runtime_prediction(const runtime::SteppingModel& m, int subject, double dx_bh,
                              double dy_bh, double gamma_deg) {
  const runtime::ModelTarget t{dx_bh, dy_bh, gamma_deg};
  Prediction p;
  p.p_left = runtime::predict_p_left(m, subject, t);
  runtime::predict_step_count(m, subject, t, p.p_count);
  p.p_strategy = runtime::predict_strategy(m, subject, t);
  return p;
}

}  // namespace holostep::cli
