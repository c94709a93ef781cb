#include "analysis/stance/contacts.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <span>

#include "analysis/io/ascii_case.h"
#include "analysis/io/marker_label_classifier.h"
#include "analysis/stance/butterworth.h"
#include "analysis/stance/filtfilt.h"
#include "analysis/stance/order_statistic.h"

namespace holostep::stance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// "Lowest height" of a point is this quantile of its heights: one bad sample near the floor must
// not define it.
constexpr double kLowestQuantile = 0.02;

double lowest_height(const std::vector<double>& z, std::vector<double>& scratch) {
  return kth_smallest_of(
      z,
      [](std::size_t n) {
        return static_cast<std::size_t>(kLowestQuantile * static_cast<double>(n - 1));
      },
      scratch);
}

bool fully_usable(const ContactCoords& c) {
  for (const auto& axis : c) {
    if (std::any_of(axis.begin(), axis.end(), [](double v) { return std::isnan(v); })) return false;
  }
  return true;
}

// One point's coordinates and lowest height, and its strike and off rules at a frame (contacts.h,
// take_settings.h). Evaluated per frame on demand: the contact search reads only the few frames
// around each stance, not the whole take.

struct PointRules {
  int up;
  double rate_hz;
  double band, low_height, off_height, strike_vertical;
  double strike2, skim2, off2;

  PointRules(int up_axis, double rate, const ContactSettings& s)
      : up(up_axis),
        rate_hz(rate),
        band(std::max(s.low_height_m, s.off_height_m)),
        low_height(s.low_height_m),
        off_height(s.off_height_m),
        strike_vertical(s.strike_vertical_mps),
        strike2(s.strike_speed_mps * s.strike_speed_mps),
        skim2(s.strike_skim_speed_mps * s.strike_skim_speed_mps),
        off2(s.off_speed_mps * s.off_speed_mps) {}

  // Bit 1: strike, bit 2: off.
  unsigned flags(const ContactPoint& p, std::size_t f) const {
    const std::vector<double>& z = p.c[static_cast<std::size_t>(up)];
    const std::size_t frames = z.size();
    const double h = z[f] - p.lowest;
    if (!(h < band) || frames < 2) return 0;
    const std::size_t f0 = f == 0 ? 0 : f - 1;
    const std::size_t f1 = f + 1 == frames ? f : f + 1;
    const double per_s = f1 - f0 == 2 ? 0.5 * rate_hz : rate_hz;
    const double dx = (p.c[0][f1] - p.c[0][f0]) * per_s;
    const double dy = (p.c[1][f1] - p.c[1][f0]) * per_s;
    const double dz = (p.c[2][f1] - p.c[2][f0]) * per_s;
    const double speed2 = dx * dx + dy * dy + dz * dz;
    const double vz = (z[f1] - z[f0]) * per_s;
    unsigned out = 0;
    if (h < low_height && ((std::abs(vz) < strike_vertical && speed2 < skim2) || speed2 < strike2))
      out |= 1U;
    if (h < off_height && speed2 < off2) out |= 2U;
    return out;
  }
};

// The two unit axes that carry the virtual heel: u along back -> front, w perpendicular to u in
// the vertical plane through it, pointing up. False when the markers coincide or u is vertical.
bool heel_axes(const double* back, const double* front, int up, double* u, double* w) {
  double n2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    u[k] = front[k] - back[k];
    n2 += u[k] * u[k];
  }
  if (!(n2 > 0.0)) return false;
  const double inv_n = 1.0 / std::sqrt(n2);
  for (int k = 0; k < 3; ++k) u[k] *= inv_n;
  double w2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    w[k] = (k == up ? 1.0 : 0.0) - u[up] * u[k];
    w2 += w[k] * w[k];
  }
  if (!(w2 > 1e-12)) return false;
  const double inv_w = 1.0 / std::sqrt(w2);
  for (int k = 0; k < 3; ++k) w[k] *= inv_w;
  return true;
}

