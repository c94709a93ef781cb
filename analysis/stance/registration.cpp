#include "analysis/stance/registration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/stance/angles.h"
#include "analysis/stance/rigid_fit.h"
#include "analysis/stance/simd_pair.h"

namespace holostep::stance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxSegmentMarkers = 16;

// A segment's shape at calibration: each marker's mean position, the cloud centroid and a
// horizontal reference direction whose yaw is the segment's heading.
struct ReferenceCloud {
  std::vector<Eigen::Vector3d> points;  // NaN when the marker was never seen in the window
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // horizontal
  // Every point known: the points about the centroid, for frames that see every marker (most
  // frames), which then skip the per-frame centring of the reference.
  bool complete = false;
  std::vector<Eigen::Vector3d> centred;
};

// H = sum (ref_k - ref_mean)(cur_k - cur_mean)^T and both clouds' squared spread, in plain
// scalars: an Eigen outer-product sum spilled to the stack in overlapping pieces and stalled on
// store forwarding (a quarter of the fit's time).
struct KabschSums {
  double h[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double spread2 = 0.0;  // 2x an upper bound of the fit score

  // p: a reference point about its centroid; c: the current point, qm: the current centroid.
  void add(const double* p, const double* c, const double* qm) {
    const double q[3] = {c[0] - qm[0], c[1] - qm[1], c[2] - qm[2]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) h[i][j] += p[i] * q[j];
    }
    spread2 += p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
  }

  Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d m;
    m << h[0][0], h[0][1], h[0][2], h[1][0], h[1][1], h[1][2], h[2][0], h[2][1], h[2][2];
    return m;
  }

  Eigen::Matrix3d rotation() const { return best_rotation(matrix(), 0.5 * spread2); }
};

void prepare_complete_fit(ReferenceCloud& ref) {
  ref.complete =
      !ref.points.empty() && std::none_of(ref.points.begin(), ref.points.end(),
                                          [](const auto& p) { return std::isnan(p[0]); });
  if (!ref.complete) return;
  ref.centred.clear();
  for (const Eigen::Vector3d& p : ref.points) ref.centred.push_back(p - ref.centroid);
}

// The Kabsch sums of two frames that see every marker of a complete reference (>= 3 markers), side
// by side (lane l: frame f[l]; the same frame twice for a lone one), with the reference centred
// beforehand; qm_out receives each frame's centroid.
void complete_frame_sums_pair(const Segment& seg, const ReferenceCloud& ref, const std::size_t f[2],
                              Eigen::Matrix3d h[2], double bound[2], double qm_out[2][3]) {
  const std::size_t n = seg.markers.size();
  Pair qm[3] = {};
  for (std::size_t k = 0; k < n; ++k) {
    const double* c0 = &seg.markers[k].xyz[3 * f[0]];
    const double* c1 = &seg.markers[k].xyz[3 * f[1]];
    for (int d = 0; d < 3; ++d) qm[d] += Pair{c0[d], c1[d]};
  }
  for (auto& m : qm) m /= static_cast<double>(n);
  Pair s[3][3] = {};
  Pair spread2 = {};
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = ref.centred[k].data();
    const double* c0 = &seg.markers[k].xyz[3 * f[0]];
    const double* c1 = &seg.markers[k].xyz[3 * f[1]];
    const Pair q[3] = {Pair{c0[0], c1[0]} - qm[0], Pair{c0[1], c1[1]} - qm[1],
                       Pair{c0[2], c1[2]} - qm[2]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) s[i][j] += p[i] * q[j];
    }
    spread2 += p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
  }
  for (int l = 0; l < 2; ++l) {
    h[l] << s[0][0][l], s[0][1][l], s[0][2][l], s[1][0][l], s[1][1][l], s[1][2][l], s[2][0][l],
        s[2][1][l], s[2][2][l];
    bound[l] = 0.5 * spread2[l];
    for (int d = 0; d < 3; ++d) qm_out[l][d] = qm[d][l];
  }
}

bool all_usable(const Segment& seg, std::size_t f) {
  for (const MarkerTrack& m : seg.markers) {
    if (!m.usable(f)) return false;
  }
  return true;
}

// Frames that see every marker of a complete reference (>= 3 markers) take the precomputed path.
bool complete_fit_applies(const Segment& seg, const ReferenceCloud& ref, std::size_t f) {
  return ref.complete && seg.markers.size() >= 3 && all_usable(seg, f);
}

