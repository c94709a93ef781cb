// Per-foot stance/swing automaton (Boulic et al., CASA 2016, Figure 3). Thresholding the
// criterion alone flickers: a planted foot rocks and a swinging foot slows near its apex. A state
// is therefore only taken when its candidate (C < threshold: stance, else swing) persists for
// its confirmation time (stance 50, swing 25 frames at 480 Hz); it then starts retroactively at
// the first frame of that run, and a shorter run is absorbed into the current state. Before the
// first confirmed run the state is Unknown. A NaN criterion (foot not tracked) is Unknown and
// resets the automaton, so no state is extended across missing data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

enum class FootState : std::uint8_t { kUnknown = 0, kStance = 1, kSwing = 2 };

// Frames [start_frame, end_frame], both inclusive.
struct StanceInterval {
  std::size_t start_frame = 0;
  std::size_t end_frame = 0;
  bool operator==(const StanceInterval&) const = default;
};

struct AutomatonResult {
  std::vector<FootState> states;        // one per frame
  std::vector<StanceInterval> stances;  // maximal runs of kStance, in order
};

// Confirmation lengths from the settings at rate_hz: round(stance_confirm_s·rate) etc.
io::Result<AutomatonResult> run_automaton(std::span<const double> criterion, double rate_hz,
                                          const StanceSettings& settings);

// The automaton with explicit threshold and confirmation lengths in frames (each >= 1).
AutomatonResult run_automaton_frames(std::span<const double> criterion, double threshold,
                                     std::size_t stance_confirm_frames,
                                     std::size_t swing_confirm_frames);

// Maximal runs of `state` in `states`.
std::vector<StanceInterval> runs_of(std::span<const FootState> states, FootState state);

}  // namespace holostep::stance
