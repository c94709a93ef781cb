// Contact phases around each seed stance. The seed's stance is the time the whole foot is fixed in
// position and heading; a force plate also counts heel-only contact before foot-flat and toe-only
// contact after heel rise. So around each stance, the contact runs from the first moment some
// point of the foot (a marker, a joint, or the virtual heel below) has landed near its lowest
// height (foot strike) to the last moment one still rests there (foot off). Gait labs measure
// these; the runtime times heel strike and toe off from them.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/take.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

// A heel point rigidly attached to a foot that has no heel marker (only toe and ankle markers, a
// skeleton's ankle joint): without it the strike is seen only when the foot is already flat. It is
// carried by the back -> front marker axis and the vertical plane through it (pitch and yaw follow
// the foot; roll about that axis is ignored, which two markers cannot measure).
struct VirtualHeel {
  int back = -1;  // marker indices in the Segment; back < 0: no virtual heel
  int front = -1;
  double along_m = 0.0;  // offset from the back marker along the unit back -> front axis
  double up_m = 0.0;     // ... and along the unit axis perpendicular to it in the vertical plane
  bool present() const { return back >= 0; }
};

// True for the heel markers of the built-in marker sets (labels ending in HEE, HEEL or CAL after
// any "Subject:" prefix, case-insensitive: vicon-pig, opensim-gait2354, isb), and for the labels
// the marker-set label rule reads as a heel (io::classify_marker_label: G.Talon, L_FCC...).
bool is_heel_marker(const std::string& label);

// The virtual heel of `foot` from its pose during frames [first, last] (a seed stance: the foot is
// flat and fixed): at the height of the foot's lowest marker there (the Plug-in Gait heel marker is
// placed at the toe marker's height above the sole) and settings.virtual_heel_behind_m behind the
// back marker on the ground. Not present when the foot has a heel marker, or when its back and
// front markers are not both seen in the window.
VirtualHeel fit_virtual_heel(const Segment& foot, const GroundAxes& axes, std::size_t first,
                             std::size_t last, const ContactSettings& settings);

// Per-frame flags over the foot's points (markers and the virtual heel, when present):
// strike = some point is within low_height_m of its lowest height and has landed there (stopped
// descending or at rest); off = some point is within off_height_m of its lowest height and slower
// than off_speed_mps.
struct ContactFlags {
  std::vector<unsigned char> strike, off;
};
ContactFlags foot_contact_flags(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                const ContactSettings& settings, const VirtualHeel& heel = {});

// A foot point's lab x, y, z per frame (12 Hz smoothed where fully usable) and its lowest height.
using ContactCoords = std::array<std::vector<double>, 3>;
struct ContactPoint {
  ContactCoords c;
  double lowest = std::numeric_limits<double>::quiet_NaN();  // NaN: no height, no part
};
struct FootContactPoints {
  std::vector<ContactPoint> points;  // the foot's markers in Segment order, then the virtual heel
};

// The part of the contact layer that needs no stance (smoothing every marker of a foot: most of
// its cost), so it can run beside the stance detection.
FootContactPoints smooth_foot_points(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                     const ContactSettings& settings);
// Appends the virtual heel's track (from the smoothed back and front markers), when present.
void add_virtual_heel(const VirtualHeel& heel, const GroundAxes& axes, FootContactPoints& points);
struct PreparedContacts {
  std::array<FootContactPoints, 2> feet;  // left, right
};
PreparedContacts prepare_contacts(const BodyMarkers& body, const ContactSettings& settings);

// Fills contact_start_s / contact_end_s of every stance (stances of one foot must not overlap;
// frames index `body`), and appends foot_strike / foot_off events. Each foot's virtual heel is
// fitted on its longest stance.
void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     std::vector<Stance>& stances, std::vector<TakeEvent>& events);
// The same from points prepared beforehand (prepare_contacts of the same body and settings).
void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     PreparedContacts prepared, std::vector<Stance>& stances,
                     std::vector<TakeEvent>& events);

}  // namespace holostep::stance
