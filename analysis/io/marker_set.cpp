// Resolving a marker set against a capture's labels, and the automatic choice among presets.
#include "analysis/io/marker_set.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "analysis/io/ascii_case.h"
#include "analysis/io/marker_label_classifier.h"
#include "analysis/io/marker_position_rule.h"

namespace holostep::io {
namespace {

bool ends_with_json(const std::string& s) {
  return s.size() >= 5 && ascii_lower(s.substr(s.size() - 5)) == ".json";
}

std::size_t count_valid(const Trajectory& t) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < t.frames(); ++f) {
    n += t.valid(f) ? 1 : 0;
  }
  return n;
}

// Everything up to and including the last ':' is a subject (Vicon "Matt:") or rig ("mixamorig:")
// prefix.
struct MarkerName {
  std::string prefix;  // as written, e.g. "Matt:"
  std::string key;     // lower-case label without the prefix
  std::size_t valid_frames = 0;
};

// The capture's markers, and for each bare key the markers that carry it (in capture order): a
// set's labels are looked up, not compared with every marker (FunctionalWalk has 146).
struct MarkerIndex {
  std::vector<MarkerName> names;
  std::unordered_map<std::string, std::vector<std::size_t>> by_key;
};

MarkerIndex index_markers(const Capture& capture) {
  MarkerIndex index;
  std::vector<MarkerName>& names = index.names;
  names.reserve(capture.markers.size());
  for (const auto& m : capture.markers) {
    const auto colon = m.label.rfind(':');
    MarkerName n;
    n.prefix = colon == std::string::npos ? "" : m.label.substr(0, colon + 1);
    n.key = ascii_lower(colon == std::string::npos ? m.label : m.label.substr(colon + 1));
    n.valid_frames = count_valid(m);
    index.by_key[n.key].push_back(names.size());
    names.push_back(std::move(n));
  }
  return index;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) {
      out += ", ";
    }
    out += s;
  }
  return out;
}

std::vector<std::string> all_labels(const std::vector<MarkerSlot>& slots) {
  std::vector<std::string> out;
  for (const auto& s : slots) {
    out.insert(out.end(), s.labels.begin(), s.labels.end());
  }
  return out;
}

// One attempt: a set resolved with one prefix. `failure` is empty on success.
struct Attempt {
  MarkerMatch match;
  std::string failure;
  std::optional<ReadError> hard_error;  // require_all violations: not worth trying other prefixes
};

class Resolver {
 public:
  Resolver(const Capture& capture, const MarkerIndex& index, const MarkerSet& set,
           std::string prefix)
      : capture_(capture),
        names_(index.names),
        by_key_(index.by_key),
        set_(set),
        prefix_(std::move(prefix)) {}

  Attempt run() {
    Attempt a;
    a.match.preset = set_.name;
    a.match.prefix = prefix_;
    segment("left_foot", set_.left_foot, a.match.left_foot, a);
    segment("right_foot", set_.right_foot, a.match.right_foot, a);
    segment("pelvis", set_.pelvis, a.match.pelvis, a);
    segment("head", set_.head, a.match.head, a);
    if (a.hard_error) {
      return a;
    }
    if (set_.include_end_sites) {
      add_end_sites(a.match.left_foot);
      add_end_sites(a.match.right_foot);
      add_end_sites(a.match.head);
    }
    a.match.left_back = back_marker(a.match.left_foot, set_.left_back);
    a.match.right_back = back_marker(a.match.right_foot, set_.right_back);
    a.match.matched = a.match.left_foot.size() + a.match.right_foot.size() + a.match.pelvis.size() +
                      a.match.head.size();
    a.match.warnings = warnings_;

    std::vector<std::string> problems;
    check_count("left foot", a.match.left_foot, set_.left_foot, kMinFootMarkers, problems);
    check_count("right foot", a.match.right_foot, set_.right_foot, kMinFootMarkers, problems);
    check_count("pelvis", a.match.pelvis, set_.pelvis, kMinPelvisMarkers, problems);
    for (const auto& p : problems) {
      a.failure += (a.failure.empty() ? "" : "; ") + p;
    }
    return a;
  }

