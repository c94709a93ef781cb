#include "analysis/io/c3d_header.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "analysis/io/c3d_byte_order.h"

namespace holostep::io::c3d {
namespace {

// Byte offset of 1-based 16-bit header word n.
constexpr std::size_t word(std::size_t n) { return 2 * (n - 1); }
constexpr std::uint16_t kEventKey = 12345;
constexpr std::size_t kMaxHeaderEvents = 18;

}  // namespace

Result<Preamble> read_c3d_preamble(const std::uint8_t* file, std::size_t size,
                                   const std::string& path) {
  if (size < kBlockBytes) {
    return ReadError{path, "byte " + std::to_string(size),
                     "truncated header: a C3D file needs a 512-byte header, file has " +
                         std::to_string(size) + " bytes"};
  }
  if (file[1] != kMagic) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", file[1]);
    return ReadError{
        path, "byte 1",
        std::string("wrong magic byte ") + buf + " (a C3D header has 0x50): not a C3D file"};
  }
  if (file[0] == 0) {
    return ReadError{path, "byte 0", "parameter section pointer is 0 (blocks are numbered from 1)"};
  }
  Preamble pre;
  pre.parameter_offset = (static_cast<std::size_t>(file[0]) - 1) * kBlockBytes;
  if (pre.parameter_offset + 4 > size) {
    return ReadError{path, "byte 0",
                     "parameter section pointer (block " + std::to_string(file[0]) + ", byte " +
                         std::to_string(pre.parameter_offset) +
                         ") is beyond the end of the file (" + std::to_string(size) + " bytes)"};
  }
  const std::uint8_t proc = file[pre.parameter_offset + 3];
  switch (proc) {
    case kProcessorIntel:
      pre.processor = C3dProcessor::kIntel;
      break;
    case kProcessorDec:
      pre.processor = C3dProcessor::kDec;
      break;
    case kProcessorMips:
      pre.processor = C3dProcessor::kMips;
      break;
    default:
      return ReadError{path, "byte " + std::to_string(pre.parameter_offset + 3),
                       "unknown processor type " + std::to_string(proc) +
                           " (expected 84 Intel, 85 DEC or 86 MIPS)"};
  }
  return pre;
}

Header decode_c3d_header(const std::uint8_t* file, C3dProcessor proc) {
  Header h;
  h.parameter_block = file[0];
  h.points = read_u16(file + word(2), proc);
  h.analog_words = read_u16(file + word(3), proc);
  h.first_frame = read_u16(file + word(4), proc);
  h.last_frame = read_u16(file + word(5), proc);
  h.max_gap = read_u16(file + word(6), proc);
  h.scale = read_f32(file + word(7), proc);
  h.data_start = read_u16(file + word(9), proc);
  h.analog_per_frame = read_u16(file + word(10), proc);
  h.rate = read_f32(file + word(11), proc);
  if (read_u16(file + word(150), proc) == kEventKey) {
    const std::size_t n = std::min<std::size_t>(read_u16(file + word(151), proc), kMaxHeaderEvents);
    for (std::size_t i = 0; i < n; ++i) {
      HeaderEvent e;
      e.time_s = read_f32(file + word(153) + 4 * i, proc);
      e.displayed = file[word(189) + i] != 0;
      const char* label = reinterpret_cast<const char*>(file + word(199) + 4 * i);
      std::size_t len = 4;
      while (len > 0 && (label[len - 1] == ' ' || label[len - 1] == '\0')) --len;
      e.label.assign(label, len);
      h.events.push_back(e);
    }
  }
  return h;
}

void encode_c3d_header(const Header& h, C3dProcessor proc, std::uint8_t* out) {
  std::memset(out, 0, kBlockBytes);
  out[0] = static_cast<std::uint8_t>(h.parameter_block);
  out[1] = kMagic;
  write_u16(out + word(2), h.points, proc);
  write_u16(out + word(3), h.analog_words, proc);
  write_u16(out + word(4), h.first_frame, proc);
  write_u16(out + word(5), h.last_frame, proc);
  write_u16(out + word(6), h.max_gap, proc);
  write_f32(out + word(7), h.scale, proc);
  write_u16(out + word(9), h.data_start, proc);
  write_u16(out + word(10), h.analog_per_frame, proc);
  write_f32(out + word(11), h.rate, proc);
}

}  // namespace holostep::io::c3d
