#include "analysis/stance/contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/stance/butterworth.h"
#include "analysis/stance/filtfilt.h"

namespace holostep::stance {
namespace {

// The p-th fraction quantile of the finite values (robust "lowest height": one bad sample near the
// floor must not define it).
double quantile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Zero-phase smoothing of one coordinate where it is fully usable; raw samples otherwise (a short
// or gappy track is still usable for contacts, just noisier).
std::vector<double> smooth(const std::vector<double>& x, double rate_hz, double cutoff_hz) {
  if (std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); })) return x;
  if (cutoff_hz <= 0.0 || cutoff_hz >= 0.5 * rate_hz) return x;
  const auto tf = butterworth(3, cutoff_hz, rate_hz);
  if (!tf.ok()) return x;
  auto y = filtfilt(tf.value(), x);
  return y.ok() ? y.value() : x;
}

}  // namespace

ContactFlags foot_contact_flags(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                const ContactSettings& settings) {
  const std::size_t frames = foot.markers.empty() ? 0 : foot.markers[0].xyz.size() / 3;
  ContactFlags flags{std::vector<unsigned char>(frames, 0), std::vector<unsigned char>(frames, 0)};
  std::vector<double> coord[3];
  for (const MarkerTrack& m : foot.markers) {
    for (int k = 0; k < 3; ++k) {
      coord[k].resize(frames);
      for (std::size_t f = 0; f < frames; ++f) coord[k][f] = m.at(f, k);
      coord[k] = smooth(coord[k], rate_hz, settings.smoothing_hz);
    }
    const double lowest = quantile(coord[axes.up], 0.02);
    for (std::size_t f = 0; f < frames; ++f) {
      const std::size_t f0 = f == 0 ? 0 : f - 1;
      const std::size_t f1 = f + 1 == frames ? f : f + 1;
      if (f1 == f0 || !(coord[axes.up][f] < lowest + settings.low_height_m)) continue;
      double s2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = (coord[k][f1] - coord[k][f0]) * rate_hz / static_cast<double>(f1 - f0);
        s2 += d * d;
      }
      const double speed = std::sqrt(s2);
      if (speed < settings.strike_speed_mps) flags.strike[f] = 1;
      if (speed < settings.off_speed_mps) flags.off[f] = 1;
    }
  }
  return flags;
}

void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     std::vector<Stance>& stances, std::vector<TakeEvent>& events) {
  const ContactFlags flags[2] = {foot_contact_flags(body.left, body.axes, body.rate_hz, settings),
                                 foot_contact_flags(body.right, body.axes, body.rate_hz, settings)};
  const auto window = static_cast<std::size_t>(std::round(settings.search_window_s * body.rate_hz));
  for (std::size_t i = 0; i < stances.size(); ++i) {
    Stance& s = stances[i];
    const int side = s.foot == Foot::kLeft ? 0 : 1;
    // Neighbouring stances of the same foot bound the search: a contact never crosses a swing that
    // the seed's stance detection confirmed.
    std::size_t lo = s.start_frame > window ? s.start_frame - window : 0;
    std::size_t hi = std::min(body.frames - 1, s.end_frame + window);
    for (std::size_t j = 0; j < stances.size(); ++j) {
      if (j == i || stances[j].foot != s.foot) continue;
      if (stances[j].end_frame < s.start_frame) lo = std::max(lo, stances[j].end_frame + 1);
      if (stances[j].start_frame > s.end_frame) hi = std::min(hi, stances[j].start_frame - 1);
    }
    std::size_t start = s.start_frame;
    while (start > lo && flags[side].strike[start - 1]) --start;
    std::size_t end = s.end_frame;
    while (end < hi && flags[side].off[end + 1]) ++end;
    s.contact_start_s = static_cast<double>(start) / body.rate_hz;
    s.contact_end_s = static_cast<double>(end) / body.rate_hz;
    // A contact that reaches the record's edge has no observed strike or off there.
    if (start > 0) events.push_back({"foot_strike", s.foot, s.contact_start_s});
    if (end + 1 < body.frames) events.push_back({"foot_off", s.foot, s.contact_end_s});
  }
  std::sort(events.begin(), events.end(),
            [](const TakeEvent& a, const TakeEvent& b) { return a.time_s < b.time_s; });
}

}  // namespace holostep::stance
