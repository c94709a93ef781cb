#include "analysis/io/c3d_points.h"

#include <cmath>
#include <limits>

#include "analysis/io/c3d_byte_order.h"

namespace holostep::io::c3d {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kCortexOcclusion = 9999999.0f;

struct Column {
  std::size_t offset;  // of the point's first word in a frame
  float* xyz;
  float* residual;
  float coord_factor;     // file value to stored unit (int: includes POINT:SCALE)
  float residual_factor;  // residual byte to stored unit
};

// One instantiation per processor and storage keeps the inner loop free of run-time dispatch.
// Returns 0, or 1 + the byte offset (from `data`) of a non-finite coordinate.
template <C3dProcessor P, bool kFloat>
std::size_t decode(const std::uint8_t* data, std::size_t first, std::size_t end,
                   std::size_t frame_bytes, std::vector<Column>& cols, std::size_t& at_origin) {
  using C = Codec<P>;
  constexpr std::size_t W = kFloat ? 4 : 2;
  const std::size_t n = cols.size();
  for (std::size_t f = first; f < end; ++f) {
    const std::uint8_t* frame = data + f * frame_bytes;
    for (std::size_t j = 0; j < n; ++j) {
      Column& c = cols[j];
      const std::uint8_t* q = frame + c.offset;
      float x, y, z;
      int word;
      if constexpr (kFloat) {
        x = C::f32(q);
        y = C::f32(q + 4);
        z = C::f32(q + 8);
        word = residual_word_from_float(C::f32(q + 12));
      } else {
        x = static_cast<float>(static_cast<std::int16_t>(C::u16(q)));
        y = static_cast<float>(static_cast<std::int16_t>(C::u16(q + 2)));
        z = static_cast<float>(static_cast<std::int16_t>(C::u16(q + 4)));
        word = static_cast<std::int16_t>(C::u16(q + 6));
      }
      float* out = c.xyz + 3 * f;
      if (word < 0 ||
          (kFloat && (x == kCortexOcclusion || y == kCortexOcclusion || z == kCortexOcclusion))) {
        out[0] = out[1] = out[2] = kNaN;
        c.residual[f] = -1.0f;
        continue;
      }
      if constexpr (kFloat) {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
          const std::size_t k = !std::isfinite(x) ? 0 : !std::isfinite(y) ? 1 : 2;
          return f * frame_bytes + c.offset + k * W + 1;  // 1-based so 0 can mean success
        }
      }
      at_origin += static_cast<std::size_t>((x == 0.0f) & (y == 0.0f) & (z == 0.0f));
      out[0] = x * c.coord_factor;
      out[1] = y * c.coord_factor;
      out[2] = z * c.coord_factor;
      c.residual[f] = static_cast<float>(word & 0xFF) * c.residual_factor;
    }
  }
  return 0;
}

template <C3dProcessor P>
std::size_t dispatch_storage(bool is_float, const std::uint8_t* data, std::size_t first,
                             std::size_t end, std::size_t frame_bytes, std::vector<Column>& cols,
                             std::size_t& at_origin) {
  return is_float ? decode<P, true>(data, first, end, frame_bytes, cols, at_origin)
                  : decode<P, false>(data, first, end, frame_bytes, cols, at_origin);
}

}  // namespace

void size_c3d_points(const DataLayout& L, const std::vector<PointTarget>& targets) {
  for (const auto& t : targets) {
    if (t.trajectory == nullptr) continue;
    t.trajectory->xyz.resize(3 * L.frames);
    t.trajectory->residual.resize(L.frames);
  }
}

Result<bool> decode_c3d_points(const std::uint8_t* file, const DataLayout& L,
                               C3dProcessor processor, const std::vector<PointTarget>& targets,
                               std::size_t first, std::size_t count, const std::string& path,
                               std::size_t* at_origin) {
  const float abs_scale = static_cast<float>(std::abs(L.scale));
  // Only the points the caller asked for: a file may hold ten times more than an analysis reads.
  std::vector<Column> cols;
  cols.reserve(targets.size());
  for (std::size_t j = 0; j < targets.size(); ++j) {
    const auto& t = targets[j];
    if (t.trajectory == nullptr) continue;
    cols.push_back({j * 4 * L.word_bytes, t.trajectory->xyz.data(), t.trajectory->residual.data(),
                    L.is_float ? t.factor : t.factor * abs_scale, t.factor * abs_scale});
  }
  const std::size_t end = first + count;
  const std::uint8_t* data = file + L.data_offset;
  std::size_t bad = 0;
  switch (processor) {
    case C3dProcessor::kIntel:
      bad = dispatch_storage<C3dProcessor::kIntel>(L.is_float, data, first, end, L.frame_bytes,
                                                   cols, *at_origin);
      break;
    case C3dProcessor::kDec:
      bad = dispatch_storage<C3dProcessor::kDec>(L.is_float, data, first, end, L.frame_bytes, cols,
                                                 *at_origin);
      break;
    case C3dProcessor::kMips:
      bad = dispatch_storage<C3dProcessor::kMips>(L.is_float, data, first, end, L.frame_bytes, cols,
                                                  *at_origin);
      break;
  }
  if (bad != 0) {
    const std::size_t rel = bad - 1;
    const std::size_t frame = rel / L.frame_bytes;
    const std::size_t point = (rel % L.frame_bytes) / (4 * L.word_bytes);
    return ReadError{path, "byte " + std::to_string(L.data_offset + rel),
                     "non-finite coordinate not flagged invalid: point '" +
                         targets[point].trajectory->label + "' frame index " +
                         std::to_string(frame) + " has NaN/inf with a valid residual word"};
  }
  return true;
}

}  // namespace holostep::io::c3d
