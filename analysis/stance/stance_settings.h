// Every tunable of the stance analysis, named once with its unit. The values are the seed's
// (Boulic et al., CASA 2016, at 480 Hz); durations are given in seconds, not frames, so the same
// settings apply to a capture at any rate, and each stage converts with duration_frames(). Keeping
// them in one plain struct lets the CLI and the tests change one knob without touching a stage.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace holostep::stance {

struct StanceSettings {
  // Low-pass filter of the foot trajectories: scipy butter(filter_order, cutoff_hz, fs=rate) run
  // forward and backward (filtfilt), so the magnitude response is squared and nothing is lagged.
  double cutoff_hz = 5.0;  // Hz
  int filter_order = 3;

  // Longest run of missing samples that gap filling repairs; longer runs stay missing.
  double max_gap_s = 0.25;  // s

  // Criterion: V = |vx| + |vy| + rotation_weight·|ω| with velocities in body heights per second,
  // then divided by 480 so the value (and this threshold) is "per 480 Hz frame" at any rate.
  double threshold_per480 = 0.0002;  // body heights per 480 Hz frame
  double rotation_weight = 0.11;     // body heights per radian of heading change
  double contra_weight = 0.5;        // C_R = V_R − contra_weight·V_L (and mirrored), no unit
  double smoothing_s = 5.0 / 480.0;  // s, centred moving average of V (5 frames at 480 Hz)

  // Automaton: a stance / swing candidate must persist this long before the state switches.
  double stance_confirm_s = 50.0 / 480.0;  // s (50 frames at 480 Hz)
  double swing_confirm_s = 25.0 / 480.0;   // s (25 frames at 480 Hz)

  // A-posteriori filter: a stance closer than this to the previous stance of the same foot (in
  // position and in heading) is a shuffle, not a step, and is merged into it.
  double micro_step_dist_bh = 0.07;    // body heights
  double micro_step_angle_deg = 10.0;  // degrees
};

// A duration as a whole number of frames at rate_hz (nearest, at least 1): 50/480 s is exactly 50
// frames at 480 Hz and 6 at 60 Hz.
inline std::size_t duration_frames(double seconds, double rate_hz) {
  const double frames = std::round(seconds * rate_hz);
  return frames < 1.0 ? std::size_t{1} : static_cast<std::size_t>(frames);
}

}  // namespace holostep::stance
