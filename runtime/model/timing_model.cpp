#include "runtime/model/timing_model.h"

#include "runtime/model/stepping_model.h"

namespace holostep::runtime {

std::array<double, kMoveTermCount> move_terms(double displacement_bh, double turn_rad) {
  const double d = displacement_bh;
  const double t = turn_rad < 0.0 ? -turn_rad : turn_rad;
  return {1.0, d, t, d * t, d * d, t * t};
}

int place_in_plan(bool first, bool last) { return last ? 2 : first ? 0 : 1; }

const TimingModel& timing_model(const SteppingModel& model, int subject) {
  return model.sub_model(subject).timing;
}

double mean_swing_s(const DurationModel& m, const std::array<double, kMoveTermCount>& move,
                    bool first, bool last) {
  double s = 0.0;
  for (int i = 0; i < kMoveTermCount; ++i) s += m.coef[i] * move[i];
  constexpr int k = kMoveTermCount;
  if (first) s += m.coef[k] + m.coef[k + 2] * move[1] + m.coef[k + 3] * move[2];
  if (last) s += m.coef[k + 1] + m.coef[k + 4] * move[1] + m.coef[k + 5] * move[2];
  return s;
}

double mean_double_support_s(const DurationModel& m, const std::array<double, kMoveTermCount>& next,
                             const std::array<double, kMoveTermCount>& previous, bool after_first,
                             bool before_last) {
  double s = 0.0;
  for (int i = 0; i < kMoveTermCount; ++i) s += m.coef[i] * next[i];
  for (int i = 1; i < kMoveTermCount; ++i) s += m.coef[kMoveTermCount + i - 1] * previous[i];
  constexpr int k = 2 * kMoveTermCount - 1;
  return s + (after_first ? m.coef[k] : 0.0) + (before_last ? m.coef[k + 1] : 0.0);
}

}  // namespace holostep::runtime
