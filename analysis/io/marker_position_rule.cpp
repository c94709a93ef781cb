#include "analysis/io/marker_position_rule.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace holostep::io {
namespace {

using Vec3 = std::array<double, 3>;

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

int up_index(UpAxis up) { return up == UpAxis::kX ? 0 : up == UpAxis::kY ? 1 : 2; }

Vec3 at(const Trajectory& t, std::size_t f) {
  return {static_cast<double>(t.x(f)), static_cast<double>(t.y(f)), static_cast<double>(t.z(f))};
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Whether two markers move as one segment: their distance over the frames both are seen varies
// by less than `spread` (standard deviation) and never exceeds `distance`.
bool same_segment(const Trajectory& a, const Trajectory& b, double spread, double distance) {
  double sum = 0.0, sum2 = 0.0, longest = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < a.frames(); ++f) {
    if (!a.valid(f) || !b.valid(f)) continue;
    const Vec3 p = at(a, f), q = at(b, f);
    const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    sum += d;
    sum2 += d * d;
    longest = std::max(longest, d);
    ++n;
  }
  constexpr std::size_t kMinCommonFrames = 10;
  if (n < kMinCommonFrames) return false;
  const double mean = sum / static_cast<double>(n);
  const double var = std::max(0.0, sum2 / static_cast<double>(n) - mean * mean);
  return std::sqrt(var) < spread && longest < distance;
}

// Groups of markers that move as one segment, by complete linkage: markers in order of height
// (lowest first) join the first group with every member of which they pass `same_segment`, else
// start one. Complete linkage keeps a chain of pairwise-close markers (pelvis, thigh wand, knee)
// from merging into one segment.
std::vector<std::vector<int>> segments(const Capture& c, std::vector<int> markers,
                                       const std::vector<double>& height, double spread,
                                       double distance) {
  std::stable_sort(markers.begin(), markers.end(), [&](int a, int b) {
    return height[static_cast<std::size_t>(a)] < height[static_cast<std::size_t>(b)];
  });
  std::vector<std::vector<int>> groups;
  for (int m : markers) {
    const Trajectory& t = c.markers[static_cast<std::size_t>(m)];
    bool placed = false;
    for (auto& g : groups) {
      const bool fits = std::all_of(g.begin(), g.end(), [&](int o) {
        return same_segment(t, c.markers[static_cast<std::size_t>(o)], spread, distance);
      });
      if (fits) {
        g.push_back(m);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({m});
  }
  return groups;
}

// Per frame, the mean of the valid markers of `group` (NaN where none is valid).
std::vector<Vec3> centroid_track(const Capture& c, const std::vector<int>& group) {
  std::vector<Vec3> out(c.frames, Vec3{std::nan(""), std::nan(""), std::nan("")});
  for (std::size_t f = 0; f < c.frames; ++f) {
    Vec3 s{0, 0, 0};
    int n = 0;
    for (int i : group) {
      const Trajectory& t = c.markers[static_cast<std::size_t>(i)];
      if (f >= t.frames() || !t.valid(f)) continue;
      const Vec3 p = at(t, f);
      for (int k = 0; k < 3; ++k) s[static_cast<std::size_t>(k)] += p[static_cast<std::size_t>(k)];
      ++n;
    }
    if (n > 0) {
      for (double& v : s) v /= n;
      out[f] = s;
    }
  }
  return out;
}

bool valid(const Vec3& v) { return !std::isnan(v[0]); }

// Mean over frames of (a - b) . dir(f), horizontal; dir may change per frame (a unit vector per
// frame) or be fixed (one element). NaN when no frame has both.
double mean_offset(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                   const std::vector<Vec3>& dir) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < a.size(); ++f) {
    const Vec3& d = dir.size() == 1 ? dir[0] : dir[f];
    if (!valid(a[f]) || !valid(b[f]) || !valid(d)) continue;
    sum += (a[f][0] - b[f][0]) * d[0] + (a[f][1] - b[f][1]) * d[1] + (a[f][2] - b[f][2]) * d[2];
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : std::nan("");
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 unit_horizontal(Vec3 v, int up) {
  v[static_cast<std::size_t>(up)] = 0.0;
  const double n = std::hypot(v[0], v[1], v[2]);
  if (!(n > 0.0)) return {std::nan(""), std::nan(""), std::nan("")};
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Mean position over the first and the last `share` of the frames where the track is valid.
bool ends_of(const std::vector<Vec3>& track, double share, Vec3& first, Vec3& last) {
  std::vector<std::size_t> seen;
  for (std::size_t f = 0; f < track.size(); ++f) {
    if (valid(track[f])) seen.push_back(f);
  }
  if (seen.size() < 2) return false;
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(share * seen.size()));
  first = last = Vec3{0, 0, 0};
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      first[a] += track[seen[i]][a] / static_cast<double>(k);
      last[a] += track[seen[seen.size() - 1 - i]][a] / static_cast<double>(k);
    }
  }
  return true;
}

std::string labels_of(const Capture& c, const std::vector<int>& idx) {
  std::string out;
  for (int i : idx) out += (out.empty() ? "" : ", ") + c.markers[static_cast<std::size_t>(i)].label;
  return out;
}

ReadError fail(const Capture& c, const std::string& why) {
  return ReadError{c.source_path, "", "feet by position: " + why};
}

// Unit horizontal direction of the body's travel (mean of the first and last tenth of the frames
// it is seen), or NaN when it travels less than `min_travel` (`distance` is set either way).
Vec3 travel_direction(const Capture& c, const std::vector<int>& body, int up, double min_travel,
                      double& distance) {
  distance = 0.0;
  const std::vector<Vec3> centre = centroid_track(c, body);
  Vec3 first, last;
  constexpr double kEndShare = 0.1;
  if (!ends_of(centre, kEndShare, first, last)) return {std::nan(""), std::nan(""), std::nan("")};
  Vec3 travel{last[0] - first[0], last[1] - first[1], last[2] - first[2]};
  travel[static_cast<std::size_t>(up)] = 0.0;
  distance = std::hypot(travel[0], travel[1], travel[2]);
  if (distance < min_travel) return {std::nan(""), std::nan(""), std::nan("")};
  return unit_horizontal(travel, up);
}

// The marker of `foot` furthest back along `forward` (relative to the foot's centre).
int hindmost(const Capture& c, const std::vector<int>& foot, const std::vector<Vec3>& forward) {
  const std::vector<Vec3> centre = centroid_track(c, foot);
  int back = -1;
  double hindmost_offset = 1e300;
  for (int m : foot) {
    const double o = mean_offset(centroid_track(c, {m}), centre, forward);
    if (o < hindmost_offset) {
      hindmost_offset = o;
      back = m;
    }
  }
  return back;
}

// The mean of unit vectors, as a unit vector, when they agree (the mean is at least half a unit
// long); NaN otherwise, or when there are none.
Vec3 mean_direction(const std::vector<Vec3>& units, int up) {
  Vec3 sum{0, 0, 0};
  std::size_t n = 0;
  for (const Vec3& v : units) {
    if (!valid(v)) continue;
    for (std::size_t a = 0; a < 3; ++a) sum[a] += v[a];
    ++n;
  }
  constexpr double kMinAgreement = 0.5;
  if (n == 0 || std::hypot(sum[0], sum[1], sum[2]) / static_cast<double>(n) < kMinAgreement) {
    return {std::nan(""), std::nan(""), std::nan("")};
  }
  return unit_horizontal(sum, up);
}

// Per frame, the direction the feet face: from each foot's highest marker (an ankle or the back
// of the heel) towards its marker farthest from it (a toe), the two feet's vectors summed so their
// medial parts cancel. Empty when a foot has no marker facing_min_rise_m above the mean of its
// others (flat marker clusters), or when the two feet disagree: the two unit vectors' mean has a
// mean length below 0.5 (feet 120 degrees apart), where a lateral top marker only turns each
// vector its own way.
std::vector<Vec3> facing_from_feet(const Capture& c, const std::vector<int>& foot_a,
                                   const std::vector<int>& foot_b,
                                   const std::vector<double>& height, int up,
                                   const PositionRuleSettings& s) {
  struct Axis {
    int top = -1, tip = -1;
  };
  const auto axis_of = [&](const std::vector<int>& foot) {
    Axis a;
    double top_h = -1e300, rest = 0.0;
    for (int m : foot) {
      if (height[static_cast<std::size_t>(m)] > top_h) {
        top_h = height[static_cast<std::size_t>(m)];
        a.top = m;
      }
    }
    for (int m : foot) {
      if (m != a.top) rest += height[static_cast<std::size_t>(m)];
    }
    rest /= static_cast<double>(foot.size() - 1);
    if (top_h - rest < s.facing_min_rise_m) return Axis{};
    double far = -1.0;
    const Trajectory& top = c.markers[static_cast<std::size_t>(a.top)];
    for (int m : foot) {
      if (m == a.top) continue;
      const Trajectory& t = c.markers[static_cast<std::size_t>(m)];
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t f = 0; f < c.frames; ++f) {
        if (!t.valid(f) || !top.valid(f)) continue;
        Vec3 d{t.x(f) - top.x(f), t.y(f) - top.y(f), t.z(f) - top.z(f)};
        d[static_cast<std::size_t>(up)] = 0.0;
        sum += std::hypot(d[0], d[1], d[2]);
        ++n;
      }
      if (n > 0 && sum / static_cast<double>(n) > far) {
        far = sum / static_cast<double>(n);
        a.tip = m;
      }
    }
    return a;
  };
  const Axis a = axis_of(foot_a), b = axis_of(foot_b);
  if (a.tip < 0 || b.tip < 0) return {};
  const auto horizontal = [&](const Axis& x, std::size_t f) {
    const Trajectory& top = c.markers[static_cast<std::size_t>(x.top)];
    const Trajectory& tip = c.markers[static_cast<std::size_t>(x.tip)];
    if (!top.valid(f) || !tip.valid(f)) return Vec3{std::nan(""), std::nan(""), std::nan("")};
    return unit_horizontal({tip.x(f) - top.x(f), tip.y(f) - top.y(f), tip.z(f) - top.z(f)}, up);
  };
  std::vector<Vec3> out(c.frames, Vec3{std::nan(""), std::nan(""), std::nan("")});
  double agreement = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < c.frames; ++f) {
    const Vec3 va = horizontal(a, f), vb = horizontal(b, f);
    if (!valid(va) || !valid(vb)) continue;
    agreement += std::hypot(va[0] + vb[0], va[1] + vb[1], va[2] + vb[2]) / 2.0;
    ++n;
    out[f] = unit_horizontal({va[0] + vb[0], va[1] + vb[1], va[2] + vb[2]}, up);
  }
  constexpr double kMinAgreement = 0.5;
  if (n == 0 || agreement / static_cast<double>(n) < kMinAgreement) return {};
  return out;
}

}  // namespace