Eigen::Vector3d marker_point(const MarkerTrack& m, std::size_t f) {
  return {m.xyz[3 * f], m.xyz[3 * f + 1], m.xyz[3 * f + 2]};
}

double yaw_of(const Eigen::Vector3d& v, const GroundAxes& ax) {
  return std::atan2(v[ax.b], v[ax.a]);
}

Eigen::Vector3d horizontal(Eigen::Vector3d v, const GroundAxes& ax) {
  v[ax.up] = 0.0;
  return v;
}

Eigen::Vector3d direction_of_yaw(double yaw, const GroundAxes& ax) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[ax.a] = std::cos(yaw);
  v[ax.b] = std::sin(yaw);
  return v;
}

ReferenceCloud build_reference(const Segment& seg, const CalibrationWindow& cal) {
  ReferenceCloud ref;
  int seen = 0;
  for (const MarkerTrack& m : seg.markers) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t f = cal.first; f <= cal.last; ++f) {
      if (m.usable(f)) {
        sum += marker_point(m, f);
        ++n;
      }
    }
    ref.points.push_back(n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Constant(kNaN));
    if (n > 0) {
      ref.centroid += ref.points.back();
      ++seen;
    }
  }
  if (seen > 0) ref.centroid /= seen;
  return ref;
}

// A foot is rigid, so its shape may come from any frame: the calibration window when every marker
// is seen there, else the nearest frame (after, then before it) where all of them are.
ReferenceCloud build_foot_reference(const Segment& seg, const CalibrationWindow& cal,
                                    std::size_t frames) {
  bool complete = true;
  for (std::size_t f = cal.first; f <= cal.last && complete; ++f) complete = all_usable(seg, f);
  if (complete) return build_reference(seg, cal);
  for (std::size_t f = cal.first; f < frames; ++f) {
    if (all_usable(seg, f)) return build_reference(seg, {f, f, false, false});
  }
  for (std::size_t f = cal.first; f-- > 0;) {
    if (all_usable(seg, f)) return build_reference(seg, {f, f, false, false});
  }
  return build_reference(seg, cal);
}

// Back marker -> mean of the others: the foot's long axis pointing to the toes.
bool foot_direction(const Segment& seg, const ReferenceCloud& ref, const GroundAxes& ax,
                    Eigen::Vector3d& dir) {
  if (seg.back < 0 || std::isnan(ref.points[static_cast<std::size_t>(seg.back)][0])) return false;
  Eigen::Vector3d front = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < ref.points.size(); ++i) {
    if (static_cast<int>(i) == seg.back || std::isnan(ref.points[i][0])) continue;
    front += ref.points[i];
    ++n;
  }
  if (n == 0) return false;
  dir = horizontal(front / n - ref.points[static_cast<std::size_t>(seg.back)], ax);
  return dir.norm() > 1e-6;
}

// Pose of `seg` in frame f: rigid fit of the reference on the usable markers. Returns false when
// fewer than two markers are usable. Frames that see every marker of a complete reference go
// through fit_complete_frames instead (same answer, batched).
bool fit_frame(const Segment& seg, const ReferenceCloud& ref, const GroundAxes& ax, std::size_t f,
               double& a, double& b, double& heading) {
  std::size_t idx[kMaxSegmentMarkers];
  std::size_t n = 0;
  for (std::size_t i = 0; i < seg.markers.size() && n < kMaxSegmentMarkers; ++i) {
    if (seg.markers[i].usable(f) && !std::isnan(ref.points[i][0])) idx[n++] = i;
  }
  if (n == 1 && seg.markers.size() == 1) {  // a one-marker segment (pelvis): position only
    const Eigen::Vector3d q = marker_point(seg.markers[idx[0]], f);
    a = q[ax.a];
    b = q[ax.b];
    heading = kNaN;
    return true;
  }
  if (n < 2) return false;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  Eigen::Vector3d qm = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    pm += ref.points[idx[k]];
    qm += marker_point(seg.markers[idx[k]], f);
  }
  pm /= static_cast<double>(n);
  qm /= static_cast<double>(n);
  if (n == 2) {
    // Two markers fix only the rotation about the vertical: match their ground projections. The
    // angle's cosine and sine come straight from the two vectors (no atan2, sin, cos), and the
    // rotation is applied in the ground plane (the product with the 3x3 matrix it stands for adds
    // only exact zeros).
    const Eigen::Vector3d p = horizontal(ref.points[idx[1]] - ref.points[idx[0]], ax);
    const Eigen::Vector3d q =
        horizontal(marker_point(seg.markers[idx[1]], f) - marker_point(seg.markers[idx[0]], f), ax);
    const double dot = p[ax.a] * q[ax.a] + p[ax.b] * q[ax.b];
    const double cross = p[ax.a] * q[ax.b] - p[ax.b] * q[ax.a];
    const double norm = std::sqrt(dot * dot + cross * cross);  // no overflow at marker scales
    if (!(norm > 0.0)) return false;  // a marker pair stacked vertically gives no direction
    const double cd = dot / norm;
    const double sd = cross / norm;
    const Eigen::Vector3d r = ref.centroid - pm;
    a = (cd * r[ax.a] - sd * r[ax.b]) + qm[ax.a];
    b = (sd * r[ax.a] + cd * r[ax.b]) + qm[ax.b];
    const Eigen::Vector3d& d = ref.direction;
    heading = std::atan2(sd * d[ax.a] + cd * d[ax.b], cd * d[ax.a] - sd * d[ax.b]);
    return true;
  }
  // Kabsch: the rotation that best maps the centred reference points onto the current ones.
  KabschSums sums;
  const double qmv[3] = {qm[0], qm[1], qm[2]};
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d p = ref.points[idx[k]] - pm;
    sums.add(p.data(), &seg.markers[idx[k]].xyz[3 * f], qmv);
  }
  const Eigen::Matrix3d rot = sums.rotation();
  const Eigen::Vector3d centre = rot * (ref.centroid - pm) + qm;
  a = centre[ax.a];
  b = centre[ax.b];
  heading = yaw_of(horizontal(rot * ref.direction, ax), ax);
  return true;
}

