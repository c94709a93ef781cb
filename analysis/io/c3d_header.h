// The 512-byte C3D header block: a copy of the key parameters plus the optional header events.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/io/writers.h"

namespace holostep::io::c3d {

constexpr std::size_t kBlockBytes = 512;
constexpr std::uint8_t kMagic = 0x50;

struct HeaderEvent {
  std::string label;  // up to 4 characters
  float time_s = 0;   // as stored
  bool displayed = false;
};

struct Header {
  std::size_t parameter_block = 0;     // 1-based block of the parameter section
  std::uint16_t points = 0;            // word 2
  std::uint16_t analog_words = 0;      // word 3: analog samples per 3D frame, all channels
  std::uint16_t first_frame = 0;       // word 4
  std::uint16_t last_frame = 0;        // word 5
  std::uint16_t max_gap = 0;           // word 6
  float scale = 0;                     // words 7-8: < 0 means float storage
  std::uint16_t data_start = 0;        // word 9: 1-based block
  std::uint16_t analog_per_frame = 0;  // word 10: analog samples per channel per 3D frame
  float rate = 0;                      // words 11-12
  std::vector<HeaderEvent> events;     // words 150-234 when present
};

// Where the parameter section starts and which processor wrote the file: both come before any
// multi-byte value can be decoded. `file` must hold at least the header block.
struct Preamble {
  std::size_t parameter_offset = 0;  // byte offset of the parameter section
  C3dProcessor processor = C3dProcessor::kIntel;
};
Result<Preamble> read_c3d_preamble(const std::uint8_t* file, std::size_t size,
                                   const std::string& path);

Header decode_c3d_header(const std::uint8_t* file, C3dProcessor processor);

// Encodes `header` (events ignored) into the first 512 bytes of `out`.
void encode_c3d_header(const Header& header, C3dProcessor processor, std::uint8_t* out);

}  // namespace holostep::io::c3d
