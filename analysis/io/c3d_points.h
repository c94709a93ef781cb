// Decoding of the 3D point words of every frame: four words per point (x, y, z, residual word),
// int16 times POINT:SCALE or float, in the file's byte order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/c3d_layout.h"
#include "analysis/io/capture.h"
#include "analysis/io/read_error.h"
#include "analysis/io/writers.h"

namespace holostep::io::c3d {

// Where point j of the file goes: its trajectory (label already set; nullptr = skip the point)
// and the factor from file units to the stored unit (metres per unit for markers, 1 for computed
// points).
struct PointTarget {
  Trajectory* trajectory = nullptr;
  float factor = 1.0f;
};

// Sizes every target for `layout.frames` frames (call once before decoding).
void size_c3d_points(const DataLayout& layout, const std::vector<PointTarget>& targets);

// Decodes frames [first, first + count) into xyz (NaN for invalid samples) and residual
// (factor * |scale| * residual byte; -1 when invalid) of every target. The residual word is split
// per the C3D spec in both storages: a float word is first converted to int16; negative =
// invalid, else high byte = camera mask, low byte = residual / |scale|. Coordinates of 9999999
// (Cortex's occlusion marker) are invalid too. A valid residual word with a NaN/inf coordinate is
// an error naming its byte: the file claims a sample it does not hold, and dropping it silently
// would hide corruption. Valid samples exactly at (0, 0, 0) are kept but counted into
// `*at_origin`: some systems (Phasespace) write lost markers so, with a valid residual word.
Result<bool> decode_c3d_points(const std::uint8_t* file, const DataLayout& layout,
                               C3dProcessor processor, const std::vector<PointTarget>& targets,
                               std::size_t first, std::size_t count, const std::string& path,
                               std::size_t* at_origin);

// The residual word of a float file as the spec's int16; NaN counts as invalid (-1) and values
// beyond int16 saturate.
inline int residual_word_from_float(float w) {
  if (!(w == w)) return -1;
  if (w >= 32767.0f) return 32767;
  if (w <= -32768.0f) return -32768;
  return static_cast<int>(w);  // truncation toward zero, as a C cast to int16
}

}  // namespace holostep::io::c3d