void resize(PoseTrack& t, std::size_t n) {
  t.a.assign(n, kNaN);
  t.b.assign(n, kNaN);
  t.heading.assign(n, kNaN);
}

std::string frame_ranges(const std::vector<std::size_t>& frames) {
  std::string s;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!s.empty()) s += ", ";
    s += std::to_string(frames[i]);
    if (j > i) {
      s += "-";
      s += std::to_string(frames[j]);
    }
    i = j + 1;
    if (s.size() > 200) {
      s += ", ...";
      break;
    }
  }
  return s;
}

// Frames that see every marker of a complete reference: their sums first, then all their
// rotations in one batch (best_rotated_directions overlaps independent fits), then their headings.
void fit_complete_frames(const Segment& seg, const ReferenceCloud& ref, const GroundAxes& ax,
                         const std::vector<std::size_t>& frames, PoseTrack& out) {
  std::vector<Eigen::Matrix3d> h(frames.size());
  std::vector<double> bound(frames.size());
  std::size_t first = 0;
  for (; first < frames.size(); first += 2) {
    const bool lone = first + 1 == frames.size();
    const std::size_t f[2] = {frames[first], frames[lone ? first : first + 1]};
    Eigen::Matrix3d hp[2];
    double bp[2];
    double qm[2][3];
    complete_frame_sums_pair(seg, ref, f, hp, bp, qm);
    for (std::size_t l = 0; l < (lone ? 1U : 2U); ++l) {
      h[first + l] = hp[l];
      bound[first + l] = bp[l];
      // The reference centroid maps onto the current one: the centre is their mean.
      out.a[f[l]] = qm[l][ax.a];
      out.b[f[l]] = qm[l][ax.b];
    }
  }
  std::vector<Eigen::Vector3d> dir(frames.size());
  best_rotated_directions(h, bound, ref.direction, dir);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    out.heading[frames[i]] = std::atan2(dir[i][ax.b], dir[i][ax.a]);
  }
}

bool register_foot(const char* name, const Segment& seg, const ReferenceCloud& ref,
                   const GroundAxes& ax, std::size_t frames, PoseTrack& out, std::string& error) {
  resize(out, frames);
  std::vector<std::size_t> lost;
  std::vector<std::size_t> complete;
  for (std::size_t f = 0; f < frames; ++f) {
    if (complete_fit_applies(seg, ref, f)) {
      complete.push_back(f);
    } else if (!fit_frame(seg, ref, ax, f, out.a[f], out.b[f], out.heading[f])) {
      lost.push_back(f);
    }
  }
  fit_complete_frames(seg, ref, ax, complete, out);
  if (!lost.empty()) {
    // Appending (not operator+ on a temporary) sidesteps GCC 12's false -Wrestrict (PR 105329).
    error = name;
    error += " foot has fewer than 2 usable markers in frames ";
    error += frame_ranges(lost);
    error += " (gaps longer than the fill limit?)";
    return false;
  }
  out.heading = unwrap(out.heading);
  return true;
}

}  // namespace

