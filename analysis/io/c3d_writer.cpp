// write_c3d: Capture → C3D in any of the six basic variants (Intel/DEC/MIPS × float/int16).
// Layout: header block, parameter section from block 2, data right after it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "analysis/io/atomic_file.h"
#include "analysis/io/c3d_byte_order.h"
#include "analysis/io/c3d_header.h"
#include "analysis/io/c3d_parameter_writer.h"
#include "analysis/io/writers.h"

namespace holostep::io {
namespace {

using c3d::Codec;

struct PointSource {
  const Trajectory* t;
  float factor;  // Capture unit to file unit: 1000 for markers (m → mm), 1 for computed points
};

struct AnalogSource {
  const std::vector<float>* values;
  float scale;  // integer storage: value per count
};

bool valid_sample(const PointSource& s, std::size_t f) {
  const float* p = s.t->xyz.data() + 3 * f;
  if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) return false;
  return s.t->residual.empty() || s.t->residual[f] >= 0;
}

std::int16_t to_count(float v, float scale) {
  const float c = std::nearbyint(v / scale);
  return static_cast<std::int16_t>(std::clamp(c, -32768.0f, 32767.0f));
}

// Encodes frames [first, end) into `out` (frame `first` at out[0]).
template <C3dProcessor P, bool kFloat>
void encode_frames(std::uint8_t* out, std::size_t first, std::size_t end, std::size_t frame_bytes,
                   const std::vector<PointSource>& points, float scale, std::size_t spf,
                   const std::vector<AnalogSource>& analogs) {
  using C = Codec<P>;
  constexpr std::size_t W = kFloat ? 4 : 2;
  const float abs_scale = std::abs(scale);
  for (std::size_t f = first; f < end; ++f) {
    std::uint8_t* q = out + (f - first) * frame_bytes;
    for (const auto& s : points) {
      const bool valid = valid_sample(s, f);
      float xyz[3] = {0, 0, 0};
      int word = -1;
      if (valid) {
        for (int k = 0; k < 3; ++k) xyz[k] = s.t->xyz[3 * f + k] * s.factor;
        const float r = s.t->residual.empty() ? 0.0f : s.t->residual[f] * s.factor / abs_scale;
        word = static_cast<int>(std::clamp(std::nearbyint(r), 0.0f, 255.0f));
      }
      for (std::size_t k = 0; k < 3; ++k) {
        if constexpr (kFloat) {
          C::put_f32(q + 4 * k, xyz[k]);
        } else {
          C::put_u16(q + 2 * k, static_cast<std::uint16_t>(to_count(xyz[k], scale)));
        }
      }
      if constexpr (kFloat) {
        C::put_f32(q + 12, static_cast<float>(word));
      } else {
        C::put_u16(q + 6, static_cast<std::uint16_t>(word));
      }
      q += 4 * W;
    }
    for (std::size_t s = 0; s < spf; ++s) {
      for (const auto& a : analogs) {
        const float v = (*a.values)[f * spf + s];
        if constexpr (kFloat) {
          C::put_f32(q, v);
        } else {
          C::put_u16(q, static_cast<std::uint16_t>(std::isnan(v) ? 0 : to_count(v, a.scale)));
        }
        q += W;
      }
    }
  }
}

template <C3dProcessor P>
void encode_storage(bool is_float, std::uint8_t* out, std::size_t first, std::size_t end,
                    std::size_t frame_bytes, const std::vector<PointSource>& points, float scale,
                    std::size_t spf, const std::vector<AnalogSource>& analogs) {
  if (is_float) {
    encode_frames<P, true>(out, first, end, frame_bytes, points, scale, spf, analogs);
  } else {
    encode_frames<P, false>(out, first, end, frame_bytes, points, scale, spf, analogs);
  }
}

// C3D char parameters hold at most 255 entries each: LABELS, LABELS2, LABELS3, ...
void add_label_series(c3d::ParameterWriter& w, const std::string& group, const std::string& name,
                      const std::vector<std::string>& labels) {
  for (std::size_t start = 0, k = 1; start < labels.size() || k == 1; start += 255, ++k) {
    const std::size_t end = std::min(labels.size(), start + 255);
    std::vector<std::string> part(labels.begin() + static_cast<long>(start),
                                  labels.begin() + static_cast<long>(end));
    w.add_strings(group, k == 1 ? name : name + std::to_string(k), part);
    if (end == labels.size()) break;
  }
}

const char* kind_list(const std::string& kind) {
  if (kind == "angle") return "ANGLES";
  if (kind == "force") return "FORCES";
  if (kind == "moment") return "MOMENTS";
  if (kind == "power") return "POWERS";
  if (kind == "reaction") return "REACTIONS";
  return "SCALARS";  // any other computed kind: at least kept apart from the markers
}

std::vector<int> split_frame_number(std::uint64_t frame) {
  // Low word, high word; read back as low + 65536 * high (see c3d_layout.cpp).
  return {static_cast<int>(frame & 0xFFFFu), static_cast<int>((frame >> 16) & 0xFFFFu)};
}

struct Plan {
  const std::vector<PointSource>& points;
  float stored_scale;  // POINT:SCALE as written: negative for float storage
  bool is_float;
  const std::vector<AnalogSource>& analogs;
};

std::vector<std::uint8_t> encode_parameters(const Capture& cap, const Plan& plan,
                                            const C3dWriteOptions& options, int data_start) {
  c3d::ParameterWriter w(options.processor);
  const std::size_t frames = cap.frames;
  const bool long_frames = frames >= 65535;
  const std::uint64_t first = static_cast<std::uint64_t>(std::max(cap.first_frame, 0L));
  const std::uint64_t last = first + (frames > 0 ? frames - 1 : 0);
  std::vector<std::string> labels;
  for (const auto& s : plan.points) labels.push_back(s.t->label);
  w.add_int16("POINT", "USED", {static_cast<int>(plan.points.size())});
  w.add_float("POINT", "SCALE", {plan.stored_scale});
  w.add_float("POINT", "RATE", {static_cast<float>(cap.rate_hz)});
  w.add_int16("POINT", "DATA_START", {data_start});
  // 65535 tells readers to look for POINT:LONG_FRAMES and the TRIAL fields (c3d.org's reading
  // rules); an integer FRAMES keeps older readers working, which a float FRAMES would not.
  w.add_int16("POINT", "FRAMES", {static_cast<int>(long_frames ? 65535 : frames)});
  if (long_frames) w.add_float("POINT", "LONG_FRAMES", {static_cast<float>(frames)});
  add_label_series(w, "POINT", "LABELS", labels);
  if (options.point_units) w.add_string("POINT", "UNITS", "mm");
  if (options.screen_axes) {
    w.add_string("POINT", "X_SCREEN", cap.up == UpAxis::kX ? "+Y" : "+X");
    w.add_string("POINT", "Y_SCREEN",
                 cap.up == UpAxis::kX   ? "+X"
                 : cap.up == UpAxis::kY ? "+Y"
                                        : "+Z");
  }
  for (const char* list : {"ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "REACTIONS"}) {
    std::vector<std::string> members;
    for (const auto& c : cap.computed) {
      if (std::strcmp(kind_list(c.kind), list) == 0) members.push_back(c.label);
    }
    if (!members.empty()) add_label_series(w, "POINT", list, members);
  }
  if (long_frames || last > 65535) {
    w.add_int16("TRIAL", "ACTUAL_START_FIELD", split_frame_number(first), {2});
    w.add_int16("TRIAL", "ACTUAL_END_FIELD", split_frame_number(last), {2});
    w.add_float("TRIAL", "CAMERA_RATE", {static_cast<float>(cap.rate_hz)});
  }
  // Events: EVENT:TIMES counts from capture frame 1, as (minutes, seconds).
  const double t0 = (static_cast<double>(first) - 1.0) / cap.rate_hz;  // first may be 0
  w.add_int16("EVENT", "USED", {static_cast<int>(cap.events.size())});
  if (!cap.events.empty()) {
    std::vector<std::string> ev_labels, ev_contexts;
    std::vector<float> times;
    for (const auto& e : cap.events) {
      ev_labels.push_back(e.label);
      ev_contexts.push_back(e.context);
      const double t = e.time_s + t0;
      const double minutes = std::floor(t / 60.0);
      times.push_back(static_cast<float>(minutes));
      times.push_back(static_cast<float>(t - 60.0 * minutes));
    }
    w.add_strings("EVENT", "CONTEXTS", ev_contexts);
    w.add_strings("EVENT", "LABELS", ev_labels);
    w.add_float("EVENT", "TIMES", times, {2, static_cast<int>(cap.events.size())});
  }
  if (!cap.analogs.empty()) {
    std::vector<std::string> a_labels, a_units;
    std::vector<float> a_scale;
    for (std::size_t c = 0; c < cap.analogs.size(); ++c) {
      a_labels.push_back(cap.analogs[c].label);
      a_units.push_back(cap.analogs[c].unit);
      a_scale.push_back(plan.is_float ? 1.0f : plan.analogs[c].scale);
    }
    const int n = static_cast<int>(cap.analogs.size());
    w.add_int16("ANALOG", "USED", {n});
    w.add_strings("ANALOG", "LABELS", a_labels);
    w.add_strings("ANALOG", "UNITS", a_units);
    w.add_float("ANALOG", "RATE", {static_cast<float>(cap.analog_rate_hz)});
    w.add_float("ANALOG", "GEN_SCALE", {1.0f});
    w.add_float("ANALOG", "SCALE", a_scale, {n});
    w.add_int16("ANALOG", "OFFSET", std::vector<int>(cap.analogs.size(), 0), {n});
    w.add_string("ANALOG", "FORMAT", "SIGNED");
    w.add_int16("ANALOG", "BITS", {16});
  }
  if (!cap.force_plates.empty()) {
    const int n = static_cast<int>(cap.force_plates.size());
    std::size_t per_plate = 1;
    for (const auto& p : cap.force_plates) per_plate = std::max(per_plate, p.channels.size());
    std::vector<int> types, channels;
    std::vector<float> corners, origin;
    for (const auto& p : cap.force_plates) {
      types.push_back(p.type);
      for (std::size_t k = 0; k < per_plate; ++k) {
        channels.push_back(k < p.channels.size() && p.channels[k] >= 0 ? p.channels[k] + 1 : 0);
      }
      for (std::size_t k = 0; k < 12; ++k) {
        corners.push_back(k < p.corners.size() ? p.corners[k] * 1000.0f : 0.0f);
      }
      for (std::size_t k = 0; k < 3; ++k)
        origin.push_back(k < p.origin.size() ? p.origin[k] : 0.0f);
    }
    w.add_int16("FORCE_PLATFORM", "USED", {n});
    w.add_int16("FORCE_PLATFORM", "TYPE", types, {n});
    w.add_int16("FORCE_PLATFORM", "CHANNEL", channels, {static_cast<int>(per_plate), n});
    w.add_float("FORCE_PLATFORM", "CORNERS", corners, {3, 4, n});
    w.add_float("FORCE_PLATFORM", "ORIGIN", origin, {3, n});
  }
  return w.encode();
}

}  // namespace

Result<bool> write_c3d(const Capture& cap, const std::string& path,
                       const C3dWriteOptions& options) {
  auto fail = [&](const std::string& reason) -> Result<bool> {
    return ReadError{path, "", reason};
  };
  if (!std::isfinite(cap.rate_hz) || cap.rate_hz <= 0) {
    return fail("cannot write C3D: rate " + std::to_string(cap.rate_hz) + " Hz is not positive");
  }
  const std::size_t frames = cap.frames;
  if (frames > 0xFFFFFFFFull) return fail("cannot write C3D: more than 2^32 - 1 frames");

  // Points: markers (m → mm) then computed points (as they are).
  std::vector<PointSource> points;
  for (const auto& m : cap.markers) points.push_back({&m, 1000.0f});
  for (const auto& c : cap.computed) points.push_back({&c, 1.0f});
  if (points.size() > 65535) return fail("cannot write C3D: more than 65535 points");
  float max_abs = 0;
  for (const auto& s : points) {
    if (s.t->xyz.size() != 3 * frames ||
        (!s.t->residual.empty() && s.t->residual.size() != frames)) {
      return fail("cannot write C3D: trajectory '" + s.t->label + "' has " +
                  std::to_string(s.t->xyz.size() / 3) + " frames, the capture " +
                  std::to_string(frames));
    }
    if (s.t->label.size() > 255) return fail("cannot write C3D: label longer than 255 characters");
    for (std::size_t f = 0; f < frames; ++f) {
      if (!valid_sample(s, f)) continue;
      for (int k = 0; k < 3; ++k) {
        const float v = s.t->xyz[3 * f + k] * s.factor;
        if (!std::isfinite(v)) {
          return fail("cannot write C3D: trajectory '" + s.t->label + "' frame " +
                      std::to_string(f) + " has an infinite coordinate");
        }
        max_abs = std::max(max_abs, std::abs(v));
      }
    }
  }
  const bool is_float = options.storage == C3dStorage::kFloat;
  float scale = options.point_scale > 0 ? static_cast<float>(options.point_scale)
                                        : (max_abs > 0 ? max_abs / 32000.0f : 1.0f);
  if (!is_float && max_abs / scale > 32767.0f) {
    return fail("cannot write C3D: point_scale " + std::to_string(scale) +
                " is too small for coordinates up to " + std::to_string(max_abs) + " mm");
  }

  // Analog channels: the same whole number of samples per 3D frame for all.
  std::size_t spf = 0;
  std::vector<AnalogSource> analogs;
  if (!cap.analogs.empty()) {
    const double ratio = cap.analog_rate_hz / cap.rate_hz;
    spf = static_cast<std::size_t>(std::lround(ratio));
    if (!(ratio >= 1) || std::abs(ratio - static_cast<double>(spf)) > 1e-6) {
      return fail("cannot write C3D: analog rate " + std::to_string(cap.analog_rate_hz) +
                  " Hz is not a whole multiple of the point rate");
    }
    if (cap.analogs.size() > 255) return fail("cannot write C3D: more than 255 analog channels");
    if (cap.analogs.size() * spf > 65535) {
      return fail("cannot write C3D: more than 65535 analog samples per frame");
    }
    for (const auto& a : cap.analogs) {
      if (a.values.size() != frames * spf) {
        return fail("cannot write C3D: analog channel '" + a.label + "' has " +
                    std::to_string(a.values.size()) + " samples, expected " +
                    std::to_string(frames * spf));
      }
      float amax = 0;
      for (float v : a.values) {
        if (std::isinf(v))
          return fail("cannot write C3D: analog channel '" + a.label + "' is infinite");
        if (!std::isnan(v)) amax = std::max(amax, std::abs(v));
      }
      analogs.push_back({&a.values, amax > 0 ? amax / 32000.0f : 1.0f});
    }
  }
  if (cap.events.size() > 255) return fail("cannot write C3D: more than 255 events");

  // Parameter section. Its size does not depend on POINT:DATA_START, so encode once to size it
  // and again with the real data start.
  Plan plan{points, is_float ? -scale : scale, is_float, analogs};
  auto section = encode_parameters(cap, plan, options, 1);
  if (section.empty()) return fail("cannot write C3D: parameter section exceeds 255 blocks");
  const std::size_t data_block = 2 + section.size() / c3d::kBlockBytes;
  section = encode_parameters(cap, plan, options, static_cast<int>(data_block));

  // Header: frame range capped at 65535 (the TRIAL fields carry the real one).
  const std::uint64_t first = static_cast<std::uint64_t>(std::max(cap.first_frame, 0L));
  const std::uint64_t last = first + (frames > 0 ? frames - 1 : 0);
  c3d::Header h;
  h.parameter_block = 2;
  h.points = static_cast<std::uint16_t>(points.size());
  h.analog_words = static_cast<std::uint16_t>(analogs.size() * spf);
  h.first_frame = static_cast<std::uint16_t>(std::min<std::uint64_t>(first, 65535));
  h.last_frame = static_cast<std::uint16_t>(std::min<std::uint64_t>(last, 65535));
  h.scale = plan.stored_scale;
  h.data_start = static_cast<std::uint16_t>(data_block);
  h.analog_per_frame = static_cast<std::uint16_t>(spf);
  h.rate = static_cast<float>(cap.rate_hz);

  const std::size_t word = is_float ? 4 : 2;
  const std::size_t frame_bytes = points.size() * 4 * word + analogs.size() * spf * word;
  const std::size_t data_offset = (data_block - 1) * c3d::kBlockBytes;
  const std::size_t data_bytes = frames * frame_bytes;
  // Streamed in stretches of ~8 MB: a large take is never held twice in memory.
  std::vector<std::uint8_t> head(data_offset, 0);
  c3d::encode_c3d_header(h, options.processor, head.data());
  std::memcpy(head.data() + c3d::kBlockBytes, section.data(), section.size());
  const std::size_t chunk =
      std::max<std::size_t>(1, (std::size_t{8} << 20) / std::max<std::size_t>(frame_bytes, 1));
  auto fill = [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(head.data()),
              static_cast<std::streamsize>(head.size()));
    std::vector<std::uint8_t> buf(std::min(chunk, frames) * frame_bytes);
    for (std::size_t f0 = 0; f0 < frames && out; f0 += chunk) {
      const std::size_t end = std::min(frames, f0 + chunk);
      switch (options.processor) {
        case C3dProcessor::kIntel:
          encode_storage<C3dProcessor::kIntel>(is_float, buf.data(), f0, end, frame_bytes, points,
                                               plan.stored_scale, spf, analogs);
          break;
        case C3dProcessor::kDec:
          encode_storage<C3dProcessor::kDec>(is_float, buf.data(), f0, end, frame_bytes, points,
                                             plan.stored_scale, spf, analogs);
          break;
        case C3dProcessor::kMips:
          encode_storage<C3dProcessor::kMips>(is_float, buf.data(), f0, end, frame_bytes, points,
                                              plan.stored_scale, spf, analogs);
          break;
      }
      out.write(reinterpret_cast<const char*>(buf.data()),
                static_cast<std::streamsize>((end - f0) * frame_bytes));
    }
    // Pad the data to whole blocks, as the format expects.
    const std::size_t tail = (c3d::kBlockBytes - data_bytes % c3d::kBlockBytes) % c3d::kBlockBytes;
    const char zeros[c3d::kBlockBytes] = {};
    out.write(zeros, static_cast<std::streamsize>(tail));
    return static_cast<bool>(out);
  };
  return write_atomically(path, fill);
}

}  // namespace holostep::io