// heel_axes for every frame at once, the same operations in the same order (so the same bits),
// written without branches so that the compiler runs several frames per vector instruction: the
// square roots and divisions were most of the contact layer's per-frame cost.
template <int Up>
void virtual_heel_track_up(const ContactCoords& back, const ContactCoords& front,
                           const VirtualHeel& heel, ContactCoords& out) {
  const std::size_t frames = back[0].size();
  for (auto& axis : out) axis.resize(frames);
  const double* b0 = back[0].data();
  const double* b1 = back[1].data();
  const double* b2 = back[2].data();
  const double* t0 = front[0].data();
  const double* t1 = front[1].data();
  const double* t2 = front[2].data();
  double* o0 = out[0].data();
  double* o1 = out[1].data();
  double* o2 = out[2].data();
  const double along = heel.along_m;
  const double up = heel.up_m;
  for (std::size_t f = 0; f < frames; ++f) {
    double u[3] = {t0[f] - b0[f], t1[f] - b1[f], t2[f] - b2[f]};
    const double n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    const double inv_n = 1.0 / std::sqrt(n2);
    for (double& c : u) c *= inv_n;
    double w[3];
    for (int k = 0; k < 3; ++k) w[k] = (k == Up ? 1.0 : 0.0) - u[Up] * u[k];
    const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    const double inv_w = 1.0 / std::sqrt(w2);
    for (double& c : w) c *= inv_w;
    const bool ok = n2 > 0.0 && w2 > 1e-12;  // NaN markers fail here too
    o0[f] = ok ? b0[f] + along * u[0] + up * w[0] : kNaN;
    o1[f] = ok ? b1[f] + along * u[1] + up * w[1] : kNaN;
    o2[f] = ok ? b2[f] + along * u[2] + up * w[2] : kNaN;
  }
}

void virtual_heel_track(const ContactCoords& back, const ContactCoords& front,
                        const VirtualHeel& heel, int up, ContactCoords& out) {
  if (up == 0) virtual_heel_track_up<0>(back, front, heel, out);
  if (up == 1) virtual_heel_track_up<1>(back, front, heel, out);
  if (up == 2) virtual_heel_track_up<2>(back, front, heel, out);
}

}  // namespace

bool is_heel_marker(const std::string& label) {
  const std::size_t colon = label.rfind(':');
  const std::string name =
      io::ascii_upper(colon == std::string::npos ? label : label.substr(colon + 1));
  for (const char* suffix : {"HEE", "HEEL", "CAL"}) {
    const std::string s(suffix);
    if (name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return true;
    }
  }
  // Heels of other protocols, as the marker-set label rule reads them (calcaneus, talon, FCC).
  return io::classify_marker_label(label).landmark == io::Landmark::kHeel;
}

