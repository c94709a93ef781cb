// The MOTION section of a BVH file: frame count, frame time and one row of channel values per
// frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/io/text_scan.h"

namespace holostep::io::bvh {

struct Motion {
  std::size_t frames = 0;
  double frame_time_s = 0.0;
  std::size_t channels = 0;
  std::vector<double> values;  // frames * channels, row-major, file units and degrees
  double at(std::size_t frame, std::size_t channel) const {
    return values[frame * channels + channel];
  }
};

// Reads from the line after "MOTION" to the end of the file. `channels` is the HIERARCHY's total;
// every row must hold exactly that many numbers and the row count must equal "Frames:".
// `wanted` (one flag per channel; empty: all) names the channels to parse: the others are skipped
// as tokens (not checked as numbers) and read as 0.
Result<Motion> parse_motion(const std::string& path, text::LineCursor& cursor, std::size_t channels,
                            const std::vector<char>& wanted = {});

}  // namespace holostep::io::bvh
