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

// How raw words become values: value = (raw - offset) * factor, factor = SCALE * GEN_SCALE, in
// double. ANALOG:FORMAT "UNSIGNED" makes integer raw values and OFFSET unsigned.
struct AnalogScaling {
  bool unsigned_raw = false;
  std::vector<double> offset;
  std::vector<double> factor;
};

// Labels and units of every channel, values sized for all frames, and their scaling. Missing
// per-channel entries default to offset 0 / scale 1 with a warning.
std::vector<AnalogChannel> prepare_c3d_analog(const DataLayout& layout, const Parameters& params,
                                              AnalogScaling& scaling,
                                              std::vector<std::string>& warnings);

// Decodes the analog samples of frames [first, first + count) into `channels`.
void decode_c3d_analog(const std::uint8_t* file, const DataLayout& layout, C3dProcessor processor,
                       const AnalogScaling& scaling, std::size_t first, std::size_t count,
                       std::vector<AnalogChannel>& channels);

}  // namespace holostep::io::c3d
