#include "analysis/stance/skeleton_registration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/stance/angles.h"

namespace holostep::stance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Indices (into seg.markers) of the joints that define a foot: the back joint and the joints in
// front of it. End sites only stand in when the rig has no toe joint.
struct FootJoints {
  int back = -1;
  std::vector<std::size_t> front;
};

FootJoints foot_joints(const Segment& seg, const io::Skeleton& skeleton) {
  FootJoints j;
  j.back = seg.back;
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < seg.markers.size(); ++i) {
    if (static_cast<int>(i) == seg.back) continue;
    (is_end_site(skeleton, seg.markers[i].label) ? ends : j.front).push_back(i);
  }
  if (j.front.empty()) j.front = ends;
  return j;
}

bool register_foot(const char* name, const Segment& seg, const io::Skeleton& skeleton,
                   const GroundAxes& ax, std::size_t frames, PoseTrack& out, std::string& error) {
  const FootJoints j = foot_joints(seg, skeleton);
  if (j.back < 0 || j.front.empty()) {
    error = name;
    error += " foot needs an ankle (back) joint and a joint in front of it";
    return false;
  }
  out.a.assign(frames, kNaN);
  out.b.assign(frames, kNaN);
  out.heading.assign(frames, kNaN);
  const MarkerTrack& back = seg.markers[static_cast<std::size_t>(j.back)];
  double last_heading = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    double fa = 0.0;
    double fb = 0.0;
    bool usable = back.usable(f);
    for (std::size_t i : j.front) {
      usable = usable && seg.markers[i].usable(f);
      if (!usable) break;
      fa += seg.markers[i].at(f, ax.a);
      fb += seg.markers[i].at(f, ax.b);
    }
    if (!usable) {
      error = name;
      error += " foot joint unusable in frame " + std::to_string(f);
      return false;
    }
    const double n = static_cast<double>(j.front.size());
    const double ba = back.at(f, ax.a);
    const double bb = back.at(f, ax.b);
    out.a[f] = (ba + fa) / (n + 1.0);
    out.b[f] = (bb + fb) / (n + 1.0);
    const double da = fa / n - ba;
    const double db = fb / n - bb;
    // A foot pointing straight down has no ground heading: keep the last one.
    if (std::hypot(da, db) > 1e-6) last_heading = std::atan2(db, da);
    out.heading[f] = last_heading;
  }
  out.heading = unwrap(out.heading);
  return true;
}

// Yaw of the rotation that best maps the reference ground layout `ref` (centred) onto the current
// one `cur` (centred): 2D Procrustes, atan2(sum of cross, sum of dot).
double yaw_fit(const std::vector<double>& ref_a, const std::vector<double>& ref_b,
               const std::vector<double>& cur_a, const std::vector<double>& cur_b) {
  double cross = 0.0;
  double dot = 0.0;
  for (std::size_t i = 0; i < ref_a.size(); ++i) {
    cross += ref_a[i] * cur_b[i] - ref_b[i] * cur_a[i];
    dot += ref_a[i] * cur_a[i] + ref_b[i] * cur_b[i];
  }
  return std::atan2(cross, dot);
}

void centre(std::vector<double>& a, std::vector<double>& b, double& ma, double& mb) {
  ma = 0.0;
  mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] -= ma;
    b[i] -= mb;
  }
}

// The pelvis track from its joints; a frame where one of them is unusable stays NaN (the caller
// fills it from the feet). False when the pelvis has no joint or a joint is unusable throughout
// the calibration window (no layout to fit).
bool register_pelvis(const BodyMarkers& body, const CalibrationWindow& cal, RegisteredBody& out) {
  const GroundAxes& ax = body.axes;
  const std::vector<MarkerTrack>& m = body.pelvis.markers;
  const std::size_t k = m.size();
  out.pelvis.a.assign(body.frames, kNaN);
  out.pelvis.b.assign(body.frames, kNaN);
  out.pelvis.heading.assign(body.frames, kNaN);
  if (k == 0) return false;
  std::vector<double> ref_a(k, 0.0);
  std::vector<double> ref_b(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t f = cal.first; f <= cal.last; ++f) {
      ref_a[i] += m[i].at(f, ax.a);
      ref_b[i] += m[i].at(f, ax.b);
    }
    ref_a[i] /= static_cast<double>(cal.last - cal.first + 1);
    ref_b[i] /= static_cast<double>(cal.last - cal.first + 1);
    if (std::isnan(ref_a[i]) || std::isnan(ref_b[i])) return false;
  }
  double ra = 0.0;
  double rb = 0.0;
  centre(ref_a, ref_b, ra, rb);
  std::vector<double> cur_a(k);
  std::vector<double> cur_b(k);
  for (std::size_t f = 0; f < body.frames; ++f) {
    bool seen = true;
    for (std::size_t i = 0; i < k && seen; ++i) {
      seen = m[i].usable(f);
      cur_a[i] = m[i].at(f, ax.a);
      cur_b[i] = m[i].at(f, ax.b);
    }
    if (!seen) continue;
    double ca = 0.0;
    double cb = 0.0;
    centre(cur_a, cur_b, ca, cb);
    out.pelvis.a[f] = ca;
    out.pelvis.b[f] = cb;
    // One joint (the root alone) gives no heading: the fit of a single centred point is 0.
    out.pelvis.heading[f] = out.front_yaw + (k > 1 ? yaw_fit(ref_a, ref_b, cur_a, cur_b) : 0.0);
  }
  return true;
}

}  // namespace

bool is_end_site(const io::Skeleton& skeleton, const std::string& label) {
  return std::find(skeleton.end_sites.begin(), skeleton.end_sites.end(), label) !=
         skeleton.end_sites.end();
}

bool register_skeleton(const BodyMarkers& body, const io::Skeleton& skeleton,
                       const CalibrationWindow& calibration, RegisteredBody& out,
                       std::string& error, std::vector<std::string>* warnings) {
  const GroundAxes& ax = body.axes;
  if (!register_foot("left", body.left, skeleton, ax, body.frames, out.left, error)) return false;
  if (!register_foot("right", body.right, skeleton, ax, body.frames, out.right, error)) {
    return false;
  }
  set_front_yaw(calibration, out);
  register_pelvis(body, calibration, out);
  // Frames without usable pelvis joints (or a rig without them): the feet stand in, as in the
  // marker registration, with their circular mean heading (the plain mean of two unwrapped yaws
  // near +-pi, +3.13 and -3.13, would face the other way).
  std::size_t substituted = 0;
  for (std::size_t f = 0; f < body.frames; ++f) {
    if (!std::isnan(out.pelvis.heading[f])) continue;
    out.pelvis.a[f] = 0.5 * (out.left.a[f] + out.right.a[f]);
    out.pelvis.b[f] = 0.5 * (out.left.b[f] + out.right.b[f]);
    out.pelvis.heading[f] =
        std::atan2(std::sin(out.left.heading[f]) + std::sin(out.right.heading[f]),
                   std::cos(out.left.heading[f]) + std::cos(out.right.heading[f]));
    ++substituted;
  }
  out.pelvis.heading = unwrap(out.pelvis.heading);
  if (substituted > 0 && warnings != nullptr) {
    warnings->push_back("pelvis joints unusable in " + std::to_string(substituted) +
                        " frames: the feet's midpoint stands in for the pelvis there");
  }
  set_take_origin(calibration, out);
  return true;
}

}  // namespace holostep::stance