 private:
  // A label written with its own prefix ("Matt:LHEE") must match in full; a bare one matches
  // the marker's label after this attempt's prefix.
  // `l` is the label lower-cased (by the caller, once for all markers).
  bool matches_lower(std::size_t i, const std::string& l) const {
    if (l.find(':') != std::string::npos) {
      return ascii_lower(names_[i].prefix) + names_[i].key == l;
    }
    return names_[i].prefix == prefix_ && names_[i].key == l;
  }

  // Index of the first marker matching `label`, preferring one with valid samples; -1 if none.
  int find(const std::string& label) const {
    const std::string l = ascii_lower(label);
    int empty_one = -1;
    const bool bare = l.find(':') == std::string::npos;
    const auto hit = bare ? by_key_.find(l) : by_key_.end();
    if (bare && hit == by_key_.end()) return -1;
    // A bare label can only match markers with its key; a prefixed one is compared with all.
    const std::size_t candidates = bare ? hit->second.size() : names_.size();
    for (std::size_t c = 0; c < candidates; ++c) {
      const std::size_t i = bare ? hit->second[c] : c;
      if (!matches_lower(i, l)) {
        continue;
      }
      if (names_[i].valid_frames > 0) {
        return static_cast<int>(i);
      }
      if (empty_one < 0) {
        empty_one = static_cast<int>(i);
      }
    }
    return empty_one;
  }

  bool used(int idx) const { return std::find(used_.begin(), used_.end(), idx) != used_.end(); }

  void segment(const char* what, const std::vector<MarkerSlot>& slots, std::vector<int>& out,
               Attempt& a) {
    for (std::size_t s = 0; s < slots.size(); ++s) {
      bool any_present = false;
      for (const auto& label : slots[s].labels) {
        const int idx = find(label);
        if (idx < 0) {
          continue;
        }
        any_present = true;
        if (used(idx)) {
          continue;
        }
        if (names_[idx].valid_frames == 0) {
          warnings_.push_back("dropped " + capture_.markers[idx].label + ": valid in 0 of " +
                              std::to_string(capture_.markers[idx].frames()) + " frames");
          continue;
        }
        out.push_back(idx);
        used_.push_back(idx);
        break;
      }
      if (!any_present && set_.require_all && !a.hard_error) {
        a.hard_error =
            ReadError{set_.source, std::string(what) + "[" + std::to_string(s) + "]",
                      "label '" + join(slots[s].labels) + "' is not in " + capture_.source_path};
      }
    }
  }

  // Skeleton captures: the end site under a foot or head joint is the toe tip or head top.
  void add_end_sites(std::vector<int>& indices) {
    if (!capture_.skeleton) {
      return;
    }
    const Skeleton& sk = *capture_.skeleton;
    const std::vector<int> joints = indices;
    for (int idx : joints) {
      const auto& name = capture_.markers[idx].label;
      const auto j = std::find(sk.joint_names.begin(), sk.joint_names.end(), name);
      if (j == sk.joint_names.end()) {
        continue;
      }
      const int parent = static_cast<int>(j - sk.joint_names.begin());
      for (std::size_t k = 0; k < sk.joints() && k < sk.parents.size(); ++k) {
        if (sk.parents[k] != parent) {
          continue;
        }
        const auto& child = sk.joint_names[k];
        if (std::find(sk.end_sites.begin(), sk.end_sites.end(), child) == sk.end_sites.end()) {
          continue;
        }
        for (std::size_t m = 0; m < capture_.markers.size(); ++m) {
          const int mi = static_cast<int>(m);
          if (capture_.markers[m].label == child && names_[m].valid_frames > 0 && !used(mi)) {
            indices.push_back(mi);
            used_.push_back(mi);
            break;
          }
        }
      }
    }
  }

  int back_marker(const std::vector<int>& foot, const std::vector<std::string>& back) const {
    for (const auto& label : back) {
      const std::string l = ascii_lower(label);
      for (int idx : foot) {
        if (matches_lower(static_cast<std::size_t>(idx), l)) {
          return idx;
        }
      }
    }
    return -1;
  }

