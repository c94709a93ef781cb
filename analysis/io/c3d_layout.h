// Where the 3D/analog data lies and how it is shaped: the parameters are the master record, the
// header a fallback copy. Every count is checked against what the file can hold.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/c3d_header.h"
#include "analysis/io/c3d_parameters.h"
#include "analysis/io/read_error.h"

namespace holostep::io::c3d {

struct DataLayout {
  std::size_t data_offset = 0;  // byte offset of frame 0
  std::size_t points = 0;
  std::size_t analog_channels = 0;
  std::size_t analog_per_frame = 0;  // samples per channel per 3D frame
  bool is_float = false;
  double scale = 0;             // POINT:SCALE as stored (negative for float storage)
  std::size_t word_bytes = 2;   // 2 (int16) or 4 (float)
  std::size_t frame_bytes = 0;  // one 3D frame with its analog samples
  std::size_t frames = 0;
  long first_frame = 1;
  double rate = 0;
  double analog_rate = 0;
};

Result<DataLayout> resolve_c3d_layout(const Header& header, const Parameters& params,
                                      std::size_t file_size, const std::string& path,
                                      std::vector<std::string>& warnings);

}  // namespace holostep::io::c3d
