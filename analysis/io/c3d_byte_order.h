// Number encodings of the three C3D processor types. The file has no endianness flag of its own:
// the parameter section's fourth byte names the processor, and every multi-byte value follows it.
//   Intel: little-endian int16 and IEEE float.
//   DEC:   little-endian int16; float is VAX F-float (16-bit halves swapped, exponent bias 128
//          with a hidden 0.1 mantissa, i.e. 4x the IEEE value of the same bits).
//   MIPS:  big-endian int16 and IEEE float.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "analysis/io/writers.h"

namespace holostep::io::c3d {

inline std::uint16_t load_le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t load_le32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

// VAX F bits (already half-swapped into IEEE bit positions) to the IEEE value they denote.
inline float vax_bits_to_float(std::uint32_t bits) {
  const std::uint32_t exponent = (bits >> 23) & 0xFFu;
  if (exponent == 0) return 0.0f;  // VAX zero (any fraction); -0 is a reserved operand: read 0
  if (exponent >= 3) return std::bit_cast<float>(bits - (2u << 23));  // exact: exponent - 2
  // Exponents 1 and 2 land in IEEE's denormal range: build the value arithmetically.
  const float mantissa = 1.0f + static_cast<float>(bits & 0x7FFFFFu) / 8388608.0f;
  const float v = std::ldexp(mantissa, static_cast<int>(exponent) - 129);
  return (bits & 0x80000000u) ? -v : v;
}

// IEEE value to VAX F bits (in IEEE bit positions, before the half swap). Values below VAX's range
// become 0 and values above it saturate; NaN has no VAX form and is written as 0.
inline std::uint32_t float_to_vax_bits(float f) {
  if (std::isnan(f) || f == 0.0f) return 0;
  std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const std::uint32_t sign = bits & 0x80000000u;
  const std::uint32_t exponent = (bits >> 23) & 0xFFu;
  if (exponent == 0) return 0;
  if (exponent >= 254) return sign | 0x7FFFFFFFu;
  return bits + (2u << 23);
}

template <C3dProcessor P>
struct Codec;

template <>
struct Codec<C3dProcessor::kIntel> {
  static std::uint16_t u16(const std::uint8_t* p) { return load_le16(p); }
  static float f32(const std::uint8_t* p) { return std::bit_cast<float>(load_le32(p)); }
  static void put_u16(std::uint8_t* p, std::uint16_t v) {
    p[0] = static_cast<std::uint8_t>(v);
    p[1] = static_cast<std::uint8_t>(v >> 8);
  }
  static void put_f32(std::uint8_t* p, float f) {
    const std::uint32_t b = std::bit_cast<std::uint32_t>(f);
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(b >> (8 * i));
  }
};

template <>
struct Codec<C3dProcessor::kDec> {
  static std::uint16_t u16(const std::uint8_t* p) { return load_le16(p); }
  static float f32(const std::uint8_t* p) {
    const std::uint32_t le = load_le32(p);
    return vax_bits_to_float((le >> 16) | (le << 16));
  }
  static void put_u16(std::uint8_t* p, std::uint16_t v) {
    Codec<C3dProcessor::kIntel>::put_u16(p, v);
  }
  static void put_f32(std::uint8_t* p, float f) {
    const std::uint32_t b = float_to_vax_bits(f);
    const std::uint32_t swapped = (b >> 16) | (b << 16);
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(swapped >> (8 * i));
  }
};

template <>
struct Codec<C3dProcessor::kMips> {
  static std::uint16_t u16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
  }
  static float f32(const std::uint8_t* p) {
    return std::bit_cast<float>(__builtin_bswap32(load_le32(p)));
  }
  static void put_u16(std::uint8_t* p, std::uint16_t v) {
    p[0] = static_cast<std::uint8_t>(v >> 8);
    p[1] = static_cast<std::uint8_t>(v);
  }
  static void put_f32(std::uint8_t* p, float f) {
    const std::uint32_t b = std::bit_cast<std::uint32_t>(f);
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(b >> (24 - 8 * i));
  }
};

// Run-time dispatch for the few scalar reads outside the hot loops.
inline std::uint16_t read_u16(const std::uint8_t* p, C3dProcessor proc) {
  return proc == C3dProcessor::kMips ? Codec<C3dProcessor::kMips>::u16(p) : load_le16(p);
}
inline std::int16_t read_i16(const std::uint8_t* p, C3dProcessor proc) {
  return static_cast<std::int16_t>(read_u16(p, proc));
}
inline float read_f32(const std::uint8_t* p, C3dProcessor proc) {
  switch (proc) {
    case C3dProcessor::kIntel:
      return Codec<C3dProcessor::kIntel>::f32(p);
    case C3dProcessor::kDec:
      return Codec<C3dProcessor::kDec>::f32(p);
    case C3dProcessor::kMips:
      return Codec<C3dProcessor::kMips>::f32(p);
  }
  return 0.0f;
}
inline void write_u16(std::uint8_t* p, std::uint16_t v, C3dProcessor proc) {
  if (proc == C3dProcessor::kMips) {
    Codec<C3dProcessor::kMips>::put_u16(p, v);
  } else {
    Codec<C3dProcessor::kIntel>::put_u16(p, v);
  }
}
inline void write_f32(std::uint8_t* p, float f, C3dProcessor proc) {
  switch (proc) {
    case C3dProcessor::kIntel:
      Codec<C3dProcessor::kIntel>::put_f32(p, f);
      break;
    case C3dProcessor::kDec:
      Codec<C3dProcessor::kDec>::put_f32(p, f);
      break;
    case C3dProcessor::kMips:
      Codec<C3dProcessor::kMips>::put_f32(p, f);
      break;
  }
}

// Processor byte of the parameter section: 83 + type.
constexpr std::uint8_t kProcessorIntel = 84;
constexpr std::uint8_t kProcessorDec = 85;
constexpr std::uint8_t kProcessorMips = 86;

inline const char* processor_name(C3dProcessor p) {
  return p == C3dProcessor::kIntel ? "intel" : p == C3dProcessor::kDec ? "dec" : "mips";
}

}  // namespace holostep::io::c3d