  void check_count(const char* what, const std::vector<int>& got,
                   const std::vector<MarkerSlot>& slots, std::size_t need,
                   std::vector<std::string>& problems) const {
    if (got.size() >= need) {
      return;
    }
    std::string found = got.empty() ? "none" : join(marker_labels(capture_, got));
    std::string looked = "looked for " + join(all_labels(slots));
    if (!prefix_.empty()) {
      looked += " after prefix " + prefix_;
    }
    problems.push_back(std::string(what) + " has " + std::to_string(got.size()) +
                       " usable marker(s) (" + found + "), needs " + std::to_string(need) + " (" +
                       looked + ")");
  }

  const Capture& capture_;
  const std::vector<MarkerName>& names_;
  const std::unordered_map<std::string, std::vector<std::size_t>>& by_key_;
  const MarkerSet& set_;
  std::string prefix_;
  std::vector<int> used_;
  std::vector<std::string> warnings_;
};

std::vector<std::string> distinct_prefixes(const std::vector<MarkerName>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (std::find(out.begin(), out.end(), n.prefix) == out.end()) {
      out.push_back(n.prefix);
    }
  }
  if (out.empty()) {
    out.push_back("");
  }
  return out;
}

// The best prefix for one set: the successful attempt with the most markers, else the failed one
// that came closest (its reason is the most useful to report).
Attempt best_attempt(const Capture& capture, const MarkerIndex& index, const MarkerSet& set) {
  std::optional<Attempt> best_ok, best_failed;
  for (const auto& prefix : distinct_prefixes(index.names)) {
    Attempt a = Resolver(capture, index, set, prefix).run();
    if (a.hard_error) {
      continue;
    }
    auto& slot = a.failure.empty() ? best_ok : best_failed;
    if (!slot || a.match.matched > slot->match.matched) {
      slot = std::move(a);
    }
  }
  if (best_ok) {
    return *best_ok;
  }
  if (best_failed) {
    return *best_failed;
  }
  // Every prefix broke require_all: report it for the unprefixed labels (what the user wrote).
  return Resolver(capture, index, set, "").run();
}

// "preset vicon-pig (LHEE, LTOE, LANK)" for each segment of a preset's match.
void set_preset_rules(const Capture& capture, MarkerMatch& m) {
  const auto rule = [&](const std::vector<int>& idx) {
    if (idx.empty()) return std::string("none");
    std::string labels;
    for (const auto& l : marker_labels(capture, idx)) labels += (labels.empty() ? "" : ", ") + l;
    return "preset " + m.preset + " (" + labels + ")";
  };
  m.rules = {rule(m.left_foot), rule(m.right_foot), rule(m.pelvis), rule(m.head)};
}

Result<MarkerMatch> finish(const Capture& capture, Attempt a) {
  if (a.hard_error) {
    return *a.hard_error;
  }
  if (!a.failure.empty()) {
    return ReadError{capture.source_path, "", "marker set '" + a.match.preset + "': " + a.failure};
  }
  set_preset_rules(capture, a.match);
  return std::move(a.match);
}

// The pelvis markers the label rule names, with their sides: the position rule tells the feet
// apart by them.
std::vector<NamedPelvisMarker> named_pelvis(const Capture& capture) {
  std::vector<NamedPelvisMarker> out;
  for (std::size_t i = 0; i < capture.markers.size(); ++i) {
    const LabelClass k = classify_marker_label(capture.markers[i].label);
    if (segment_of(k.landmark) != BodySegment::kPelvis) continue;
    if (count_valid(capture.markers[i]) == 0) continue;
    out.push_back({static_cast<int>(i), k.side});
  }
  return out;
}

}  // namespace

Result<MarkerMatch> apply_marker_set(const Capture& capture, const MarkerSet& set) {
  const auto names = index_markers(capture);
  return finish(capture, best_attempt(capture, names, set));
}

