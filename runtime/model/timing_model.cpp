#include "runtime/model/timing_model.h"

#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

std::array<double, kMoveTermCount> move_terms(double displacement_bh, double turn_rad) {
  const double d = displacement_bh;
  const double t = turn_rad < 0.0 ? -turn_rad : turn_rad;
  return {1.0, d, t, d * t, d * d, t * t};
}

const TimingModel& timing_model(const SteppingModel& model, int subject) {
  return model.sub_model(subject).timing;
}

double mean_swing_s(const DurationModel& m, const std::array<double, kMoveTermCount>& move) {
  double s = 0.0;
  for (int i = 0; i < kMoveTermCount; ++i) s += m.coef[i] * move[i];
  return s;
}

double mean_double_support_s(const DurationModel& m, const std::array<double, kMoveTermCount>& next,
                             const std::array<double, kMoveTermCount>& previous) {
  double s = 0.0;
  for (int i = 0; i < kMoveTermCount; ++i) s += m.coef[i] * next[i];
  for (int i = 1; i < kMoveTermCount; ++i) s += m.coef[kMoveTermCount + i - 1] * previous[i];
  return s;
}

}  // namespace holostep::runtime
