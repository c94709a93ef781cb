// Force platforms described by the FORCE_PLATFORM group.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/c3d_parameters.h"
#include "analysis/io/capture.h"

namespace holostep::io::c3d {

// FORCE_PLATFORM:CHANNEL is 1-based in the file and 0-based in ForcePlate::channels; a channel
// beyond `analog_count` becomes -1 with a warning. CORNERS are scaled by `metres_per_unit`
// (POINT:UNITS); ORIGIN is kept as stored.
std::vector<ForcePlate> read_c3d_force_plates(const Parameters& params, std::size_t analog_count,
                                              float metres_per_unit,
                                              std::vector<std::string>& warnings);

}  // namespace holostep::io::c3d
