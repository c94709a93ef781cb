#include "analysis/stance/stance_automaton.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace holostep::stance {

AutomatonResult run_automaton_frames(std::span<const double> criterion, double threshold,
                                     std::size_t stance_confirm_frames,
                                     std::size_t swing_confirm_frames) {
  const std::size_t n = criterion.size();
  auto candidate = [&](std::size_t i) {
    if (std::isnan(criterion[i])) {
      return FootState::kUnknown;
    }
    return criterion[i] < threshold ? FootState::kStance : FootState::kSwing;
  };
  AutomatonResult out;
  out.states.assign(n, FootState::kUnknown);
  FootState state = FootState::kUnknown;
  // Walk the runs of equal candidates: a run that lasts its confirmation length switches the
  // state from its first frame; a shorter one takes the current state.
  for (std::size_t start = 0; start < n;) {
    const FootState label = candidate(start);
    std::size_t end = start + 1;
    while (end < n && candidate(end) == label) {
      ++end;
    }
    const std::size_t length = end - start;
    if (label == FootState::kUnknown) {
      state = FootState::kUnknown;
    } else if (label != state) {
      const std::size_t needed =
          label == FootState::kStance ? stance_confirm_frames : swing_confirm_frames;
      if (length >= std::max<std::size_t>(needed, 1)) {
        state = label;
      }
    }
    std::fill(out.states.begin() + static_cast<std::ptrdiff_t>(start),
              out.states.begin() + static_cast<std::ptrdiff_t>(end), state);
    start = end;
  }
  out.stances = runs_of(out.states, FootState::kStance);
  return out;
}

io::Result<AutomatonResult> run_automaton(std::span<const double> criterion, double rate_hz,
                                          const StanceSettings& settings) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    return io::ReadError{"", "automaton",
                         "sampling rate " + std::to_string(rate_hz) + " Hz must be positive"};
  }
  return run_automaton_frames(criterion, settings.threshold_per480,
                              duration_frames(settings.stance_confirm_s, rate_hz),
                              duration_frames(settings.swing_confirm_s, rate_hz));
}

std::vector<StanceInterval> runs_of(std::span<const FootState> states, FootState state) {
  std::vector<StanceInterval> runs;
  for (std::size_t i = 0; i < states.size();) {
    if (states[i] != state) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < states.size() && states[j + 1] == state) {
      ++j;
    }
    runs.push_back({i, j});
    i = j + 1;
  }
  return runs;
}

}  // namespace holostep::stance