Result<MarkerMatch> match_marker_set(const Capture& capture,
                                     const std::string& preset_or_json_path) {
  if (preset_or_json_path.empty() || preset_or_json_path == "auto") {
    const auto names = index_markers(capture);
    std::optional<MarkerMatch> best;
    std::vector<std::string> reasons;
    for (const auto& preset : marker_presets()) {
      Attempt a = best_attempt(capture, names, preset);
      if (!a.failure.empty()) {
        // Only presets that found something explain why they were not chosen.
        if (a.match.matched > 0) {
          reasons.push_back(preset.name + ": " + a.failure);
        }
        continue;
      }
      if (!best || a.match.matched > best->matched) {
        best = std::move(a.match);
      }
    }
    if (best) {
      set_preset_rules(capture, *best);
      return *best;
    }
    // Labels of other protocols: side and landmark tokens; then, where names say nothing, the
    // feet by position.
    auto by_labels = match_markers_by_labels(capture);
    if (by_labels) return by_labels;
    auto by_position = match_markers_by_position(capture, named_pelvis(capture));
    if (by_position) return by_position;
    std::string reason = "no marker-set preset fits the " + std::to_string(capture.markers.size()) +
                         " marker labels";
    for (std::size_t i = 0; i < reasons.size(); ++i) {
      reason += (i == 0 ? " [" : " | ") + reasons[i];
    }
    if (!reasons.empty()) {
      reason += "]";
    }
    reason += "; " + by_labels.error().reason + "; " + by_position.error().reason;
    reason += "; pass --markers with a preset (" + marker_preset_names() + ") or a JSON file";
    return ReadError{capture.source_path, "", reason};
  }
  if (preset_or_json_path == "labels") return match_markers_by_labels(capture);
  if (preset_or_json_path == "position") {
    return match_markers_by_position(capture, named_pelvis(capture));
  }
  if (ends_with_json(preset_or_json_path)) {
    auto set = load_marker_set_json(preset_or_json_path);
    if (!set) {
      return set.error();
    }
    return apply_marker_set(capture, *set);
  }
  if (const MarkerSet* preset = find_marker_preset(preset_or_json_path)) {
    return apply_marker_set(capture, *preset);
  }
  return ReadError{preset_or_json_path, "",
                   "unknown marker set: expected auto, labels, position, one of " +
                       marker_preset_names() + ", or a path ending in .json"};
}

std::vector<std::string> marker_labels(const Capture& capture, const std::vector<int>& indices) {
  std::vector<std::string> out;
  out.reserve(indices.size());
  for (int i : indices) {
    if (i >= 0 && static_cast<std::size_t>(i) < capture.markers.size()) {
      out.push_back(capture.markers[i].label);
    }
  }
  return out;
}

namespace {

// `wanted` holds lower-case labels, sorted. True when `label`, or its part after a subject
// prefix, is one of them; the key is folded character by character as it is compared (a reader
// asks once per point, 146 times on FunctionalWalk: no string per question).
bool wanted_label(const std::vector<std::string>& wanted, const std::string& label) {
  const auto before = [](std::string_view a, std::string_view b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto ca = static_cast<unsigned char>(ascii_lower(a[i]));
      const auto cb = static_cast<unsigned char>(ascii_lower(b[i]));
      if (ca != cb) return ca < cb;
    }
    return a.size() < b.size();
  };
  const auto known = [&](std::string_view key) {
    const auto it =
        std::lower_bound(wanted.begin(), wanted.end(), key,
                         [&](const std::string& w, std::string_view k) { return before(w, k); });
    return it != wanted.end() && !before(key, *it);
  };
  const std::size_t colon = label.rfind(':');
  return known(label) ||
         (colon != std::string::npos && known(std::string_view(label).substr(colon + 1)));
}

// Whether the label rule may use `label` (a foot landmark with a side, a pelvis landmark, a head
// landmark when `with_head`).
bool classified_label(const std::string& label, bool with_head) {
  const LabelClass k = classify_marker_label(label);
  switch (segment_of(k.landmark)) {
    case BodySegment::kFoot:
      return k.side != LabelSide::kNone;
    case BodySegment::kPelvis:
      return true;
    case BodySegment::kHead:
      return with_head;
    case BodySegment::kNone:
      break;
  }
  return false;
}

