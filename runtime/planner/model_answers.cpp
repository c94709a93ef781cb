#include "runtime/planner/model_answers.h"

#include "runtime/model/stepping_model.h"

namespace holostep::runtime::detail {

void ask_model(const SteppingModel& model, int subject, const ModelTarget& target,
               ModelAnswers& a) {
  const int s = subject < 0 ? kPopulation : subject;
  a.p_left = predict_p_left(model, s, target);
  predict_step_count(model, s, target, a.p_count);
  a.p_strategy = predict_strategy(model, s, target);
  a.covered = covers(model, s, target);
  a.stats = &step_statistics(model, s);
  a.exemplars = exemplars(model);
  a.exemplar_keys = model.exemplar_keys();
  a.placement = &placement_model(model, s);
  a.timing = &timing_model(model, s);
}

}  // namespace holostep::runtime::detail