FootRegistration register_foot_track(const BodyMarkers& body, Foot foot,
                                     const CalibrationWindow& calibration, PoseTrack& out) {
  const GroundAxes& ax = body.axes;
  const bool left = foot == Foot::kLeft;
  const Segment& seg = left ? body.left : body.right;
  const char* name = left ? "left" : "right";
  FootRegistration r;
  ReferenceCloud ref = build_foot_reference(seg, calibration, body.frames);
  prepare_complete_fit(ref);
  if (!foot_direction(seg, ref, ax, ref.direction)) {
    r.has_heading = false;
    r.error = name;
    r.error += " foot has no usable back marker at calibration, so its heading is undefined";
    return r;
  }
  r.tracked = register_foot(name, seg, ref, ax, body.frames, out, r.error);
  return r;
}

bool first_foot_error(const FootRegistration& left, const FootRegistration& right,
                      std::string& error) {
  if (!left.has_heading || !right.has_heading) {
    error = !left.has_heading ? left.error : right.error;
    return true;
  }
  if (!left.tracked || !right.tracked) {
    error = !left.tracked ? left.error : right.error;
    return true;
  }
  return false;
}

void register_pelvis(const BodyMarkers& body, const CalibrationWindow& calibration,
                     RegisteredBody& out, std::vector<std::string>& warnings) {
  const GroundAxes& ax = body.axes;
  set_front_yaw(calibration, out);

  ReferenceCloud pelvis = build_reference(body.pelvis, calibration);
  pelvis.direction = direction_of_yaw(out.front_yaw, ax);
  prepare_complete_fit(pelvis);
  resize(out.pelvis, body.frames);
  // Frames that see every pelvis marker go through the batch, the others one at a time.
  std::vector<std::size_t> complete;
  if (!body.pelvis.markers.empty()) {
    for (std::size_t f = 0; f < body.frames; ++f) {
      if (complete_fit_applies(body.pelvis, pelvis, f)) complete.push_back(f);
    }
  }
  fit_complete_frames(body.pelvis, pelvis, ax, complete, out.pelvis);
  std::size_t substituted = 0;
  std::size_t next_complete = 0;
  for (std::size_t f = 0; f < body.frames; ++f) {
    if (next_complete < complete.size() && complete[next_complete] == f) {
      ++next_complete;
      continue;
    }
    double& a = out.pelvis.a[f];
    double& b = out.pelvis.b[f];
    double& h = out.pelvis.heading[f];
    const bool seen =
        !body.pelvis.markers.empty() && fit_frame(body.pelvis, pelvis, ax, f, a, b, h);
    if (!seen) {
      a = 0.5 * (out.left.a[f] + out.right.a[f]);
      b = 0.5 * (out.left.b[f] + out.right.b[f]);
      ++substituted;
    }
    if (!seen || std::isnan(h)) {
      h = std::atan2(std::sin(out.left.heading[f]) + std::sin(out.right.heading[f]),
                     std::cos(out.left.heading[f]) + std::cos(out.right.heading[f]));
    }
  }
  if (substituted > 0) {
    warnings.push_back("pelvis unseen in " + std::to_string(substituted) +
                       " frames: the feet's midpoint stands in for it there");
  }
  out.pelvis.heading = unwrap(out.pelvis.heading);

  set_take_origin(calibration, out);
}

void set_front_yaw(const CalibrationWindow& calibration, RegisteredBody& body) {
  double sin_sum = 0.0;
  double cos_sum = 0.0;
  for (std::size_t f = calibration.first; f <= calibration.last; ++f) {
    for (const PoseTrack* t : {&body.left, &body.right}) {
      sin_sum += std::sin(t->heading[f]);
      cos_sum += std::cos(t->heading[f]);
    }
  }
  body.front_yaw = std::atan2(sin_sum, cos_sum);
}

void set_take_origin(const CalibrationWindow& calibration, RegisteredBody& body) {
  double sa = 0.0;
  double sb = 0.0;
  for (std::size_t f = calibration.first; f <= calibration.last; ++f) {
    sa += body.pelvis.a[f];
    sb += body.pelvis.b[f];
  }
  const double n = static_cast<double>(calibration.last - calibration.first + 1);
  body.origin_a = sa / n;
  body.origin_b = sb / n;
}

}  // namespace holostep::stance
