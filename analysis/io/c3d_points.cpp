#include "analysis/io/c3d_points.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "analysis/io/c3d_byte_order.h"

namespace holostep::io::c3d {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kCortexOcclusion = 9999999.0f;

// Four words of one point sample at once (GCC/Clang vector extensions: SSE2 on x86-64, plain
// scalar code elsewhere).
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));
using U4 = std::uint32_t __attribute__((vector_size(16)));
using S8 = std::int16_t __attribute__((vector_size(16)));
using U8 = std::uint16_t __attribute__((vector_size(16)));

struct Column {
  F4 coord_factor;     // file value to stored unit (int: includes POINT:SCALE), in every lane
  std::size_t offset;  // of the point's first word in a frame
  float* xyz;
  float* residual;
  float residual_factor;  // residual byte to stored unit
};

// Bit i set when lane i of a comparison result is true.
inline unsigned lanes(I4 m) {
#if defined(__SSE2__)
  return static_cast<unsigned>(_mm_movemask_ps(std::bit_cast<__m128>(m)));
#else
  return (m[0] & 1u) | (m[1] & 2u) | (m[2] & 4u) | (m[3] & 8u);
#endif
}

// Unaligned 16-byte load (the alias attribute lets it read the file's bytes).
using U4Unaligned = std::uint32_t __attribute__((vector_size(16), aligned(1), __may_alias__));
using U2 = std::uint64_t __attribute__((vector_size(16)));

inline U4 bswap32(U4 v) {
  return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

// The four words of a float sample as IEEE bits. `plain` loses the lanes of VAX values whose IEEE
// form is a denormal (exponent 1 or 2), which the exact scalar path converts.
template <C3dProcessor P>
inline U4 float_bits(const std::uint8_t* q, I4& plain) {
  U4 v = *reinterpret_cast<const U4Unaligned*>(q);
  if constexpr (std::endian::native == std::endian::big) v = bswap32(v);
  if constexpr (P == C3dProcessor::kMips) {
    v = bswap32(v);
  } else if constexpr (P == C3dProcessor::kDec) {
    v = (v >> 16) | (v << 16);
    const U4 e = v & 0x7F800000u;
    const I4 zero = e == 0u;
    plain = (e == 0u) | (e >= (3u << 23));
    v = (v - (2u << 23)) & ~std::bit_cast<U4>(zero);  // VAX zero (any fraction) reads 0
  }
  return v;
}

// The four int16 words of a sample, sign-extended.
template <C3dProcessor P>
inline I4 int_words(const std::uint8_t* q) {
  std::uint64_t raw;
  std::memcpy(&raw, q, 8);
  U8 w = std::bit_cast<U8>(U2{raw, 0});
  if constexpr ((P == C3dProcessor::kMips) != (std::endian::native == std::endian::big)) {
    w = static_cast<U8>((w << 8) | (w >> 8));
  }
  const S8 pairs =
      __builtin_shufflevector(std::bit_cast<S8>(w), std::bit_cast<S8>(w), 0, 0, 1, 1, 2, 2, 3, 3);
  return std::bit_cast<I4>(pairs) >> 16;
}

// Lanes 0-2 set when x, y and z are all zero, lane 3 clear.
inline I4 origin_lanes(F4 v) {
  const I4 z = (v == 0.0f) & I4{-1, -1, -1, 0};
  return z & __builtin_shufflevector(z, z, 1, 2, 0, 3) & __builtin_shufflevector(z, z, 2, 0, 1, 3);
}

// The exact per-sample rules, for the rare sample the vector test flags. Returns 0, or 1 + the
// byte offset (from the frame) of a non-finite coordinate.
template <C3dProcessor P, bool kFloat>
std::size_t decode_exact(const std::uint8_t* q, const Column& c, std::size_t f,
                         std::size_t& at_origin) {
  using C = Codec<P>;
  constexpr std::size_t W = kFloat ? 4 : 2;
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
    return 0;
  }
  if constexpr (kFloat) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      const std::size_t k = !std::isfinite(x) ? 0 : !std::isfinite(y) ? 1 : 2;
      return c.offset + k * W + 1;  // 1-based so 0 can mean success
    }
  }
  at_origin += static_cast<std::size_t>((x == 0.0f) & (y == 0.0f) & (z == 0.0f));
  out[0] = x * c.coord_factor[0];
  out[1] = y * c.coord_factor[0];
  out[2] = z * c.coord_factor[0];
  c.residual[f] = static_cast<float>(word & 0xFF) * c.residual_factor;
  return 0;
}