// Whether some preset finds its minimum counts among `keys` (labels after their subject prefix,
// lower case), valid samples aside.
bool some_preset_fits(const std::vector<std::string>& keys) {
  const auto present = [&](const std::string& label) {
    const std::string l = ascii_lower(label);
    const auto colon = l.rfind(':');
    return std::find(keys.begin(), keys.end(),
                     colon == std::string::npos ? l : l.substr(colon + 1)) != keys.end();
  };
  const auto slots_found = [&](const std::vector<MarkerSlot>& slots) {
    std::size_t n = 0;
    for (const MarkerSlot& slot : slots) {
      n += std::any_of(slot.labels.begin(), slot.labels.end(), present) ? 1 : 0;
    }
    return n;
  };
  return std::any_of(marker_presets().begin(), marker_presets().end(), [&](const MarkerSet& p) {
    return slots_found(p.left_foot) >= kMinFootMarkers &&
           slots_found(p.right_foot) >= kMinFootMarkers &&
           slots_found(p.pelvis) >= kMinPelvisMarkers;
  });
}

// Whether the label rule finds its minimum counts among `labels`, valid samples aside.
bool labels_fit(const std::vector<std::string>& labels) {
  std::size_t left = 0, right = 0, pelvis = 0;
  for (const std::string& label : labels) {
    const LabelClass k = classify_marker_label(label);
    const BodySegment seg = segment_of(k.landmark);
    if (seg == BodySegment::kFoot && k.side == LabelSide::kLeft) ++left;
    if (seg == BodySegment::kFoot && k.side == LabelSide::kRight) ++right;
    if (seg == BodySegment::kPelvis) ++pelvis;
  }
  return left >= kMinFootMarkers && right >= kMinFootMarkers && pelvis >= kMinPelvisMarkers;
}

}  // namespace

LabelFilter marker_set_label_filter(const std::string& preset_or_json_path, bool with_head) {
  const bool automatic = preset_or_json_path.empty() || preset_or_json_path == "auto";
  if (preset_or_json_path == "position") return {};  // every point
  if (preset_or_json_path == "labels") {
    return LabelFilter(
        [with_head](const std::string& label) { return classified_label(label, with_head); });
  }
  std::vector<const MarkerSet*> sets;
  std::optional<MarkerSet> loaded;
  if (automatic) {
    for (const auto& preset : marker_presets()) sets.push_back(&preset);
  } else if (const MarkerSet* preset = find_marker_preset(preset_or_json_path)) {
    sets.push_back(preset);
  } else if (auto json = load_marker_set_json(preset_or_json_path); json.ok()) {
    loaded = std::move(json.value());
    sets.push_back(&*loaded);
  } else {
    return {};
  }
  std::vector<std::string> wanted;
  for (const MarkerSet* set : sets) {
    for (const auto* group : {&set->left_foot, &set->right_foot, &set->pelvis, &set->head}) {
      if (group == &set->head && !with_head) continue;
      for (const MarkerSlot& slot : *group) {
        for (const std::string& label : slot.labels) wanted.push_back(ascii_lower(label));
      }
    }
  }
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  LabelFilter::PerLabel per_label = [wanted = std::move(wanted)](const std::string& label) {
    return wanted_label(wanted, label);
  };
  if (!automatic) return LabelFilter(std::move(per_label));
  // "auto" follows match_marker_set's order: presets, labels, position.
  LabelFilter::PerFile per_file = [per_label, with_head](const std::vector<std::string>& labels) {
    std::vector<char> keep(labels.size(), 0);
    for (std::size_t i = 0; i < labels.size(); ++i) keep[i] = per_label(labels[i]) ? 1 : 0;
    std::vector<std::string> keys;
    keys.reserve(labels.size());
    for (const std::string& l : labels) {
      const std::string lower = ascii_lower(l);
      const auto colon = lower.rfind(':');
      keys.push_back(colon == std::string::npos ? lower : lower.substr(colon + 1));
    }
    if (some_preset_fits(keys)) return keep;
    if (labels_fit(labels)) {
      for (std::size_t i = 0; i < labels.size(); ++i) {
        if (classified_label(labels[i], with_head)) keep[i] = 1;
      }
      return keep;
    }
    return std::vector<char>(labels.size(), 1);
  };
  return LabelFilter::whole_file(std::move(per_label), std::move(per_file));
}

}  // namespace holostep::io
