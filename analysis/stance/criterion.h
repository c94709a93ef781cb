// The per-frame stance criterion of Boulic et al. (CASA 2016): a foot is "still" when its ground
// speed plus a weighted turning speed is small, relative to the other foot. Speeds are in body
// heights so one threshold fits every subject, and they are expressed per 480 Hz frame (the seed's
// capture rate) so the seed's threshold applies unchanged at 60, 120 or 480 Hz:
//   V   = (|vx| + |vy| + rotation_weight·|ω|) / 480,  vx, vy in body heights/s, ω in rad/s,
//   V   smoothed by a centred moving average over smoothing_s,
//   C_R = V_R − contra_weight·V_L,   C_L = V_L − contra_weight·V_R.
// Derivatives use numpy.gradient semantics (central inside, one-sided at the ends).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/stance_settings.h"

namespace holostep::stance {

// One foot per frame: filtered ground-plane centre (metres) and unwrapped heading (radians).
struct FootTrack {
  std::span<const double> x_m;
  std::span<const double> y_m;
  std::span<const double> heading_rad;
};

struct FootCriteria {
  std::vector<double> v_left, v_right;  // V, body heights per 480 Hz frame, smoothed
  std::vector<double> c_left, c_right;  // C = V − contra_weight·V_other
};

// Errors when the six tracks differ in length or have fewer than 2 frames, or when rate or
// body height is not positive. NaN samples give NaN V (and C) within the smoothing window.
io::Result<FootCriteria> compute_criteria(const FootTrack& left, const FootTrack& right,
                                          double rate_hz, double body_height_m,
                                          const StanceSettings& settings);

// numpy.gradient(f) with unit spacing; f needs at least 2 samples (else empty).
std::vector<double> gradient(std::span<const double> f);

// Unsmoothed V of one foot, body heights per 480 Hz frame (tracks of equal length >= 2).
std::vector<double> foot_speed_per480(const FootTrack& foot, double rate_hz, double body_height_m,
                                      const StanceSettings& settings);

// Centred mean over `window` samples (odd); near the ends the window shrinks symmetrically to
// what fits, so the mean stays centred (no lag) and a straight line is preserved.
std::vector<double> centred_moving_average(std::span<const double> v, std::size_t window);

// max(1, round(smoothing_s·rate)), made odd by adding one: 5 at 480 Hz, 1 at 60 and 120 Hz.
std::size_t smoothing_window(const StanceSettings& settings, double rate_hz);

}  // namespace holostep::stance
