// Marker placement on a simple rigid-segment body driven by the two foot states and the pelvis.
// Each foot's markers are rigid in the foot frame, placed so that their ground centroid is the
// foot's ground pose and "back marker -> mean of the others" points along its heading: the
// registration of the stance analysis then measures exactly the truth pose in stance.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/synth/step_motion.h"
#include "analysis/synth/step_script.h"

namespace holostep::synth {

enum class MarkerLayout {
  kPhasespace19,  // the seed study's 19 markers M000..M018 (4 per foot, legs, pelvis, trunk, head)
  kPlugInGait,    // Vicon Plug-in Gait subset: LHEE LTOE LANK RHEE RTOE RANK LASI RASI LPSI RPSI
  // A BTS (CAMARC / Davis) gait set with no head: l met, l mall, r met, r mall, l asis, r asis,
  // sacrum, as in the vendor corpus's sample28_dynamic.c3d.
  kBtsGait,
};
const char* to_string(MarkerLayout layout);
std::optional<MarkerLayout> parse_layout(
    const std::string& name);  // "phasespace19", "plug-in-gait", "bts-gait"

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// Marker labels in capture order.
std::vector<std::string> marker_labels(MarkerLayout layout);
// Indices (into marker_labels) of the markers rigidly attached to a foot.
std::vector<std::size_t> foot_marker_indices(MarkerLayout layout, Foot foot);
// Indices of the pelvis markers (their ground centroid is the truth pelvis position).
std::vector<std::size_t> pelvis_marker_indices(MarkerLayout layout);
// Height of the highest head marker for a body of `body_height_m` (0 when the layout has none).
double head_top_m(MarkerLayout layout, double body_height_m);

// World positions (metres, Z up) of every marker of `layout` for one body state; `out` is
// resized to the marker count.
void place_markers(MarkerLayout layout, const BodyState& body, double body_height_m,
                   std::vector<Vec3>& out);

}  // namespace holostep::synth
