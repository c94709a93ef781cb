// Analog channels of a C3D file: the samples that follow each frame's points, scaled with
// ANALOG:OFFSET, SCALE and GEN_SCALE.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/c3d_layout.h"
#include "analysis/io/c3d_parameters.h"
#include "analysis/io/capture.h"

namespace holostep::io::c3d {

// Labels, units and scaled values of every channel: value = (raw - offset) * scale * gen_scale in
// double. ANALOG:FORMAT "UNSIGNED" makes integer raw values and OFFSET unsigned. Missing
// per-channel entries default to offset 0 / scale 1 with a warning.
std::vector<AnalogChannel> decode_c3d_analog(const std::uint8_t* file, const DataLayout& layout,
                                             const Parameters& params,
                                             std::vector<std::string>& warnings);

}  // namespace holostep::io::c3d
