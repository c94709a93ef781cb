// Number encodings against hand-derived bit patterns (VAX F-float from its definition:
// value = 0.1f x 2^(exponent - 128), stored as two little-endian 16-bit words, high word first).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "analysis/io/c3d_byte_order.h"
#include "analysis/io/c3d_points.h"

namespace holostep::io::c3d {
namespace {

struct Known {
  float value;
  std::uint8_t vax[4];
};

// 1.0 = 0.1b x 2^1: exponent 129 → word 0x4080; 0.5 → 0x4000; 3.0 = 0.11b x 2^2 → 0x4140;
// -1.0 sets the sign bit → 0xC080; 0.1 has a repeating mantissa → 0x3ECC 0xCCCD.
const Known kKnown[] = {{1.0f, {0x80, 0x40, 0x00, 0x00}}, {0.5f, {0x00, 0x40, 0x00, 0x00}},
                        {3.0f, {0x40, 0x41, 0x00, 0x00}}, {-1.0f, {0x80, 0xC0, 0x00, 0x00}},
                        {0.1f, {0xCC, 0x3E, 0xCD, 0xCC}}, {0.0f, {0x00, 0x00, 0x00, 0x00}}};

TEST(C3dByteOrder, DecFloatMatchesHandEncodedVaxValues) {
  for (const auto& k : kKnown) {
    EXPECT_EQ(Codec<C3dProcessor::kDec>::f32(k.vax), k.value) << k.value;
    std::uint8_t out[4];
    Codec<C3dProcessor::kDec>::put_f32(out, k.value);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i], k.vax[i]) << k.value << " byte " << i;
  }
}

TEST(C3dByteOrder, VaxZeroExponentIsZeroWhateverTheFraction) {
  const std::uint8_t dirty_zero[4] = {0x12, 0x00, 0x34, 0x56};  // exponent bits all 0
  EXPECT_EQ(Codec<C3dProcessor::kDec>::f32(dirty_zero), 0.0f);
}

TEST(C3dByteOrder, VaxSmallestExponentsLandInIeeeDenormals) {
  // Exponent 1, fraction 0: 0.1b x 2^(1-128) = 2^-128 (an IEEE denormal).
  const std::uint8_t tiny[4] = {0x80, 0x00, 0x00, 0x00};
  EXPECT_EQ(Codec<C3dProcessor::kDec>::f32(tiny), std::ldexp(1.0f, -128));
  // Exponent 255 is an ordinary VAX number (IEEE would call it inf): 0.1b x 2^127.
  const std::uint8_t huge[4] = {0x80, 0x7F, 0x00, 0x00};
  EXPECT_EQ(Codec<C3dProcessor::kDec>::f32(huge), std::ldexp(1.0f, 126));
}

TEST(C3dByteOrder, EveryProcessorRoundTripsRandomValues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-100, 100);
  for (int i = 0; i < 20000; ++i) {
    const float v = std::ldexp(mantissa(rng), exponent(rng));
    std::uint8_t b[4];
    Codec<C3dProcessor::kIntel>::put_f32(b, v);
    ASSERT_EQ(Codec<C3dProcessor::kIntel>::f32(b), v);
    Codec<C3dProcessor::kMips>::put_f32(b, v);
    ASSERT_EQ(Codec<C3dProcessor::kMips>::f32(b), v);
    Codec<C3dProcessor::kDec>::put_f32(b, v);
    ASSERT_EQ(Codec<C3dProcessor::kDec>::f32(b), v);
  }
}

TEST(C3dByteOrder, MipsIsBigEndianIntelLittleEndian) {
  const std::uint8_t one_be[4] = {0x3F, 0x80, 0x00, 0x00};
  const std::uint8_t one_le[4] = {0x00, 0x00, 0x80, 0x3F};
  EXPECT_EQ(Codec<C3dProcessor::kMips>::f32(one_be), 1.0f);
  EXPECT_EQ(Codec<C3dProcessor::kIntel>::f32(one_le), 1.0f);
  const std::uint8_t minus_two_be[2] = {0xFF, 0xFE};
  EXPECT_EQ(read_i16(minus_two_be, C3dProcessor::kMips), -2);
  EXPECT_EQ(read_i16(minus_two_be, C3dProcessor::kIntel), -257);
  EXPECT_EQ(read_i16(minus_two_be, C3dProcessor::kDec), -257);
}

TEST(C3dByteOrder, VaxCannotHoldNaNOrIeeeExtremes) {
  std::uint8_t b[4];
  Codec<C3dProcessor::kDec>::put_f32(b, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(Codec<C3dProcessor::kDec>::f32(b), 0.0f);
  Codec<C3dProcessor::kDec>::put_f32(b, std::numeric_limits<float>::max());  // saturates
  EXPECT_GT(Codec<C3dProcessor::kDec>::f32(b), 1.0e38f);
  EXPECT_TRUE(std::isfinite(Codec<C3dProcessor::kDec>::f32(b)));
}

TEST(C3dResidualWord, FloatWordConvertsToInt16BeforeSplitting) {
  EXPECT_EQ(residual_word_from_float(-1.0f), -1);        // invalid
  EXPECT_EQ(residual_word_from_float(0.0f), 0);          // valid, interpolated
  EXPECT_EQ(residual_word_from_float(3.0f), 3);          // residual byte 3
  EXPECT_EQ(residual_word_from_float(0x7F05), 0x7F05);   // 7 cameras, residual 5
  EXPECT_EQ(residual_word_from_float(0.75f) & 0xFF, 0);  // truncates like a C cast
  EXPECT_EQ(residual_word_from_float(-0.5f), 0);         // -0.5 → 0: not invalid
  EXPECT_EQ(residual_word_from_float(1e9f), 32767);      // saturates
  EXPECT_LT(residual_word_from_float(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace
}  // namespace holostep::io::c3d
