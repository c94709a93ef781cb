// Feet by position, for captures whose labels say nothing (P1..P45, *1..*40, Channel101...): the
// lowest markers, grouped into the two feet by how they move together, and told left from right
// relative to the pelvis. The last of the marker-set rules (presets, then label tokens, then this).
//
// 1. Markers valid in at least min_valid_fraction of the frames take part. The declared up axis
//    must be the one along which the markers spread furthest (median per frame), or heights mean
//    nothing.
// 2. Foot candidates: median height within foot_max_height_m of the lowest marker's.
// 3. Two candidates are on one foot when their distance varies little (std < same_foot_spread_m)
//    and stays short (max < same_foot_distance_m) over the frames both are seen; a group holds
//    markers that all pass with each other (complete linkage); the feet are the two largest
//    groups of at least two markers. Markers of the two feet part by a step length at every step,
//    so they never pass that test together in a walking or stepping take. (A low shank marker
//    that moves rigidly with its foot may join it.)
// 4. Left and right: with pelvis markers named by side (LASI/RASI...), by the side of the pelvis
//    each foot stays on. Otherwise forward (one direction for the take) comes from the feet when
//    each has a marker facing_min_rise_m above its others (an ankle or the back of the heel):
//    from it towards the foot's farthest marker (a toe), both feet summed and averaged over the
//    frames; else from the direction the body travels (at least min_travel_m, and across the
//    line between the feet, not along it). A take that turns by much has no one forward.
//    Left is up x forward, and the pelvis is the lowest group of non-foot markers above
//    pelvis_min_height_m whose centre stays within pelvis_max_offset_m of the midpoint of the
//    feet (sideways).
// 5. Each foot's back marker is its hindmost along forward.
#pragma once

#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/marker_label_classifier.h"
#include "analysis/io/marker_set.h"
#include "analysis/io/read_error.h"

namespace holostep::io {

struct PositionRuleSettings {
  double min_valid_fraction = 0.4;
  double foot_max_height_m = 0.15;
  double same_foot_spread_m = 0.03;
  double same_foot_distance_m = 0.35;
  double facing_min_rise_m = 0.02;  // a foot's highest marker above its others: it shows facing
  double min_travel_m = 0.3;
  double max_travel_cosine = 0.7071;  // |cos| between travel and the feet's axis: within 45 deg
                                      // of perpendicular
  double min_side_separation_m = 0.05;
  double pelvis_min_height_m = 0.35;
  double pelvis_max_offset_m = 0.10;
  double pelvis_same_segment_spread_m = 0.01;
  double pelvis_same_segment_distance_m = 0.40;
};

// A pelvis marker the label rule named, with its side when the label gives one.
struct NamedPelvisMarker {
  int index = -1;  // into Capture::markers
  LabelSide side = LabelSide::kNone;
};

// The feet (and, unless named, the pelvis) found by position, or why they could not be. The match
// is named "position" and says in MarkerMatch::rules how each segment was found.
Result<MarkerMatch> match_markers_by_position(const Capture& capture,
                                              const std::vector<NamedPelvisMarker>& named_pelvis,
                                              const PositionRuleSettings& settings = {});

// The marker of `foot` that lies furthest back along the direction `body` (its markers' mean)
// travels over the take: a back marker for a foot whose labels name no heel or ankle (foot
// triads). -1 when the body travels less than settings.min_travel_m.
int hindmost_by_travel(const Capture& capture, const std::vector<int>& foot,
                       const std::vector<int>& body, const PositionRuleSettings& settings = {});

}  // namespace holostep::io