VirtualHeel fit_virtual_heel(const Segment& foot, const GroundAxes& axes, std::size_t first,
                             std::size_t last, const ContactSettings& settings) {
  VirtualHeel heel;
  if (foot.back < 0 || foot.markers.size() < 2) return heel;
  for (const MarkerTrack& m : foot.markers) {
    if (is_heel_marker(m.label)) return heel;
  }
  const std::size_t frames = foot.markers[0].xyz.size() / 3;
  if (frames == 0 || first > last || last >= frames) return heel;
  // Mean position of every marker over the (fixed-foot) window, from the frames it is seen in.
  std::vector<std::array<double, 3>> mean(foot.markers.size(), {kNaN, kNaN, kNaN});
  for (std::size_t i = 0; i < foot.markers.size(); ++i) {
    double sum[3] = {0.0, 0.0, 0.0};
    std::size_t n = 0;
    for (std::size_t f = first; f <= last; ++f) {
      if (!foot.markers[i].usable(f)) continue;
      for (int k = 0; k < 3; ++k) sum[k] += foot.markers[i].at(f, k);
      ++n;
    }
    if (n == 0) continue;
    for (int k = 0; k < 3; ++k)
      mean[i][static_cast<std::size_t>(k)] = sum[k] / static_cast<double>(n);
  }
  const auto back = static_cast<std::size_t>(foot.back);
  if (std::isnan(mean[back][0])) return heel;
  const auto ground_dist = [&](const std::array<double, 3>& p) {
    const double da =
        p[static_cast<std::size_t>(axes.a)] - mean[back][static_cast<std::size_t>(axes.a)];
    const double db =
        p[static_cast<std::size_t>(axes.b)] - mean[back][static_cast<std::size_t>(axes.b)];
    return std::hypot(da, db);
  };
  int front = -1;
  double lowest = mean[back][static_cast<std::size_t>(axes.up)];
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (i == back || std::isnan(mean[i][0])) continue;
    if (front < 0 || ground_dist(mean[i]) > ground_dist(mean[static_cast<std::size_t>(front)])) {
      front = static_cast<int>(i);
    }
    lowest = std::min(lowest, mean[i][static_cast<std::size_t>(axes.up)]);
  }
  if (front < 0) return heel;
  const auto& b = mean[back];
  const auto& t = mean[static_cast<std::size_t>(front)];
  const double reach = ground_dist(t);
  if (!(reach > 0.0)) return heel;
  // The heel on the ground plane behind the back marker, at the sole markers' height.
  double h[3];
  for (std::size_t k = 0; k < 3; ++k) h[k] = b[k];
  for (int k : {axes.a, axes.b}) {
    const auto kk = static_cast<std::size_t>(k);
    h[kk] -= settings.virtual_heel_behind_m * (t[kk] - b[kk]) / reach;
  }
  h[static_cast<std::size_t>(axes.up)] = lowest;
  double u[3];
  double w[3];
  if (!heel_axes(b.data(), t.data(), axes.up, u, w)) return heel;
  for (std::size_t k = 0; k < 3; ++k) {
    heel.along_m += (h[k] - b[k]) * u[k];
    heel.up_m += (h[k] - b[k]) * w[k];
  }
  heel.back = foot.back;
  heel.front = front;
  return heel;
}

namespace {

// A foot's contact points (its markers, smoothed where fully usable, and the virtual heel) with the
// rules that flag them.
class FootContact {
 public:
  FootContact(const FootContactPoints& points, const GroundAxes& axes, double rate_hz,
              const ContactSettings& settings)
      : rules_(axes.up, rate_hz, settings), points_(points.points) {}

  // Bit 1: some point strikes at f, bit 2: some point is off-ready (still in contact) at f.
  unsigned flags(std::size_t f) const {
    unsigned out = 0;
    for (const ContactPoint& p : points_) {
      if (!std::isnan(p.lowest)) out |= rules_.flags(p, f);
    }
    return out;
  }
  bool strike(std::size_t f) const { return any(f, 1U); }
  bool off(std::size_t f) const { return any(f, 2U); }

 private:
  // Whether some point has `bit` at f; stops at the first that has (the boundary searches ask
  // one bit frame after frame).
  bool any(std::size_t f, unsigned bit) const {
    for (const ContactPoint& p : points_) {
      if (!std::isnan(p.lowest) && (rules_.flags(p, f) & bit) != 0) return true;
    }
    return false;
  }

  PointRules rules_;
  const std::vector<ContactPoint>& points_;
};

}  // namespace

FootContactPoints smooth_foot_points(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                     const ContactSettings& settings) {
  FootContactPoints out;
  const std::size_t frames = foot.markers.empty() ? 0 : foot.markers[0].xyz.size() / 3;
  if (frames == 0) return out;
  io::Result<TransferFunction> tf = io::ReadError{"", "", "no smoothing"};
  if (settings.smoothing_hz > 0.0 && settings.smoothing_hz < 0.5 * rate_hz) {
    tf = butterworth(3, settings.smoothing_hz, rate_hz);
  }
  // Every fully usable marker's three coordinates are filtered in one call (side by side: see
  // filtfilt_in_place); a short or gappy track stays raw (still usable for contacts, just
  // noisier), and so does every track when the take is too short for the filter's padding.
  out.points.resize(foot.markers.size());
  std::vector<std::span<double>> signals;
  for (std::size_t i = 0; i < foot.markers.size(); ++i) {
    ContactCoords& point = out.points[i].c;
    const std::vector<double>& xyz = foot.markers[i].xyz;
    for (auto& coordinate : point) coordinate.resize(frames);
    double* x = point[0].data();
    double* y = point[1].data();
    double* z = point[2].data();
    for (std::size_t f = 0; f < frames; ++f) {
      x[f] = xyz[3 * f];
      y[f] = xyz[3 * f + 1];
      z[f] = xyz[3 * f + 2];
    }
    if (tf.ok() && fully_usable(point)) {
      for (auto& coordinate : point) signals.emplace_back(coordinate);
    }
  }
  if (tf.ok()) filtfilt_in_place(tf.value(), signals);
  std::vector<double> scratch;
  scratch.reserve(frames);
  for (ContactPoint& p : out.points)
    p.lowest = lowest_height(p.c[static_cast<std::size_t>(axes.up)], scratch);
  return out;
}

