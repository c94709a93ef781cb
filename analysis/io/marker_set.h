// Marker sets: which labels of a capture make up each foot, the pelvis and the head, so the stance
// stages can work on any lab's layout. A preset names the labels of a known layout; matching finds
// them in a capture (case-insensitive, after a subject prefix such as "Matt:").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/label_filter.h"
#include "analysis/io/read_error.h"

namespace holostep::io {

// A foot needs two markers for a position and a heading on the ground (three give a rigid frame);
// the pelvis is the mean of whichever of its markers are present, so one is enough.
inline constexpr std::size_t kMinFootMarkers = 2;
inline constexpr std::size_t kMinPelvisMarkers = 1;

// One marker position in a set. Labels are alternatives in order of preference: the first one
// present (and valid in at least one frame) fills the slot, so one preset covers naming variants
// such as CMU's LeftAnkle and Mixamo's LeftFoot.
struct MarkerSlot {
  std::vector<std::string> labels;
};

struct MarkerSet {
  std::string name;
  std::vector<MarkerSlot> left_foot, right_foot, pelvis, head;
  // Labels that sit at the back of each foot, in order of preference: heading runs from the back
  // marker to the mean of the other foot markers.
  std::vector<std::string> left_back, right_back;
  // Skeleton presets: also take the end site below a matched foot or head joint (toe tip, head
  // top).
  bool include_end_sites = false;
  // Sets the user wrote (JSON): every listed label must exist in the capture, since a missing one
  // is more likely a typo than an absent marker.
  bool require_all = false;
  std::string source;  // file the set was loaded from; empty for presets
};

// How each segment of a match was found, for reports (`holostep inspect`): the rule and what it
// matched on, e.g. "preset vicon-pig (LHEE, LTOE, LANK)" or "labels: side + landmark tokens
// (L.Heel: l+heel, ...)".
struct SegmentRules {
  std::string left_foot, right_foot, pelvis, head;
};

// A marker set resolved against one capture.
struct MarkerMatch {
  std::string preset;  // MarkerSet::name
  // Indices into Capture::markers, in the set's slot order.
  std::vector<int> left_foot, right_foot, pelvis, head;
  int left_back = -1;  // index into Capture::markers of the back-of-foot marker, -1 if none
  int right_back = -1;
  std::string prefix;       // subject prefix that was stripped, e.g. "Matt:" (empty if none)
  std::size_t matched = 0;  // markers found over all segments: the auto choice's score
  std::vector<std::string> warnings;
  SegmentRules rules;
};

// The built-in presets, in the order the automatic choice breaks ties: phasespace-epfl,
// vicon-pig, opensim-gait2354, isb, bvh-skeleton, then the lower-body models of other labs
// (helen-hayes, qualisys-gait, qualisys-sports, visual3d-cast, opensim-gait2392, camarc).
const std::vector<MarkerSet>& marker_presets();
// nullptr when `name` is not a preset. "plug-in-gait" names vicon-pig (Vicon's Plug-in Gait).
const MarkerSet* find_marker_preset(const std::string& name);
// "phasespace-epfl, vicon-pig, ..." for messages and --help.
std::string marker_preset_names();

// Marker-set JSON (schema holostep.markerset/1, see docs/formats.md). Errors name the file, the
// place (line or key) and the reason.
Result<MarkerSet> parse_marker_set_json(const std::string& text, const std::string& source_name);
Result<MarkerSet> load_marker_set_json(const std::string& path);

// Resolves one set against `capture`: fails when a foot has fewer than kMinFootMarkers markers or
// the pelvis fewer than kMinPelvisMarkers, or (require_all) when a listed label is absent.
// Markers valid in no frame are dropped with a warning.
Result<MarkerMatch> apply_marker_set(const Capture& capture, const MarkerSet& set);

// "auto": scores every preset and keeps the one that satisfies the minimum counts with the most
// markers (ties go to the earlier preset). When none fits, the label rule (side and landmark
// tokens, marker_label_classifier.h), then the position rule (marker_position_rule.h) are tried.
// Otherwise a preset name, "labels" or "position" (one rule alone), or a path to a marker-set JSON
// file (recognised by a ".json" ending).
Result<MarkerMatch> match_marker_set(const Capture& capture,
                                     const std::string& preset_or_json_path = "auto");

// The label rule alone: each foot is the markers whose labels carry its side and a foot landmark,
// the pelvis those with a pelvis landmark, the head those with a head landmark; ordered heel, toe,
// ankle, metatarsal, midfoot, other foot markers; the back marker is the heel (else the ankle).
// Markers valid in no frame are dropped with a warning. The match is named "labels".
Result<MarkerMatch> match_markers_by_labels(const Capture& capture);

// The labels a file's marker set could use, so readers skip the points an analysis never reads.
// Asked per label: whether `preset_or_json_path` could match it (any preset's label for "auto").
// Given a file's labels (LabelFilter::select), "auto" keeps what the rules match would use: the
// preset labels when a preset can fit them, else also the labels the label rule classifies, else
// (when no label-based set can fit) every label, for the position rule. A JSON set that cannot be
// loaded keeps every label (matching then reports its error). Without `with_head` the head
// group's labels are left out.
LabelFilter marker_set_label_filter(const std::string& preset_or_json_path = "auto",
                                    bool with_head = true);

// Labels of `indices` in `capture.markers`, for reports.
std::vector<std::string> marker_labels(const Capture& capture, const std::vector<int>& indices);

}  // namespace holostep::io
