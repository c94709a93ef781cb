#include "runtime/model/support_limits.h"

#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

const SupportLimits& support_limits(const SteppingModel& model, int subject) {
  return model.sub_model(subject).limits;
}

}  // namespace holostep::runtime
