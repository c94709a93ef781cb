// Minimum-jerk blending: zero velocity and acceleration at both ends, so a pose interpolated with
// it joins a still pose smoothly and samples of it at any rate come from one analytic curve.
#pragma once

namespace holostep::synth {

// s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1], clamped outside; s(0) = 0 and s(1) = 1 exactly.
inline double min_jerk(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  const double u3 = u * u * u;
  return u3 * (10.0 + u * (-15.0 + 6.0 * u));
}

// Progress of t through [start, end] in [0, 1].
inline double progress(double t, double start, double end) {
  if (t <= start) return 0.0;
  if (t >= end) return 1.0;
  return (t - start) / (end - start);
}

}  // namespace holostep::synth
