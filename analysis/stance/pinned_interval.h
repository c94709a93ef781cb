// The pinned part of a stance: the frames where the foot itself is still, measured on its
// unfiltered pose. The seed's stance is found on the 5 Hz low-passed pose with a relative
// criterion (C = V - V_other/2), so it may begin while the foot is still landing, end while it is
// already sliding off, or hold a foot that slides while the other foot swings fast; a runtime that
// pins the foot to the ground needs the frames where the foot does not move at all. Same speed
// measure and threshold as the seed's criterion (V in body heights per 480 Hz frame, rotation
// weighted), but absolute (no contra term), unsmoothed and unfiltered.
#pragma once

#include <span>
#include <vector>

#include "analysis/stance/criterion.h"
#include "analysis/stance/stance_automaton.h"
#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

struct PinnedInterval {
  bool found = false;           // false: the foot is never below the threshold during the stance
  std::size_t start_frame = 0;  // inclusive, frames of the track
  std::size_t end_frame = 0;
};

// For each stance (frames of `unfiltered`): the longest run of frames inside it where the foot's
// own V < settings.threshold_per480, if it lasts at least settings.swing_confirm_s (the seed's
// shortest confirmation; a shorter still moment is none: found = false). `unfiltered` is the
// registered foot track before the low-pass (tracks of equal length >= 2, stances inside the
// track).
std::vector<PinnedInterval> pinned_intervals(const FootTrack& unfiltered,
                                             std::span<const StanceInterval> stances,
                                             double rate_hz, double body_height_m,
                                             const StanceSettings& settings);

}  // namespace holostep::stance
