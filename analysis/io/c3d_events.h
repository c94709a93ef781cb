// Events of a C3D file: the EVENT group, or the header's event table when the group has none.
#pragma once

#include <string>
#include <vector>

#include "analysis/io/c3d_header.h"
#include "analysis/io/c3d_layout.h"
#include "analysis/io/c3d_parameters.h"
#include "analysis/io/capture.h"

namespace holostep::io::c3d {

// EVENT:TIMES holds (minutes, seconds) pairs, time = 60 * T0 + T1, counted from capture frame 1
// (so frame = t * rate + 1). Event::time_s counts from the file's first frame instead:
// time_s = t - (first_frame - 1) / rate. EVENT:USED = 0, or no EVENT group, gives no events.
std::vector<Event> read_c3d_events(const Parameters& params, const Header& header,
                                   const DataLayout& layout, std::vector<std::string>& warnings);

}  // namespace holostep::io::c3d