void add_virtual_heel(const VirtualHeel& heel, const GroundAxes& axes, FootContactPoints& points) {
  if (!heel.present() || heel.back < 0 || heel.front < 0 ||
      static_cast<std::size_t>(std::max(heel.back, heel.front)) >= points.points.size()) {
    return;
  }
  ContactPoint track;
  virtual_heel_track(points.points[static_cast<std::size_t>(heel.back)].c,
                     points.points[static_cast<std::size_t>(heel.front)].c, heel, axes.up, track.c);
  std::vector<double> scratch;
  track.lowest = lowest_height(track.c[static_cast<std::size_t>(axes.up)], scratch);
  points.points.push_back(std::move(track));
}

PreparedContacts prepare_contacts(const BodyMarkers& body, const ContactSettings& settings) {
  PreparedContacts out;
  out.feet[0] = smooth_foot_points(body.left, body.axes, body.rate_hz, settings);
  out.feet[1] = smooth_foot_points(body.right, body.axes, body.rate_hz, settings);
  return out;
}

ContactFlags foot_contact_flags(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                const ContactSettings& settings, const VirtualHeel& heel) {
  const std::size_t frames = foot.markers.empty() ? 0 : foot.markers[0].xyz.size() / 3;
  ContactFlags flags{std::vector<unsigned char>(frames, 0), std::vector<unsigned char>(frames, 0)};
  FootContactPoints points = smooth_foot_points(foot, axes, rate_hz, settings);
  add_virtual_heel(heel, axes, points);
  const FootContact contact(points, axes, rate_hz, settings);
  for (std::size_t f = 0; f < frames; ++f) {
    const unsigned bits = contact.flags(f);
    flags.strike[f] = (bits & 1U) != 0 ? 1 : 0;
    flags.off[f] = (bits & 2U) != 0 ? 1 : 0;
  }
  return flags;
}

void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     std::vector<Stance>& stances, std::vector<TakeEvent>& events) {
  detect_contacts(body, settings, prepare_contacts(body, settings), stances, events);
}

void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     PreparedContacts prepared, std::vector<Stance>& stances,
                     std::vector<TakeEvent>& events) {
  std::vector<FootContact> feet;
  feet.reserve(2);
  for (int side = 0; side < 2; ++side) {
    const Foot foot = side == 0 ? Foot::kLeft : Foot::kRight;
    const Segment& segment = side == 0 ? body.left : body.right;
    const Stance* longest = nullptr;
    for (const Stance& s : stances) {
      if (s.foot == foot && (longest == nullptr || s.end_frame - s.start_frame >
                                                       longest->end_frame - longest->start_frame)) {
        longest = &s;
      }
    }
    const VirtualHeel heel = longest == nullptr
                                 ? VirtualHeel{}
                                 : fit_virtual_heel(segment, body.axes, longest->start_frame,
                                                    longest->end_frame, settings);
    FootContactPoints& points = prepared.feet[static_cast<std::size_t>(side)];
    add_virtual_heel(heel, body.axes, points);
    feet.emplace_back(points, body.axes, body.rate_hz, settings);
  }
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
    const FootContact& contact = feet[static_cast<std::size_t>(side)];
    while (start > lo && contact.strike(start - 1)) --start;
    std::size_t end = s.end_frame;
    while (end < hi && contact.off(end + 1)) ++end;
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
