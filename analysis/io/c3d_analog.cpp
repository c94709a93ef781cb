#include "analysis/io/c3d_analog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/io/ascii_case.h"
#include "analysis/io/c3d_byte_order.h"

namespace holostep::io::c3d {
namespace {

template <C3dProcessor P>
void decode(const std::uint8_t* data, const DataLayout& L, const AnalogScaling& k,
            std::size_t first, std::size_t end, std::vector<AnalogChannel>& out) {
  using C = Codec<P>;
  const std::size_t n = out.size();
  const std::size_t spf = L.analog_per_frame;
  const std::size_t point_bytes = L.points * 4 * L.word_bytes;
  std::vector<float*> dst(n);
  for (std::size_t c = 0; c < n; ++c) dst[c] = out[c].values.data();
  for (std::size_t f = first; f < end; ++f) {
    const std::uint8_t* q = data + f * L.frame_bytes + point_bytes;
    for (std::size_t s = 0; s < spf; ++s) {
      const std::size_t i = f * spf + s;
      for (std::size_t c = 0; c < n; ++c, q += L.word_bytes) {
        double raw;
        if (L.is_float) {
          raw = C::f32(q);
        } else if (k.unsigned_raw) {
          raw = C::u16(q);
        } else {
          raw = static_cast<std::int16_t>(C::u16(q));
        }
        dst[c][i] = static_cast<float>((raw - k.offset[c]) * k.factor[c]);
      }
    }
  }
}

}  // namespace

std::vector<AnalogChannel> prepare_c3d_analog(const DataLayout& L, const Parameters& params,
                                              AnalogScaling& scaling,
                                              std::vector<std::string>& warnings) {
  const std::size_t n = L.analog_channels;
  std::vector<AnalogChannel> out(n);
  const auto labels = params.string_series("ANALOG", "LABELS");
  const auto units = params.string_series("ANALOG", "UNITS");
  const auto format = params.strings("ANALOG", "FORMAT");
  const bool unsigned_raw = !format.empty() && ascii_upper(format.front()) == "UNSIGNED";
  std::vector<double> offset = params.numbers("ANALOG", "OFFSET", unsigned_raw);
  std::vector<double> scale = params.numbers("ANALOG", "SCALE");
  const double gen_scale = params.number("ANALOG", "GEN_SCALE").value_or(1.0);
  if (offset.size() < n || scale.size() < n) {
    warnings.push_back("ANALOG:OFFSET/SCALE have fewer entries than the " + std::to_string(n) +
                       " channels; missing offsets read as 0, missing scales as 1");
  }
  offset.resize(std::max(offset.size(), n), 0.0);
  scale.resize(std::max(scale.size(), n), 1.0);
  std::vector<double> factor(n);
  for (std::size_t c = 0; c < n; ++c) {
    if (c < labels.size()) {
      out[c].label = labels[c];
    } else {
      char name[24];  // snprintf: GCC 12 gives a false -Wrestrict on "A" + std::string
      std::snprintf(name, sizeof name, "A%zu", c + 1);
      out[c].label = name;
    }
    out[c].unit = c < units.size() ? units[c] : "";
    out[c].values.resize(L.frames * L.analog_per_frame);
    factor[c] = scale[c] * gen_scale;
  }
  if (labels.size() < n && n > 0) {
    warnings.push_back("ANALOG:LABELS has " + std::to_string(labels.size()) + " of " +
                       std::to_string(n) + " labels; the rest are named A<n>");
  }
  scaling.unsigned_raw = unsigned_raw;
  scaling.offset = std::move(offset);
  scaling.factor = std::move(factor);
  return out;
}

void decode_c3d_analog(const std::uint8_t* file, const DataLayout& L, C3dProcessor processor,
                       const AnalogScaling& scaling, std::size_t first, std::size_t count,
                       std::vector<AnalogChannel>& channels) {
  const std::uint8_t* data = file + L.data_offset;
  const std::size_t end = first + count;
  switch (processor) {
    case C3dProcessor::kIntel:
      decode<C3dProcessor::kIntel>(data, L, scaling, first, end, channels);
      break;
    case C3dProcessor::kDec:
      decode<C3dProcessor::kDec>(data, L, scaling, first, end, channels);
      break;
    case C3dProcessor::kMips:
      decode<C3dProcessor::kMips>(data, L, scaling, first, end, channels);
      break;
  }
}

}  // namespace holostep::io::c3d
