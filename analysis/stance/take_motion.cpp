#include "analysis/stance/take_motion.h"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "analysis/io/atomic_file.h"

namespace holostep::stance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mean height (lab up axis) of a segment's usable markers in frame f, or NaN.
double marker_height(const Segment& s, std::size_t f, int up) {
  double sum = 0.0;
  int n = 0;
  for (const MarkerTrack& m : s.markers) {
    if (!m.usable(f)) continue;
    sum += m.at(f, up);
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

// Centroid of a segment's usable markers in frame f (lab), or false.
bool marker_centroid(const Segment& s, std::size_t f, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  int n = 0;
  for (const MarkerTrack& m : s.markers) {
    if (!m.usable(f)) continue;
    for (int k = 0; k < 3; ++k) out[k] += m.at(f, k);
    ++n;
  }
  if (n == 0) return false;
  for (int k = 0; k < 3; ++k) out[k] /= n;
  return true;
}

double lerp(double a, double b, double w) { return a + (b - a) * w; }

// A track point (ground a, b from the registration, height from the markers) in frame f.
void track_point(const PoseTrack& track, const Segment& markers, std::size_t f,
                 const BodyMarkers& body, const TakeFrame& frame, double out[3]) {
  const GroundPose p = frame.from_lab(track.a[f], track.b[f], 0.0);
  out[0] = p.x_m;
  out[1] = p.y_m;
  out[2] = marker_height(markers, f, body.axes.up);
}

void head_point(const BodyMarkers& body, std::size_t f, const TakeFrame& frame, double out[3]) {
  double lab[3];
  if (!marker_centroid(body.head, f, lab)) {
    out[0] = out[1] = out[2] = kNaN;
    return;
  }
  const GroundPose p = frame.from_lab(lab[body.axes.a], lab[body.axes.b], 0.0);
  out[0] = p.x_m;
  out[1] = p.y_m;
  out[2] = lab[body.axes.up];
}

nlohmann::json points_json(const std::vector<double>& xyz) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    if (std::isnan(xyz[i]) || std::isnan(xyz[i + 1]) || std::isnan(xyz[i + 2])) {
      list.push_back(nullptr);
      continue;
    }
    nlohmann::json p = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) p.push_back(std::round(xyz[i + k] * 1e4) / 1e4);
    list.push_back(std::move(p));
  }
  return list;
}

}  // namespace

TakeMotion sample_take_motion(const BodyMarkers& body, const RegisteredBody& reg,
                              const TakeFrame& frame, double offset_s, double rate_hz) {
  TakeMotion m;
  m.rate_hz = rate_hz;
  m.start_s = offset_s;
  if (body.frames == 0 || !(body.rate_hz > 0.0) || !(rate_hz > 0.0)) return m;
  const double duration_s = static_cast<double>(body.frames - 1) / body.rate_hz;
  m.samples = static_cast<std::size_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
  const bool has_head = !body.head.markers.empty();
  for (auto* v : {&m.left_foot, &m.right_foot, &m.pelvis}) v->reserve(3 * m.samples);
  if (has_head) m.head.reserve(3 * m.samples);
  for (std::size_t i = 0; i < m.samples; ++i) {
    const double at = static_cast<double>(i) / rate_hz * body.rate_hz;  // fractional frame
    const auto f0 = std::min(static_cast<std::size_t>(at), body.frames - 1);
    const std::size_t f1 = std::min(f0 + 1, body.frames - 1);
    const double w = at - static_cast<double>(f0);
    const auto sample = [&](auto&& point_of, std::vector<double>& out) {
      double a[3];
      double b[3];
      point_of(f0, a);
      point_of(f1, b);
      for (int k = 0; k < 3; ++k) out.push_back(lerp(a[k], b[k], w));  // NaN stays NaN
    };
    sample([&](std::size_t f, double* o) { track_point(reg.left, body.left, f, body, frame, o); },
           m.left_foot);
    sample([&](std::size_t f, double* o) { track_point(reg.right, body.right, f, body, frame, o); },
           m.right_foot);
    sample(
        [&](std::size_t f, double* o) { track_point(reg.pelvis, body.pelvis, f, body, frame, o); },
        m.pelvis);
    if (has_head) {
      sample([&](std::size_t f, double* o) { head_point(body, f, frame, o); }, m.head);
    }
  }
  return m;
}

io::Result<bool> write_take_motion_json(const TakeMotion& motion, const std::string& take_name,
                                        const std::string& path) {
  nlohmann::json j = {
      {"schema", kTakeMotionSchema},
      {"take", take_name},
      {"frame", "take: x right, y forward (metres), z up from the lab floor"},
      {"rate_hz", motion.rate_hz},
      {"start_s", std::round(motion.start_s * 1e6) / 1e6},
      {"samples", motion.samples},
      {"points",
       {{"left_foot", points_json(motion.left_foot)},
        {"right_foot", points_json(motion.right_foot)},
        {"pelvis", points_json(motion.pelvis)},
        {"head", motion.head.empty() ? nlohmann::json(nullptr) : points_json(motion.head)}}}};
  return io::write_atomically(path, j.dump() + "\n");
}

}  // namespace holostep::stance
