// Contact phases around each seed stance. The seed's stance is the time the whole foot is fixed in
// position and heading; a force plate also counts heel-only contact before foot-flat and toe-only
// contact after heel rise. So around each stance, the contact runs from the first moment some
// point of the foot (a marker or joint) comes to rest near its lowest height (foot strike) to the
// last moment one still is (foot off). Gait labs measure these; the runtime times heel strike
// and toe off from them.
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/take.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

// Per-frame "some point of this foot is low and slower than the strike (resp. off) speed" flags.
struct ContactFlags {
  std::vector<unsigned char> strike, off;
};
ContactFlags foot_contact_flags(const Segment& foot, const GroundAxes& axes, double rate_hz,
                                const ContactSettings& settings);

// Fills contact_start_s / contact_end_s of every stance (stances of one foot must not overlap),
// and appends foot_strike / foot_off events.
void detect_contacts(const BodyMarkers& body, const ContactSettings& settings,
                     std::vector<Stance>& stances, std::vector<TakeEvent>& events);

}  // namespace holostep::stance
