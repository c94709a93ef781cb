#include "analysis/stance/pinned_interval.h"

#include <algorithm>

namespace holostep::stance {

std::vector<PinnedInterval> pinned_intervals(const FootTrack& unfiltered,
                                             std::span<const StanceInterval> stances,
                                             double rate_hz, double body_height_m,
                                             const StanceSettings& settings) {
  std::vector<PinnedInterval> out(stances.size());
  const std::size_t n = unfiltered.x_m.size();
  if (n < 2 || !(rate_hz > 0.0) || !(body_height_m > 0.0)) return out;
  const std::vector<double> v = foot_speed_per480(unfiltered, rate_hz, body_height_m, settings);
  // The seed's shortest confirmation: a stiller moment than that is a foot turning round in the
  // air (131_02's glide has 1-2-frame ones 35-70 mm up), not one set down to be pinned.
  const std::size_t min_frames = duration_frames(settings.swing_confirm_s, rate_hz);
  for (std::size_t k = 0; k < stances.size(); ++k) {
    const std::size_t last = std::min(stances[k].end_frame, n - 1);
    PinnedInterval& best = out[k];
    for (std::size_t f = stances[k].start_frame; f <= last;) {
      if (!(v[f] < settings.threshold_per480)) {
        ++f;
        continue;
      }
      std::size_t e = f;
      while (e + 1 <= last && v[e + 1] < settings.threshold_per480) ++e;
      if (!best.found || e - f > best.end_frame - best.start_frame) best = {true, f, e};
      f = e + 1;
    }
    if (best.found && best.end_frame - best.start_frame + 1 < min_frames) best = {};
  }
  return out;
}

}  // namespace holostep::stance
