#include "analysis/io/force_plate_contacts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>

#include "analysis/io/ascii_case.h"
#include "analysis/io/marker_set.h"

namespace holostep::io {
namespace {

constexpr const char* kLeft = "left";
constexpr const char* kRight = "right";

double median_of_sorted(const std::vector<float>& v, std::size_t begin, std::size_t end) {
  const std::size_t n = end - begin;
  const std::size_t mid = begin + n / 2;
  return n % 2 == 1 ? v[mid] : 0.5 * (static_cast<double>(v[mid - 1]) + v[mid]);
}

// Seconds of each analog sample. OpenSim tables print time rounded to 4 decimals, so their own
// column is the honest time base; everywhere else the samples are evenly spaced from frame 0.
std::vector<double> sample_times(const Capture& capture, std::size_t samples) {
  std::vector<double> t(samples);
  if (capture.format == "mot" || capture.format == "sto") {
    for (const auto& ch : capture.analogs) {
      if (ascii_lower(ch.label) == "time" && ch.values.size() == samples && samples > 0) {
        for (std::size_t k = 0; k < samples; ++k) t[k] = ch.values[k] - ch.values[0];
        return t;
      }
    }
  }
  for (std::size_t k = 0; k < samples; ++k) t[k] = static_cast<double>(k) / capture.analog_rate_hz;
  return t;
}

// --- Which foot ------------------------------------------------------------------------------

// An event's kind ("foot strike" / "foot off") and side: from its label and context (EVENT
// group: "Foot Strike", "Left"), or from a header event's abbreviation, side letter first
// (c3d.org sample18: LHS, RIC = strikes, RFO, LTO = offs).
struct EventSide {
  std::string kind, side;
};
EventSide event_side(const Event& e) {
  const std::string label = ascii_lower(e.label);
  const std::string context = ascii_lower(e.context);
  if (!context.empty()) return {label, context};
  if (label.size() == 3 && (label[0] == 'l' || label[0] == 'r')) {
    const std::string what = label.substr(1);
    const std::string side = label[0] == 'l' ? kLeft : kRight;
    if (what == "hs" || what == "ic" || what == "fs") return {"foot strike", side};
    if (what == "to" || what == "fo") return {"foot off", side};
  }
  return {label, context};
}

// The nearest event `label` of either side within window_s of `t`.
std::optional<std::string> nearest_side(const Capture& capture, std::string_view label, double t,
                                        double window_s) {
  std::optional<std::string> best;
  double best_gap = window_s;
  for (const auto& e : capture.events) {
    const EventSide es = event_side(e);
    if (es.kind != label) continue;
    const std::string& side = es.side;
    if (side != kLeft && side != kRight) continue;
    const double gap = std::abs(e.time_s - t);
    if (gap <= best_gap) {
      best_gap = gap;
      best = side;
    }
  }
  return best;
}

// Labels bracket a contact when a Foot Strike is near its start; failing that, a Foot Off near its
// end, since labelled strikes can trail the plate onset by a frame or more (sub_labels.c3d).
std::optional<std::string> foot_from_events(const Capture& capture, const PlateContact& c,
                                            double window_s) {
  if (auto side = nearest_side(capture, "foot strike", c.start_s, window_s)) return side;
  if (!c.complete) return std::nullopt;
  return nearest_side(capture, "foot off", c.end_s, window_s);
}

// Labels tried per side, heel first: the heel is what lands on the plate. Ankle and toe markers
// stand in when a lab's heel markers are absent or never valid (sub_labels.c3d).
const std::array<std::array<std::vector<std::string>, 2>, 3>& foot_marker_labels() {
  static const std::array<std::array<std::vector<std::string>, 2>, 3> kLabels = {{
      {{{"lhee", "lcal", "l.heel", "lheel", "l_heel", "leftheel"},
        {"rhee", "rcal", "r.heel", "rheel", "r_heel", "rightheel"}}},
      {{{"lank", "llmal", "lmmal", "l.ankle", "lankle", "leftankle"},
        {"rank", "rlmal", "rmmal", "r.ankle", "rankle", "rightankle"}}},
      {{{"ltoe", "lmt2", "lmt1", "l.toe.tip", "ltoe_tip", "lefttoe"},
        {"rtoe", "rmt2", "rmt1", "r.toe.tip", "rtoe_tip", "righttoe"}}},
  }};
  return kLabels;
}

std::string strip_prefix(const std::string& label) {
  const auto colon = label.rfind(':');
  return ascii_lower(colon == std::string::npos ? label : label.substr(colon + 1));
}

struct FrameRange {
  std::size_t first = 0, last = 0;  // inclusive
  std::size_t size() const { return last - first + 1; }
};

// A marker counts for a contact when it is valid in at least half the contact's frames.
const Trajectory* foot_marker(const Capture& capture, const std::vector<std::string>& labels,
                              FrameRange frames) {
  for (const auto& wanted : labels) {
    for (const auto& m : capture.markers) {
      if (strip_prefix(m.label) != wanted || m.frames() <= frames.last) continue;
      std::size_t valid = 0;
      for (std::size_t f = frames.first; f <= frames.last; ++f) valid += m.valid(f) ? 1 : 0;
      if (2 * valid >= frames.size()) return &m;
    }
  }
  return nullptr;
}

struct Axes {
  int up, a, b;  // vertical and the two horizontal coordinates
};

Axes axes_of(UpAxis up) {
  switch (up) {
    case UpAxis::kX:
      return {0, 1, 2};
    case UpAxis::kY:
      return {1, 2, 0};
    case UpAxis::kZ:
      break;
  }
  return {2, 0, 1};
}

// Even-odd rule on the plate's corner polygon, in the horizontal plane.
bool over_plate(const ForcePlate& plate, Axes ax, float pa, float pb) {
  const std::size_t n = plate.corners.size() / 3;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const float ia = plate.corners[3 * i + ax.a], ib = plate.corners[3 * i + ax.b];
    const float ja = plate.corners[3 * j + ax.a], jb = plate.corners[3 * j + ax.b];
    if ((ib > pb) != (jb > pb) && pa < (ja - ia) * (pb - ib) / (jb - ib) + ia) inside = !inside;
  }
  return inside;
}

struct FootEvidence {
  double over_fraction = 0.0;  // of the marker's valid frames, how many lie over the plate
  double mean_height = 0.0;
};

FootEvidence evidence(const Trajectory& m, const ForcePlate& plate, Axes ax, FrameRange frames) {
  FootEvidence e;
  std::size_t valid = 0, over = 0;
  for (std::size_t f = frames.first; f <= frames.last; ++f) {
    if (!m.valid(f)) continue;
    ++valid;
    e.mean_height += m.xyz[3 * f + ax.up];
    if (plate.corners.size() >= 9 &&
        over_plate(plate, ax, m.xyz[3 * f + ax.a], m.xyz[3 * f + ax.b]))
      ++over;
  }
  e.mean_height /= static_cast<double>(valid);
  e.over_fraction = static_cast<double>(over) / static_cast<double>(valid);
  return e;
}

// The foot standing on the plate: the one whose marker is over the plate for clearly more of the
// contact; when the plate outline does not separate them (corners missing or in another frame,
// walking2.c3d), the foot whose marker is lower, since the stance foot is on the ground.
void foot_from_markers(const Capture& capture, const ForcePlate& plate, PlateContact& contact) {
  if (capture.rate_hz <= 0 || capture.frames == 0) return;
  const double first = std::ceil(contact.start_s * capture.rate_hz - 1e-9);
  const double last = std::floor(contact.end_s * capture.rate_hz + 1e-9);
  if (last < 0 || first > last) return;
  const FrameRange frames{static_cast<std::size_t>(std::max(first, 0.0)),
                          std::min(static_cast<std::size_t>(last), capture.frames - 1)};
  if (frames.first > frames.last) return;
  const Axes ax = axes_of(capture.up);
  const auto decide = [&](const Trajectory& left, const Trajectory& right, const std::string& how) {
    const FootEvidence l = evidence(left, plate, ax, frames);
    const FootEvidence r = evidence(right, plate, ax, frames);
    if (std::abs(l.over_fraction - r.over_fraction) >= 0.5) {
      contact.foot = l.over_fraction > r.over_fraction ? kLeft : kRight;
      contact.foot_rule = "markers over plate" + how;
    } else {
      contact.foot = l.mean_height < r.mean_height ? kLeft : kRight;
      contact.foot_rule = "lowest heel" + how;
    }
  };
  bool named = false;
  for (const auto& kind : foot_marker_labels()) {
    if (foot_marker(capture, kind[0], frames) || foot_marker(capture, kind[1], frames)) {
      named = true;
    }
  }
  if (!named) {
    // Labels of other protocols (or none): the marker-set rules say which markers are the feet;
    // each foot's back marker stands for its heel.
    auto match = match_marker_set(capture);
    if (!match.ok() || match->left_back < 0 || match->right_back < 0) return;
    const Trajectory& left = capture.markers[static_cast<std::size_t>(match->left_back)];
    const Trajectory& right = capture.markers[static_cast<std::size_t>(match->right_back)];
    const auto seen = [&](const Trajectory& m) {
      std::size_t valid = 0;
      for (std::size_t f = frames.first; f <= frames.last && f < m.frames(); ++f) {
        valid += m.valid(f) ? 1 : 0;
      }
      return 2 * valid >= frames.size();
    };
    if (seen(left) && seen(right)) decide(left, right, " (marker set " + match->preset + ")");
    return;
  }
  for (const auto& kind : foot_marker_labels()) {
    const Trajectory* left = foot_marker(capture, kind[0], frames);
    const Trajectory* right = foot_marker(capture, kind[1], frames);
    if (!left && !right) continue;
    if (!left || !right) {  // one side seen: only its being over the plate can decide
      const FootEvidence e = evidence(left ? *left : *right, plate, ax, frames);
      if (e.over_fraction >= 0.5) {
        contact.foot = left ? kLeft : kRight;
        contact.foot_rule = "markers over plate";
      }
      return;
    }
    const FootEvidence l = evidence(*left, plate, ax, frames);
    const FootEvidence r = evidence(*right, plate, ax, frames);
    if (std::abs(l.over_fraction - r.over_fraction) >= 0.5) {
      contact.foot = l.over_fraction > r.over_fraction ? kLeft : kRight;
      contact.foot_rule = "markers over plate";
    } else {
      contact.foot = l.mean_height < r.mean_height ? kLeft : kRight;
      contact.foot_rule = "lowest heel";
    }
    return;
  }
}

// --- Loaded runs -------------------------------------------------------------------------------

void contacts_of_plate(const Capture& capture, int plate_index, const PlateContactSettings& s,
                       std::vector<PlateContact>& out) {
  const ForcePlate& plate = capture.force_plates[plate_index];
  std::vector<float> summed;  // type 3: the four vertical sensors
  for (int ch : plate.vertical_sum_channels) {
    if (ch < 0 || static_cast<std::size_t>(ch) >= capture.analogs.size()) return;
    const std::vector<float>& v = capture.analogs[static_cast<std::size_t>(ch)].values;
    if (summed.empty()) summed.assign(v.size(), 0.0f);
    if (v.size() != summed.size()) return;
    for (std::size_t k = 0; k < v.size(); ++k) summed[k] += v[k];
  }
  if (summed.empty() &&
      (plate.vertical_channel < 0 ||
       static_cast<std::size_t>(plate.vertical_channel) >= capture.analogs.size()))
    return;
  const std::vector<float>& fz =
      summed.empty() ? capture.analogs[plate.vertical_channel].values : summed;
  if (fz.empty() || !(capture.analog_rate_hz > 0)) return;
  const double baseline = plate_baseline(fz, s.threshold_n);
  const std::vector<double> t = sample_times(capture, fz.size());
  const std::size_t n = fz.size();
  // Compare sample counts, not time spans: a run of k samples lasts k sample periods.
  const double min_samples = s.min_duration_s * capture.analog_rate_hz - 1e-9;
  auto loaded = [&](std::size_t k) { return std::abs(fz[k] - baseline) > s.threshold_n; };
  for (std::size_t k = 0; k < n;) {
    if (!loaded(k)) {
      ++k;
      continue;
    }
    const std::size_t begin = k;
    double peak = 0.0;
    for (; k < n && loaded(k); ++k) peak = std::max(peak, std::abs(fz[k] - baseline));
    if (static_cast<double>(k - begin) < min_samples) continue;
    PlateContact c;
    c.plate = plate_index;
    c.start_s = t[begin];
    c.end_s = t[k - 1];
    c.complete = begin > 0 && k < n;
    c.baseline_n = baseline;
    c.peak_n = peak;
    out.push_back(c);
  }
}

}  // namespace

