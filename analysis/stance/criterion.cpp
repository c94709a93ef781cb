#include "analysis/stance/criterion.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace holostep::stance {

namespace {

// The seed's capture rate: V is reported per frame at this rate, whatever the capture's rate.
constexpr double kReferenceRateHz = 480.0;

io::ReadError criterion_error(std::string reason) {
  return io::ReadError{"", "criterion", std::move(reason)};
}

}  // namespace

std::vector<double> gradient(std::span<const double> f) {
  const std::size_t n = f.size();
  if (n < 2) {
    return {};
  }
  std::vector<double> g(n);
  g[0] = (f[1] - f[0]) / 1.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    g[i] = (f[i + 1] - f[i - 1]) / 2.0;
  }
  g[n - 1] = (f[n - 1] - f[n - 2]) / 1.0;
  return g;
}

std::vector<double> foot_speed_per480(const FootTrack& foot, double rate_hz, double body_height_m,
                                      const StanceSettings& settings) {
  const std::vector<double> gx = gradient(foot.x_m);
  const std::vector<double> gy = gradient(foot.y_m);
  const std::vector<double> gh = gradient(foot.heading_rad);
  std::vector<double> v(gx.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double vx = gx[i] * rate_hz / body_height_m;  // body heights per second
    const double vy = gy[i] * rate_hz / body_height_m;
    const double omega = gh[i] * rate_hz;  // radians per second
    v[i] = (std::abs(vx) + std::abs(vy) + settings.rotation_weight * std::abs(omega)) /
           kReferenceRateHz;
  }
  return v;
}

std::vector<double> centred_moving_average(std::span<const double> v, std::size_t window) {
  const std::size_t n = v.size();
  const std::size_t half = window / 2;
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t h = std::min({half, i, n - 1 - i});
    double sum = 0.0;
    for (std::size_t k = i - h; k <= i + h; ++k) {
      sum += v[k];
    }
    out[i] = sum / static_cast<double>(2 * h + 1);
  }
  return out;
}

std::size_t smoothing_window(const StanceSettings& settings, double rate_hz) {
  std::size_t w = duration_frames(settings.smoothing_s, rate_hz);
  if (w % 2 == 0) {
    ++w;
  }
  return w;
}

io::Result<FootCriteria> compute_criteria(const FootTrack& left, const FootTrack& right,
                                          double rate_hz, double body_height_m,
                                          const StanceSettings& settings) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    return criterion_error("sampling rate " + std::to_string(rate_hz) + " Hz must be positive");
  }
  if (!(body_height_m > 0.0) || !std::isfinite(body_height_m)) {
    return criterion_error("body height " + std::to_string(body_height_m) + " m must be positive");
  }
  const std::size_t n = left.x_m.size();
  for (const FootTrack* t : {&left, &right}) {
    for (std::span<const double> s : {t->x_m, t->y_m, t->heading_rad}) {
      if (s.size() != n) {
        return criterion_error("foot tracks differ in length (" + std::to_string(n) + " and " +
                               std::to_string(s.size()) + " frames)");
      }
    }
  }
  if (n < 2) {
    return criterion_error("foot tracks of " + std::to_string(n) +
                           " frames are too short for a velocity; need at least 2");
  }
  const std::size_t window = smoothing_window(settings, rate_hz);
  FootCriteria out;
  out.v_left =
      centred_moving_average(foot_speed_per480(left, rate_hz, body_height_m, settings), window);
  out.v_right =
      centred_moving_average(foot_speed_per480(right, rate_hz, body_height_m, settings), window);
  out.c_left.resize(n);
  out.c_right.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.c_left[i] = out.v_left[i] - settings.contra_weight * out.v_right[i];
    out.c_right[i] = out.v_right[i] - settings.contra_weight * out.v_left[i];
  }
  return out;
}

}  // namespace holostep::stance