// One sample through the common path: all four words are tested at once, and only a sample that
// is invalid, occluded, non-finite, at the origin or oddly encoded takes decode_exact. `kWide`
// stores four lanes at once; the fourth lands on the next frame's x, which that frame rewrites
// on every path (an error abandons the trajectories anyway), so it is off for the range's last
// frame, which must not write past the range.
template <C3dProcessor P, bool kFloat, bool kWide>
inline std::size_t decode_sample(const std::uint8_t* q, const Column& c, std::size_t f,
                                 std::size_t& at_origin) {
  F4 v;
  int word = 0;         // int path: the residual word; float path: set once known to be in range
  I4 plain = I4{} - 1;  // lanes the vector path decodes exactly as decode_exact
  if constexpr (kFloat) {
    const U4 bits = float_bits<P>(q, plain);
    v = std::bit_cast<F4>(bits);
    // One range test for all four lanes: x, y, z finite (NaN fails both comparisons), the
    // residual word in [0, 32767), where the int16 conversion is a plain truncation (the rest is
    // invalid, saturating or NaN; -0 and (-1, 0) go the exact way). Then Cortex's occlusion
    // value, which the residual lane cannot hold inside that range.
    constexpr float kMax = std::numeric_limits<float>::max();
    constexpr float kInf = std::numeric_limits<float>::infinity();
    plain &= (v >= F4{-kMax, -kMax, -kMax, 0.0f}) & (v < F4{kInf, kInf, kInf, 32767.0f}) &
             (v != kCortexOcclusion);
  } else {
    const I4 words = int_words<P>(q);
    v = __builtin_convertvector(words, F4);
    constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
    plain = words >= I4{kMin, kMin, kMin, 0};  // a negative residual word: invalid
    word = words[3];
  }
  plain &= ~origin_lanes(v);  // (0, 0, 0) is counted by the exact path
  if (__builtin_expect(lanes(plain) != 15u, 0)) return decode_exact<P, kFloat>(q, c, f, at_origin);
  if constexpr (kFloat) word = static_cast<int>(v[3]);  // truncation, as residual_word_from_float
  const F4 scaled = v * c.coord_factor;
  float* out = c.xyz + 3 * f;
  if constexpr (kWide) {
    std::memcpy(out, &scaled, 16);
  } else {
    out[0] = scaled[0];
    out[1] = scaled[1];
    out[2] = scaled[2];
  }
  c.residual[f] = static_cast<float>(word & 0xFF) * c.residual_factor;
  return 0;
}

template <C3dProcessor P, bool kFloat, bool kWide>
inline std::size_t decode_frame(const std::uint8_t* frame, const Column* cols, std::size_t n,
                                std::size_t f, std::size_t& at_origin) {
  for (std::size_t j = 0; j < n; ++j) {
    const Column& c = cols[j];
    const std::size_t bad = decode_sample<P, kFloat, kWide>(frame + c.offset, c, f, at_origin);
    if (bad != 0) return bad;
  }
  return 0;
}

// One instantiation per processor and storage keeps the inner loop free of run-time dispatch.
// Returns 0, or 1 + the byte offset (from `data`) of a non-finite coordinate.
template <C3dProcessor P, bool kFloat>
std::size_t decode(const std::uint8_t* data, std::size_t first, std::size_t end,
                   std::size_t frame_bytes, const std::vector<Column>& cols,
                   std::size_t& at_origin) {
  if (first >= end) return 0;
  const std::size_t n = cols.size();
  const Column* cs = cols.data();
  for (std::size_t f = first; f + 1 < end; ++f) {
    const std::uint8_t* frame = data + f * frame_bytes;
    const std::size_t bad = decode_frame<P, kFloat, true>(frame, cs, n, f, at_origin);
    if (bad != 0) return f * frame_bytes + bad;
  }
  const std::size_t f = end - 1;
  const std::size_t bad =
      decode_frame<P, kFloat, false>(data + f * frame_bytes, cs, n, f, at_origin);
  return bad != 0 ? f * frame_bytes + bad : 0;
}

template <C3dProcessor P>
std::size_t dispatch_storage(bool is_float, const std::uint8_t* data, std::size_t first,
                             std::size_t end, std::size_t frame_bytes,
                             const std::vector<Column>& cols, std::size_t& at_origin) {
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
    const float coord = L.is_float ? t.factor : t.factor * abs_scale;
    cols.push_back({F4{coord, coord, coord, coord}, j * 4 * L.word_bytes, t.trajectory->xyz.data(),
                    t.trajectory->residual.data(), t.factor * abs_scale});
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