double plate_baseline(const std::vector<float>& vertical_force, double threshold_n) {
  std::vector<float> v;
  v.reserve(vertical_force.size());
  for (float x : vertical_force) {
    if (!std::isnan(x)) v.push_back(x);
  }
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double median = median_of_sorted(v, 0, v.size());
  const auto near_lo = std::lower_bound(v.begin(), v.end(), median - threshold_n);
  const auto near_hi = std::upper_bound(v.begin(), v.end(), median + threshold_n);
  if (2 * static_cast<std::size_t>(near_hi - near_lo) >= v.size()) return median;
  std::size_t best_begin = 0, best_end = 0;
  for (std::size_t i = 0, j = 0; i < v.size(); ++i) {
    while (j < v.size() && v[j] <= v[i] + threshold_n) ++j;
    if (j - i > best_end - best_begin) {
      best_begin = i;
      best_end = j;
    }
  }
  return median_of_sorted(v, best_begin, best_end);
}

std::vector<PlateContact> plate_contacts(const Capture& capture,
                                         const PlateContactSettings& settings) {
  std::vector<PlateContact> out;
  for (std::size_t p = 0; p < capture.force_plates.size(); ++p) {
    const std::size_t before = out.size();
    contacts_of_plate(capture, static_cast<int>(p), settings, out);
    for (std::size_t i = before; i < out.size(); ++i) {
      PlateContact& c = out[i];
      if (settings.use_events) {
        if (auto side = foot_from_events(capture, c, settings.event_window_s)) {
          c.foot = *side;
          c.foot_rule = "events";
          continue;
        }
      }
      foot_from_markers(capture, capture.force_plates[p], c);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PlateContact& a, const PlateContact& b) {
    return a.start_s < b.start_s;
  });
  return out;
}

}  // namespace holostep::io
