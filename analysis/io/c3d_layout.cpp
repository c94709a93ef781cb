#include "analysis/io/c3d_layout.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

namespace holostep::io::c3d {
namespace {

std::string at(std::size_t byte) { return "byte " + std::to_string(byte); }
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A count read from a parameter that may be int16 (read unsigned: POINT:USED and POINT:FRAMES were
// int16 once, uint16 now) or float. nullopt when absent; an error when not a usable count.
Result<std::optional<std::uint64_t>> count_param(const Parameters& params, const char* group,
                                                 const char* name, double max,
                                                 const std::string& path) {
  const Parameter* p = params.find(group, name);
  const auto v = params.number(group, name, /*unsigned_ints=*/true);
  if (p == nullptr || !v) return std::optional<std::uint64_t>{};
  if (!std::isfinite(*v) || *v < 0 || *v > max || *v != std::floor(*v)) {
    return ReadError{path, at(p->offset),
                     std::string("absurd count ") + group + ":" + name + " = " + num(*v)};
  }
  return std::optional<std::uint64_t>{static_cast<std::uint64_t>(*v)};
}

// TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD hold a 32-bit frame number as two uint16 words, low
// word first. We combine them as low + 65536 * high (BTK's reading): that is the only split that
// represents every 32-bit value once. c3d.org's text says "+ 65535 * high", which would make
// 65535 ambiguous (0/1 and 65535/0); we read it as a typo, and the writer follows the same rule.
std::optional<std::uint64_t> trial_field(const Parameters& params, const char* name) {
  const auto v = params.numbers("TRIAL", name, /*unsigned_ints=*/true);
  if (v.size() < 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || v[0] < 0 || v[1] < 0) {
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(v[0]) + 65536u * static_cast<std::uint64_t>(v[1]);
}

}  // namespace

Result<DataLayout> resolve_c3d_layout(const Header& header, const Parameters& params,
                                      std::size_t file_size, const std::string& path,
                                      std::vector<std::string>& warnings) {
  DataLayout L;

  // Points.
  auto used = count_param(params, "POINT", "USED", 65535, path);
  if (!used) return used.error();
  L.points = used.value() ? *used.value() : header.points;
  if (used.value() && *used.value() != header.points) {
    warnings.push_back("POINT:USED (" + std::to_string(L.points) + ") differs from the header (" +
                       std::to_string(header.points) + "); using POINT:USED");
  }

  // Storage: the sign of the scale factor.
  const auto pscale = params.number("POINT", "SCALE");
  L.scale = pscale ? *pscale : header.scale;
  if (!std::isfinite(L.scale) || (L.scale == 0 && L.points > 0)) {
    const Parameter* p = params.find("POINT", "SCALE");
    return ReadError{
        path, at(p ? p->offset : 12),
        "invalid POINT:SCALE " + num(L.scale) +
            " (its sign selects integer or float storage; must be finite and non-zero)"};
  }
  if (pscale && (header.scale < 0) != (*pscale < 0)) {
    warnings.push_back("header scale " + num(header.scale) + " and POINT:SCALE " + num(*pscale) +
                       " disagree on the storage format; using POINT:SCALE");
  }
  L.is_float = L.scale < 0;
  L.word_bytes = L.is_float ? 4 : 2;

  // Point rate.
  const auto prate = params.number("POINT", "RATE");
  L.rate = prate ? *prate : header.rate;
  if (prate && !(*prate > 0) && std::isfinite(header.rate) && header.rate > 0) {
    warnings.push_back("POINT:RATE is " + num(*prate) + "; using the header rate " +
                       num(header.rate) + " Hz");
    L.rate = header.rate;
  }
  if (!std::isfinite(L.rate) || L.rate <= 0) {
    const Parameter* p = params.find("POINT", "RATE");
    return ReadError{path, at(p ? p->offset : 20),
                     "invalid point rate " + num(L.rate) + " Hz (must be finite and positive)"};
  }

  // Analog channels and samples per 3D frame.
  auto aused = count_param(params, "ANALOG", "USED", 65535, path);
  if (!aused) return aused.error();
  if (aused.value()) {
    L.analog_channels = *aused.value();
  } else if (header.analog_per_frame > 0) {
    L.analog_channels = header.analog_words / header.analog_per_frame;
  }
  const auto arate = params.number("ANALOG", "RATE");
  if (arate && std::isfinite(*arate) && *arate > 0) {
    const double ratio = *arate / L.rate;
    if (!(ratio < 65536)) {
      return ReadError{
          path, at(params.find("ANALOG", "RATE")->offset),
          "absurd ANALOG:RATE " + num(*arate) + " Hz for a point rate of " + num(L.rate) + " Hz"};
    }
    L.analog_per_frame = static_cast<std::size_t>(std::lround(ratio));
    if (std::abs(ratio - static_cast<double>(L.analog_per_frame)) > 1e-3) {
      warnings.push_back("ANALOG:RATE " + num(*arate) +
                         " Hz is not a whole multiple of the point rate " + num(L.rate) +
                         " Hz; using " + std::to_string(L.analog_per_frame) + " samples per frame");
    }
    // The data holds whole samples per frame: that, not the stated rate, is the true rate.
    L.analog_rate = L.rate * static_cast<double>(L.analog_per_frame);
  } else {
    L.analog_per_frame = header.analog_per_frame;
    L.analog_rate = L.rate * static_cast<double>(L.analog_per_frame);
  }
  if (L.analog_channels == 0) L.analog_per_frame = 0;
  if (L.analog_channels > 0 && L.analog_per_frame == 0) {
    warnings.push_back("ANALOG:USED is " + std::to_string(L.analog_channels) +
                       " but there are no analog samples per frame; analog channels ignored");
    L.analog_channels = 0;
  }
  if (L.analog_channels * L.analog_per_frame != header.analog_words &&
      !(L.analog_channels == 0 && header.analog_per_frame == 0)) {
    warnings.push_back("header analog words per frame (" + std::to_string(header.analog_words) +
                       ") differ from ANALOG:USED x samples per frame (" +
                       std::to_string(L.analog_channels * L.analog_per_frame) + ")");
  }
  // Sizes are at most 65535 * 16 + 65535 * 65535 * 4 bytes: no overflow in 64 bits.
  const std::uint64_t frame_bytes =
      static_cast<std::uint64_t>(L.points) * 4 * L.word_bytes +
      static_cast<std::uint64_t>(L.analog_channels) * L.analog_per_frame * L.word_bytes;
  L.frame_bytes = static_cast<std::size_t>(frame_bytes);

  // Data start.
  auto pstart = count_param(params, "POINT", "DATA_START", 65535, path);
  if (!pstart) return pstart.error();
  std::uint64_t start_block = header.data_start;
  if (pstart.value() && *pstart.value() != 0) {
    if (*pstart.value() != header.data_start) {
      warnings.push_back("POINT:DATA_START (block " + std::to_string(*pstart.value()) +
                         ") differs from the header (block " + std::to_string(header.data_start) +
                         "); using POINT:DATA_START");
    }
    start_block = *pstart.value();
  }
  if (start_block == 0) {
    return ReadError{path, at(16), "data start is block 0 (blocks are numbered from 1)"};
  }
  const std::uint64_t data_offset = (start_block - 1) * kBlockBytes;
  if (data_offset > file_size) {  // == is fine: a take of 0 frames has no data
    const Parameter* p = params.find("POINT", "DATA_START");
    return ReadError{path, at(p && pstart.value() && *pstart.value() ? p->offset : 16),
                     "DATA_START (block " + std::to_string(start_block) + ", byte " +
                         std::to_string(data_offset) + ") is beyond the end of the file (" +
                         std::to_string(file_size) + " bytes)"};
  }
  L.data_offset = static_cast<std::size_t>(data_offset);
  const std::uint64_t available =
      frame_bytes ? (file_size - data_offset) / frame_bytes : 0;  // whole frames the data holds

  // Frame count: POINT:LONG_FRAMES, else POINT:FRAMES unless it is -1 or has wrapped past 65535
  // (then TRIAL's 32-bit fields, else every whole frame the data holds), else the header range.
  L.first_frame = header.first_frame;
  const auto trial_start = trial_field(params, "ACTUAL_START_FIELD");
  const auto trial_end = trial_field(params, "ACTUAL_END_FIELD");
  const bool trial_ok = trial_start && trial_end && *trial_end >= *trial_start;
  auto long_frames = count_param(params, "POINT", "LONG_FRAMES", 4294967295.0, path);
  if (!long_frames) return long_frames.error();
  auto point_frames = count_param(params, "POINT", "FRAMES", 4294967295.0, path);
  if (!point_frames) return point_frames.error();
  const Parameter* frames_param = params.find("POINT", "FRAMES");
  std::uint64_t frames = 0;
  const char* frames_source = "the header's frame range";
  if (long_frames.value()) {
    frames = *long_frames.value();
    frames_source = "POINT:LONG_FRAMES";
  } else if (point_frames.value() && *point_frames.value() != 65535 &&
             (frames_param->type == ParamType::kFloat ||
              available < *point_frames.value() + 65536)) {
    // A float POINT:FRAMES holds any count; an int16 one is believed unless the data holds
    // 65536 more frames than it says (a count that wrapped).
    frames = *point_frames.value();
    frames_source = "POINT:FRAMES";
  } else if (point_frames.value() || trial_ok) {
    if (trial_ok) {
      frames = *trial_end - *trial_start + 1;
      frames_source = "TRIAL:ACTUAL_START_FIELD/END_FIELD";
    } else {
      frames = available;
      warnings.push_back("POINT:FRAMES is " + std::to_string(*point_frames.value()) +
                         " (-1 or wrapped past 65535); read all " + std::to_string(available) +
                         " whole frames of the data section");
    }
  } else {
    frames = header.last_frame >= header.first_frame
                 ? static_cast<std::uint64_t>(header.last_frame) - header.first_frame + 1
                 : 0;
  }
  // Counts that disagree (PhoeniX's sample13_Dance: POINT:FRAMES 500, header range and data 499):
  // when the parameters claim more frames than the data holds but the header's range fits, the
  // file holds what the header says.
  const std::uint64_t header_frames =
      header.last_frame >= header.first_frame
          ? static_cast<std::uint64_t>(header.last_frame) - header.first_frame + 1
          : 0;
  if (frame_bytes > 0 && frames > available && header_frames > 0 && header_frames < frames &&
      header_frames <= available) {
    warnings.push_back(std::string(frames_source) + " says " + std::to_string(frames) +
                       " frames but the data section holds " + std::to_string(available) +
                       " whole frames; read the " + std::to_string(header_frames) +
                       " of the header's frame range (" + std::to_string(header.first_frame) + "-" +
                       std::to_string(header.last_frame) + ")");
    frames = header_frames;
  }
  if (trial_ok && *trial_end - *trial_start + 1 == frames) {
    L.first_frame = static_cast<long>(*trial_start);  // also right past 65535
  }
  if (frame_bytes > 0 && frames > available) {
    // In double: frames (< 2^32) times frame_bytes (< 2^35) can exceed 64 bits.
    const double need = static_cast<double>(frames) * static_cast<double>(frame_bytes);
    char need_text[32];
    std::snprintf(need_text, sizeof need_text, "%.0f", need);
    return ReadError{path, at(file_size),
                     "truncated data section: " + std::to_string(frames) + " frames of " +
                         std::to_string(frame_bytes) + " bytes from byte " +
                         std::to_string(data_offset) + " (" + std::to_string(L.points) +
                         " points, " + std::to_string(L.analog_channels * L.analog_per_frame) +
                         " analog samples per frame) need " + need_text +
                         " bytes, the file holds " + std::to_string(file_size - data_offset)};
  }
  L.frames = static_cast<std::size_t>(frames);
  return L;
}

}  // namespace holostep::io::c3d