int hindmost_by_travel(const Capture& c, const std::vector<int>& foot, const std::vector<int>& body,
                       const PositionRuleSettings& s) {
  double distance = 0.0;
  const Vec3 fwd = travel_direction(c, body, up_index(c.up), s.min_travel_m, distance);
  if (!valid(fwd) || foot.empty()) return -1;
  return hindmost(c, foot, {fwd});
}

Result<MarkerMatch> match_markers_by_position(const Capture& c,
                                              const std::vector<NamedPelvisMarker>& named_pelvis,
                                              const PositionRuleSettings& s) {
  const int up = up_index(c.up);
  if (c.frames < 2)
    return fail(c, "a take of " + std::to_string(c.frames) + " frame(s) shows no motion");

  // 1. Markers seen in enough frames, with their median height.
  std::vector<int> seen;
  std::vector<double> height(c.markers.size(), std::nan(""));
  for (std::size_t m = 0; m < c.markers.size(); ++m) {
    const Trajectory& t = c.markers[m];
    std::vector<double> h;
    for (std::size_t f = 0; f < t.frames(); ++f) {
      if (t.valid(f)) h.push_back(at(t, f)[static_cast<std::size_t>(up)]);
    }
    if (static_cast<double>(h.size()) < s.min_valid_fraction * static_cast<double>(c.frames)) {
      continue;
    }
    height[m] = median(std::move(h));
    seen.push_back(static_cast<int>(m));
  }
  if (seen.size() < 5) {
    return fail(c, std::to_string(seen.size()) + " marker(s) are valid in at least " +
                       std::to_string(static_cast<int>(100 * s.min_valid_fraction)) +
                       "% of the frames; two feet and a pelvis need 5");
  }
  // The up axis must be the body's long axis, or "lowest" means nothing.
  {
    std::array<std::vector<double>, 3> extent;
    const std::size_t step = std::max<std::size_t>(1, c.frames / 200);
    for (std::size_t f = 0; f < c.frames; f += step) {
      Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
      int n = 0;
      for (int m : seen) {
        const Trajectory& t = c.markers[static_cast<std::size_t>(m)];
        if (!t.valid(f)) continue;
        const Vec3 p = at(t, f);
        for (std::size_t a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
        ++n;
      }
      if (n < 2) continue;
      for (std::size_t a = 0; a < 3; ++a) extent[a].push_back(hi[a] - lo[a]);
    }
    const double e[3] = {median(extent[0]), median(extent[1]), median(extent[2])};
    const int longest = static_cast<int>(std::max_element(e, e + 3) - e);
    if (longest != up) {
      return fail(c, std::string("the markers spread furthest along ") + axis_name(longest) + " (" +
                         metres(e[longest]) + " per frame), not along the up axis " +
                         axis_name(up) + " (" + metres(e[up]) + "): heights tell nothing");
    }
  }

  // 2. Foot candidates.
  double floor = 1e300;
  for (int m : seen) floor = std::min(floor, height[static_cast<std::size_t>(m)]);
  std::vector<int> low;
  for (int m : seen) {
    if (height[static_cast<std::size_t>(m)] - floor < s.foot_max_height_m) low.push_back(m);
  }

  // 3. The two feet: the two largest groups of markers that move together.
  std::vector<std::vector<int>> feet;
  for (auto& g : segments(c, low, height, s.same_foot_spread_m, s.same_foot_distance_m)) {
    if (g.size() >= 2) feet.push_back(std::move(g));
  }
  std::stable_sort(feet.begin(), feet.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (feet.size() < 2) {
    return fail(c, std::to_string(low.size()) + " marker(s) lie within " +
                       metres(s.foot_max_height_m) + " of the lowest one, and they form " +
                       std::to_string(feet.size()) +
                       " group(s) of 2+ markers moving together; two feet are needed");
  }
  feet.resize(2);
  std::sort(feet[0].begin(), feet[0].end());
  std::sort(feet[1].begin(), feet[1].end());
  const std::vector<Vec3> foot_a = centroid_track(c, feet[0]);
  const std::vector<Vec3> foot_b = centroid_track(c, feet[1]);

  MarkerMatch match;
  match.preset = "position";
  std::vector<Vec3> lateral;  // unit, pointing left: one per frame, or one for the whole take
  std::vector<Vec3> forward;
  std::vector<Vec3> pelvis_track;
  std::string side_rule;

  // 4. Left and right.
  std::vector<int> left_pelvis, right_pelvis, pelvis;
  for (const NamedPelvisMarker& p : named_pelvis) {
    pelvis.push_back(p.index);
    if (p.side == LabelSide::kLeft) left_pelvis.push_back(p.index);
    if (p.side == LabelSide::kRight) right_pelvis.push_back(p.index);
  }
  if (!left_pelvis.empty() && !right_pelvis.empty()) {
    const std::vector<Vec3> l = centroid_track(c, left_pelvis);
    const std::vector<Vec3> r = centroid_track(c, right_pelvis);
    lateral.resize(c.frames);
    forward.resize(c.frames);
    const Vec3 up_vec{up == 0 ? 1.0 : 0.0, up == 1 ? 1.0 : 0.0, up == 2 ? 1.0 : 0.0};
    for (std::size_t f = 0; f < c.frames; ++f) {
      lateral[f] =
          valid(l[f]) && valid(r[f])
              ? unit_horizontal({l[f][0] - r[f][0], l[f][1] - r[f][1], l[f][2] - r[f][2]}, up)
              : Vec3{std::nan(""), std::nan(""), std::nan("")};
      forward[f] = valid(lateral[f]) ? cross(lateral[f], up_vec) : lateral[f];
    }
    pelvis_track = centroid_track(c, pelvis);
    side_rule = "of the pelvis's named sides (" + labels_of(c, left_pelvis) + " left, " +
                labels_of(c, right_pelvis) + " right)";
    match.rules.pelvis = "labels: pelvis landmarks (" + labels_of(c, pelvis) + ")";
  } else {
    std::vector<int> body;
    for (int m : seen) {
      if (std::find(low.begin(), low.end(), m) == low.end()) body.push_back(m);
    }
    if (body.empty()) return fail(c, "every marker is a foot candidate: no body above the feet");
    // Forward from the feet themselves when they show it, else from the body's travel. One
    // direction for the take: per frame the feet's vectors turn with every swing, and a lateral
    // axis that turns with them would mix each step's length into the sides.
    std::string facing_rule;
    const Vec3 facing = mean_direction(facing_from_feet(c, feet[0], feet[1], height, up, s), up);
    if (valid(facing)) {
      forward = {facing};
      facing_rule = "the way the feet point (each foot's highest marker towards its farthest)";
    } else {
      double distance = 0.0;
      const Vec3 fwd = travel_direction(c, body, up, s.min_travel_m, distance);
      if (!valid(fwd)) {
        return fail(c, "the feet do not show which way they face (no marker of each stands " +
                           metres(s.facing_min_rise_m) +
                           " above the others) and the body travels " + metres(distance) +
                           " (at least " + metres(s.min_travel_m) +
                           " are needed to take forward from it); with no side named on the "
                           "pelvis, left cannot be told from right");
      }
      const Vec3 between = unit_horizontal({mean_offset(foot_b, foot_a, {Vec3{1, 0, 0}}),
                                            mean_offset(foot_b, foot_a, {Vec3{0, 1, 0}}),
                                            mean_offset(foot_b, foot_a, {Vec3{0, 0, 1}})},
                                           up);
      const double cosine =
          valid(between) ? std::abs(fwd[0] * between[0] + fwd[1] * between[1] + fwd[2] * between[2])
                         : 1.0;
      if (cosine > s.max_travel_cosine) {
        return fail(c,
                    "the feet do not show which way they face and the body travels along the "
                    "line between them (sideways), so left cannot be told from right");
      }
      forward = {fwd};
      facing_rule = "the direction of travel";
    }
    const Vec3 up_vec{up == 0 ? 1.0 : 0.0, up == 1 ? 1.0 : 0.0, up == 2 ? 1.0 : 0.0};
    lateral.resize(forward.size());
    for (std::size_t f = 0; f < forward.size(); ++f) {
      lateral[f] = valid(forward[f]) ? cross(up_vec, forward[f]) : forward[f];
    }
    // The pelvis, unless named: the lowest group of markers above the knees that stays midway
    // between the feet.
    if (pelvis.empty()) {
      std::vector<Vec3> mid(c.frames);
      for (std::size_t f = 0; f < c.frames; ++f) {
        mid[f] = valid(foot_a[f]) && valid(foot_b[f])
                     ? Vec3{(foot_a[f][0] + foot_b[f][0]) / 2, (foot_a[f][1] + foot_b[f][1]) / 2,
                            (foot_a[f][2] + foot_b[f][2]) / 2}
                     : Vec3{std::nan(""), std::nan(""), std::nan("")};
      }
      std::vector<int> high;
      for (int m : body) {
        if (height[static_cast<std::size_t>(m)] - floor >= s.pelvis_min_height_m) high.push_back(m);
      }
      double best_height = 1e300;
      bool best_pair = false;
      for (const auto& group : segments(c, high, height, s.pelvis_same_segment_spread_m,
                                        s.pelvis_same_segment_distance_m)) {
        double h = 0.0;
        for (int m : group) {
          h += height[static_cast<std::size_t>(m)] / static_cast<double>(group.size());
        }
        const double offset = mean_offset(centroid_track(c, group), mid, lateral);
        if (!(std::abs(offset) < s.pelvis_max_offset_m)) continue;
        const bool pair = group.size() >= 2;
        // Groups of two or more markers first (a pelvis carries several); then the lowest.
        if ((pair && !best_pair) || (pair == best_pair && h < best_height)) {
          best_height = h;
          best_pair = pair;
          pelvis = group;
        }
      }
      if (pelvis.empty()) {
        return fail(c, "no group of markers " + metres(s.pelvis_min_height_m) +
                           " or more above the floor stays within " +
                           metres(s.pelvis_max_offset_m) + " sideways of the feet's midpoint");
      }
      std::sort(pelvis.begin(), pelvis.end());
      match.rules.pelvis =
          "position: the lowest group moving together that stays midway between "
          "the feet (" +
          labels_of(c, pelvis) + ")";
    } else {
      match.rules.pelvis = "labels: pelvis landmarks (" + labels_of(c, pelvis) + ")";
    }
    pelvis_track = centroid_track(c, pelvis);
    side_rule = "of the pelvis, facing " + facing_rule;
  }
  const double side_a = mean_offset(foot_a, pelvis_track, lateral);
  const double side_b = mean_offset(foot_b, pelvis_track, lateral);
  if (!(std::abs(side_a - side_b) >= s.min_side_separation_m)) {
    return fail(c, "the two feet (" + labels_of(c, feet[0]) + " | " + labels_of(c, feet[1]) +
                       ") are not on two sides of the pelvis");
  }
  const bool a_left = side_a > side_b;
  match.left_foot = a_left ? feet[0] : feet[1];
  match.right_foot = a_left ? feet[1] : feet[0];
  match.pelvis = pelvis;

  // 5. Back markers: hindmost along forward.
  match.left_back = hindmost(c, match.left_foot, forward);
  match.right_back = hindmost(c, match.right_foot, forward);
  match.matched = match.left_foot.size() + match.right_foot.size() + match.pelvis.size();
  const std::string foot_rule = "position: the lowest markers (within " +
                                metres(s.foot_max_height_m) +
                                " of the lowest), one of two groups moving together, on the ";
  match.rules.left_foot = foot_rule + "left " + side_rule;
  match.rules.right_foot = foot_rule + "right " + side_rule;
  match.rules.head = "none";
  return match;
}

}  // namespace holostep::io
