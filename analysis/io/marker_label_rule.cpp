// The label rule of the marker-set choice (marker_set.h, match_markers_by_labels): feet, pelvis
// and head from the side and landmark tokens of each label (marker_label_classifier.h).
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/marker_label_classifier.h"
#include "analysis/io/marker_position_rule.h"
#include "analysis/io/marker_set.h"

namespace holostep::io {
namespace {

bool any_valid(const Trajectory& t) {
  for (std::size_t f = 0; f < t.frames(); ++f) {
    if (t.valid(f)) return true;
  }
  return false;
}

std::string prefix_of(const std::string& label) {
  const auto colon = label.rfind(':');
  return colon == std::string::npos ? "" : label.substr(0, colon + 1);
}

struct Classified {
  int index;
  LabelClass k;
};

// Heel first (the back of the foot), then toe, ankle, metatarsal, midfoot, other foot markers;
// capture order within a landmark.
void order_foot(std::vector<Classified>& foot) {
  std::stable_sort(foot.begin(), foot.end(), [](const Classified& a, const Classified& b) {
    return static_cast<int>(a.k.landmark) < static_cast<int>(b.k.landmark);
  });
}

std::string describe(const Capture& c, const std::vector<Classified>& items) {
  std::string out;
  for (const Classified& m : items) {
    out += out.empty() ? "" : ", ";
    out += c.markers[static_cast<std::size_t>(m.index)].label + ": ";
    if (!m.k.side_token.empty()) out += m.k.side_token + "+";
    out += m.k.landmark_token;
  }
  return out;
}

struct Attempt {
  MarkerMatch match;
  std::string failure;
};

Attempt attempt(const Capture& c, const std::string& prefix) {
  Attempt a;
  a.match.preset = "labels";
  a.match.prefix = prefix;
  std::vector<Classified> left, right, pelvis, head;
  for (std::size_t i = 0; i < c.markers.size(); ++i) {
    const Trajectory& t = c.markers[i];
    if (prefix_of(t.label) != prefix) continue;
    const LabelClass k = classify_marker_label(t.label);
    const BodySegment seg = segment_of(k.landmark);
    std::vector<Classified>* group = nullptr;
    if (seg == BodySegment::kFoot && k.side == LabelSide::kLeft) group = &left;
    if (seg == BodySegment::kFoot && k.side == LabelSide::kRight) group = &right;
    if (seg == BodySegment::kPelvis) group = &pelvis;
    if (seg == BodySegment::kHead) group = &head;
    if (group == nullptr) continue;
    if (!any_valid(t)) {
      a.match.warnings.push_back("dropped " + t.label + ": valid in 0 of " +
                                 std::to_string(t.frames()) + " frames");
      continue;
    }
    group->push_back({static_cast<int>(i), k});
  }
  order_foot(left);
  order_foot(right);
  const auto indices = [](const std::vector<Classified>& g) {
    std::vector<int> out;
    out.reserve(g.size());
    for (const Classified& m : g) out.push_back(m.index);
    return out;
  };
  const auto back = [](const std::vector<Classified>& foot) {
    for (const Landmark l : {Landmark::kHeel, Landmark::kAnkle}) {
      for (const Classified& m : foot) {
        if (m.k.landmark == l) return m.index;
      }
    }
    return -1;
  };
  a.match.left_foot = indices(left);
  a.match.right_foot = indices(right);
  a.match.pelvis = indices(pelvis);
  a.match.head = indices(head);
  a.match.left_back = back(left);
  a.match.right_back = back(right);
  // A foot of no named heel or ankle (foot triads): its back marker is the hindmost along the
  // direction the pelvis travels.
  for (auto [foot, out] :
       {std::pair{&left, &a.match.left_back}, std::pair{&right, &a.match.right_back}}) {
    if (*out >= 0 || foot->size() < kMinFootMarkers || pelvis.empty()) continue;
    *out = hindmost_by_travel(c, indices(*foot), indices(pelvis));
  }
  a.match.matched = left.size() + right.size() + pelvis.size() + head.size();
  const std::string how = "labels: side + landmark tokens (";
  const auto foot_rule = [&](const std::vector<Classified>& foot, int back_index) {
    if (foot.empty()) return std::string("none");
    std::string r = how + describe(c, foot) + ")";
    const bool named_back = std::any_of(foot.begin(), foot.end(), [](const Classified& m) {
      return m.k.landmark == Landmark::kHeel || m.k.landmark == Landmark::kAnkle;
    });
    if (!named_back && back_index >= 0)
      r += "; back marker: the hindmost along the pelvis's travel";
    return r;
  };
  a.match.rules.left_foot = foot_rule(left, a.match.left_back);
  a.match.rules.right_foot = foot_rule(right, a.match.right_back);
  a.match.rules.pelvis =
      pelvis.empty() ? "none" : "labels: pelvis landmark tokens (" + describe(c, pelvis) + ")";
  a.match.rules.head =
      head.empty() ? "none" : "labels: head landmark tokens (" + describe(c, head) + ")";
  std::vector<std::string> problems;
  if (left.size() < kMinFootMarkers) {
    problems.push_back("left foot has " + std::to_string(left.size()) +
                       " marker(s) whose labels name a left foot landmark, needs " +
                       std::to_string(kMinFootMarkers));
  }
  if (right.size() < kMinFootMarkers) {
    problems.push_back("right foot has " + std::to_string(right.size()) +
                       " marker(s) whose labels name a right foot landmark, needs " +
                       std::to_string(kMinFootMarkers));
  }
  if (pelvis.size() < kMinPelvisMarkers) {
    problems.push_back("no label names a pelvis landmark");
  }
  for (const auto& p : problems) a.failure += (a.failure.empty() ? "" : ", ") + p;
  return a;
}

}  // namespace

Result<MarkerMatch> match_markers_by_labels(const Capture& capture) {
  std::vector<std::string> prefixes;
  for (const auto& m : capture.markers) {
    const std::string p = prefix_of(m.label);
    if (std::find(prefixes.begin(), prefixes.end(), p) == prefixes.end()) prefixes.push_back(p);
  }
  if (prefixes.empty()) prefixes.push_back("");
  std::optional<Attempt> best_ok, best_failed;
  for (const std::string& p : prefixes) {
    Attempt a = attempt(capture, p);
    auto& slot = a.failure.empty() ? best_ok : best_failed;
    if (!slot || a.match.matched > slot->match.matched) slot = std::move(a);
  }
  if (best_ok) return std::move(best_ok->match);
  std::string why = "label rule: " + best_failed->failure;
  if (!best_failed->match.prefix.empty())
    why += " (after prefix " + best_failed->match.prefix + ")";
  return ReadError{capture.source_path, "", why};
}

}  // namespace holostep::io
