// Malformed C3D files: each corruption gives a ReadError naming the file, the byte and the
// specific reason; truncations and random byte flips never crash and never read "ok" partially.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/io/c3d_bytes.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using test::Bytes;
using test::find_record;
using test::put_f32;
using test::put_u16;
using test::read_bytes;
using test::Record;
using test::u16;
using test::write_bytes;

// A small valid take: 3 markers, 20 frames at 100 Hz, 2 analog channels at 200 Hz, two events.
Capture small_capture() {
  Capture c;
  c.rate_hz = 100;
  c.frames = 20;
  for (int m = 0; m < 3; ++m) {
    Trajectory t;
    t.label = std::string("MK") + static_cast<char>('A' + m);
    for (std::size_t f = 0; f < c.frames; ++f) {
      t.xyz.insert(t.xyz.end(), {0.1f * m + 0.01f * f, 0.5f, 0.9f});
    }
    c.markers.push_back(std::move(t));
  }
  c.events = {{"Foot Strike", "Left", 0.05}, {"Foot Off", "Left", 0.15}};
  c.analog_rate_hz = 200;
  for (int a = 0; a < 2; ++a) {
    AnalogChannel ch;
    ch.label = a == 0 ? "Fz1" : "Fz2";
    ch.values.assign(2 * c.frames, 10.0f * (a + 1));
    c.analogs.push_back(std::move(ch));
  }
  return c;
}

class C3dBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("c3d_bad_input");
    const std::string good = dir_ + "/good.c3d";
    ASSERT_TRUE(write_c3d(small_capture(), good).ok());
    good_ = read_bytes(good);
    ASSERT_TRUE(read_c3d(good).ok());
    data_offset_ = (u16(good_, 16) - 1) * 512u;
    frame_bytes_ = 3 * 16 + 2 * 2 * 4;  // float storage: points then 2 channels x 2 samples
  }

  // Writes `bytes` and expects read_c3d to fail with `fragment` in the reason, at `where` if given.
  ReadError expect_error(const Bytes& bytes, const std::string& fragment,
                         const std::string& where = "") {
    const std::string path = dir_ + "/bad_" + std::to_string(++count_) + ".c3d";
    write_bytes(path, bytes);
    auto r = read_c3d(path);
    EXPECT_FALSE(r.ok()) << "expected an error containing '" << fragment << "'";
    if (r.ok()) return {};
    const ReadError& e = r.error();
    EXPECT_EQ(e.file, path);
    EXPECT_NE(e.message().find(path), std::string::npos);
    EXPECT_NE(e.reason.find(fragment), std::string::npos) << "reason: " << e.reason;
    EXPECT_EQ(e.where.rfind("byte ", 0), 0u) << "where: " << e.where;
    if (!where.empty()) {
      EXPECT_EQ(e.where, where);
    }
    return e;
  }

  Capture expect_ok(const Bytes& bytes) {
    const std::string path = dir_ + "/ok_" + std::to_string(++count_) + ".c3d";
    write_bytes(path, bytes);
    auto r = read_c3d(path);
    EXPECT_TRUE(r.ok()) << r.error().message();
    return r.ok() ? std::move(r).value() : Capture{};
  }

  std::string dir_;
  Bytes good_;
  std::size_t data_offset_ = 0, frame_bytes_ = 0;
  int count_ = 0;
};

TEST_F(C3dBadInput, EmptyAndTruncatedHeader) {
  expect_error({}, "truncated header", "byte 0");
  expect_error(Bytes(good_.begin(), good_.begin() + 100), "file has 100 bytes", "byte 100");
}

TEST_F(C3dBadInput, MissingFile) {
  auto r = read_c3d(dir_ + "/does_not_exist.c3d");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("cannot open"), std::string::npos);
  EXPECT_NE(r.error().message().find("does_not_exist.c3d"), std::string::npos);
}

TEST_F(C3dBadInput, WrongMagicByte) {
  Bytes b = good_;
  b[1] = 0x51;
  expect_error(b, "wrong magic byte 0x51", "byte 1");
}

TEST_F(C3dBadInput, UnknownProcessor) {
  Bytes b = good_;
  b[512 + 3] = 99;
  expect_error(b, "unknown processor type 99", "byte 515");
}

TEST_F(C3dBadInput, ParameterPointerBeyondEndOfFile) {
  Bytes b = good_;
  b[0] = 250;
  expect_error(b, "parameter section pointer (block 250", "byte 0");
}

TEST_F(C3dBadInput, TruncatedParameterSection) {
  const Record labels = find_record(good_, "POINT", "LABELS");
  expect_error(Bytes(good_.begin(), good_.begin() + static_cast<long>(labels.data + 2)),
               "truncated parameter section");
}

TEST_F(C3dBadInput, RecordOffsetOutOfRange) {
  Bytes b = good_;
  const Record used = find_record(b, "POINT", "USED");
  put_u16(b, used.offset_word, 30000);
  expect_error(b, "record offset out of range", "byte " + std::to_string(used.offset_word));
  put_u16(b, used.offset_word, static_cast<std::uint16_t>(-8));  // pointing backwards
  expect_error(b, "record offset out of range");
}

TEST_F(C3dBadInput, UnknownParameterType) {
  Bytes b = good_;
  const Record used = find_record(b, "POINT", "USED");
  b[used.type_byte] = 3;
  expect_error(b, "unknown element type 3", "byte " + std::to_string(used.type_byte));
}

TEST_F(C3dBadInput, AbsurdPointCount) {
  Bytes b = good_;
  put_u16(b, find_record(b, "POINT", "USED").data, 60000);
  expect_error(b, "(60000 points");
}

TEST_F(C3dBadInput, FrameCountTheFileCannotHold) {
  // Parameter and header agree on more frames than the data holds: a truncated file. (When only
  // the parameter claims more, the header's range is read: c3d_vendor_quirks_test.cpp.)
  Bytes b = good_;
  put_u16(b, find_record(b, "POINT", "FRAMES").data, 60000);
  put_u16(b, 8, 60000);  // header word 5: last frame
  const ReadError e = expect_error(b, "truncated data section: 60000 frames");
  EXPECT_EQ(e.where, "byte " + std::to_string(b.size()));
}

TEST_F(C3dBadInput, ZeroRate) {
  Bytes b = good_;
  put_f32(b, find_record(b, "POINT", "RATE").data, 0.0f);
  put_f32(b, 20, 0.0f);  // header words 11-12
  expect_error(b, "invalid point rate 0 Hz");
}

TEST_F(C3dBadInput, NegativeRate) {
  Bytes b = good_;
  put_f32(b, find_record(b, "POINT", "RATE").data, -100.0f);
  put_f32(b, 20, -100.0f);
  expect_error(b, "invalid point rate -100 Hz");
}

TEST_F(C3dBadInput, NaNRate) {
  Bytes b = good_;
  put_f32(b, find_record(b, "POINT", "RATE").data, std::numeric_limits<float>::quiet_NaN());
  put_f32(b, 20, std::numeric_limits<float>::quiet_NaN());
  expect_error(b, "invalid point rate nan Hz");
}

TEST_F(C3dBadInput, ZeroRateParameterFallsBackToTheHeader) {
  Bytes b = good_;
  put_f32(b, find_record(b, "POINT", "RATE").data, 0.0f);
  const Capture c = expect_ok(b);
  EXPECT_DOUBLE_EQ(c.rate_hz, 100.0);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings.front().find("POINT:RATE is 0"), std::string::npos);
}

TEST_F(C3dBadInput, ZeroScale) {
  Bytes b = good_;
  put_f32(b, find_record(b, "POINT", "SCALE").data, 0.0f);
  expect_error(b, "invalid POINT:SCALE 0");
}

TEST_F(C3dBadInput, NaNCoordinateNotFlaggedInvalid) {
  Bytes b = good_;
  const std::size_t at = data_offset_ + 2 * frame_bytes_ + 16 + 4;  // frame 2, MKB, y
  put_f32(b, at, std::numeric_limits<float>::quiet_NaN());
  expect_error(b, "non-finite coordinate not flagged invalid: point 'MKB' frame index 2",
               "byte " + std::to_string(at));
}

TEST_F(C3dBadInput, NaNCoordinateFlaggedInvalidIsMissing) {
  Bytes b = good_;
  const std::size_t at = data_offset_ + 2 * frame_bytes_ + 16;
  put_f32(b, at + 4, std::numeric_limits<float>::quiet_NaN());
  put_f32(b, at + 12, -1.0f);  // residual word: invalid
  const Capture c = expect_ok(b);
  EXPECT_FALSE(c.markers[1].valid(2));
  EXPECT_TRUE(c.markers[1].valid(3));
}

TEST_F(C3dBadInput, DataStartBeyondEndOfFile) {
  Bytes b = good_;
  const Record ds = find_record(b, "POINT", "DATA_START");
  put_u16(b, ds.data, 5000);
  expect_error(b, "DATA_START (block 5000", "byte " + std::to_string(ds.data));
}

TEST_F(C3dBadInput, DataStartZeroInBothPlaces) {
  Bytes b = good_;
  put_u16(b, find_record(b, "POINT", "DATA_START").data, 0);
  put_u16(b, 16, 0);
  expect_error(b, "data start is block 0", "byte 16");
}

TEST_F(C3dBadInput, TruncatedData) {
  expect_error(
      Bytes(good_.begin(), good_.begin() + static_cast<long>(data_offset_ + 5 * frame_bytes_ + 3)),
      "truncated data section: 20 frames");
}

// Tolerated oddities: each reads, with the data intact.
TEST_F(C3dBadInput, ToleratedOddities) {
  {  // last block unpadded
    const Capture c = expect_ok(
        Bytes(good_.begin(), good_.begin() + static_cast<long>(data_offset_ + 20 * frame_bytes_)));
    EXPECT_EQ(c.frames, 20u);
  }
  {  // wrong parameter block count: a warning
    Bytes b = good_;
    b[512 + 2] = 0;
    const Capture c = expect_ok(b);
    ASSERT_FALSE(c.warnings.empty());
    EXPECT_NE(c.warnings.front().find("read to the terminator"), std::string::npos);
  }
  {  // POINT:DATA_START 0: the header's data start is used
    Bytes b = good_;
    put_u16(b, find_record(b, "POINT", "DATA_START").data, 0);
    EXPECT_NEAR(expect_ok(b).markers[2].x(19), 0.2 + 0.19, 1e-6);
  }
  {  // POINT:FRAMES -1: every whole frame of the data section
    Bytes b = good_;
    put_u16(b, find_record(b, "POINT", "FRAMES").data, 0xFFFF);
    EXPECT_EQ(expect_ok(b).frames, (good_.size() - data_offset_) / frame_bytes_);
  }
  {  // zero padding before the header
    Bytes b(512, 0);
    b.insert(b.end(), good_.begin(), good_.end());
    const Capture c = expect_ok(b);
    EXPECT_EQ(c.frames, 20u);
    EXPECT_NEAR(c.markers[1].x(4), 0.14, 1e-6);
  }
}

// Parameters that change how values are read, patched in place in a good file.
TEST_F(C3dBadInput, UnitsUpAxisAndOcclusionMarkers) {
  const Record units = find_record(good_, "POINT", "UNITS");
  ASSERT_EQ(good_[units.data], 'm');
  {
    Bytes b = good_;
    b[units.data] = 'c';  // "mm" -> "cm": every coordinate 10x
    const Capture c = expect_ok(b);
    EXPECT_EQ(c.source_units, "cm");
    EXPECT_NEAR(c.markers[1].x(4), 1.4, 1e-5);
  }
  {
    Bytes b = good_;
    b[units.data + 1] = ' ';  // "m " -> "m": 1000x
    const Capture c = expect_ok(b);
    EXPECT_EQ(c.source_units, "m");
    EXPECT_NEAR(c.markers[1].x(4), 140.0, 1e-3);
  }
  {
    Bytes b = good_;
    const Record y_screen = find_record(b, "POINT", "Y_SCREEN");
    ASSERT_EQ(b[y_screen.data + 1], 'Z');
    b[y_screen.data + 1] = 'Y';
    EXPECT_EQ(expect_ok(b).up, UpAxis::kY);
  }
  {  // Cortex writes occluded markers as 9999999 with a valid residual word
    Bytes b = good_;
    const std::size_t at = data_offset_ + 7 * frame_bytes_;  // frame 7, MKA
    for (int k = 0; k < 3; ++k) put_f32(b, at + 4 * k, 9999999.0f);
    const Capture c = expect_ok(b);
    EXPECT_FALSE(c.markers[0].valid(7));
    EXPECT_LT(c.markers[0].residual[7], 0);
    EXPECT_TRUE(c.markers[0].valid(6));
  }
  {  // a valid sample at exactly (0, 0, 0) stays valid, with a warning
    Bytes b = good_;
    const std::size_t at = data_offset_ + 9 * frame_bytes_ + 32;  // frame 9, MKC
    for (int k = 0; k < 3; ++k) put_f32(b, at + 4 * k, 0.0f);
    const Capture c = expect_ok(b);
    EXPECT_TRUE(c.markers[2].valid(9));
    EXPECT_EQ(c.markers[2].x(9), 0.0f);
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_NE(c.warnings[0].find("1 valid samples lie exactly at (0, 0, 0)"), std::string::npos);
  }
}

// No crash, no partial result: every cut before the end of the data is an error naming the file.
TEST_F(C3dBadInput, TruncationAtEvery37thByte) {
  const std::size_t data_end = data_offset_ + 20 * frame_bytes_;
  const std::string path = dir_ + "/cut.c3d";
  int errors = 0;
  for (std::size_t cut = 0; cut < good_.size(); cut += 37) {
    write_bytes(path, Bytes(good_.begin(), good_.begin() + static_cast<long>(cut)));
    auto r = read_c3d(path);
    if (cut < data_end) {
      ASSERT_FALSE(r.ok()) << "cut at " << cut << " read as ok";
      EXPECT_NE(r.error().message().find(path), std::string::npos);
      EXPECT_FALSE(r.error().reason.empty());
      ++errors;
    } else {
      EXPECT_TRUE(r.ok()) << "cut at " << cut << ": " << r.error().message();
    }
  }
  EXPECT_GT(errors, 20);
}

TEST_F(C3dBadInput, RandomByteFlipsNeverCrash) {
  std::mt19937 rng(20240613);
  const std::string path = dir_ + "/flip.c3d";
  int ok = 0, failed = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    Bytes b = good_;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) {
      // Half the flips hit the header and parameters, where the structure lives.
      const std::size_t limit = (rng() % 2) ? data_offset_ : b.size();
      b[rng() % limit] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    }
    write_bytes(path, b);
    auto r = read_c3d(path);
    if (r.ok()) {
      ++ok;
      // An ok result is complete: every trajectory spans every frame.
      for (const auto& m : r->markers) ASSERT_EQ(m.xyz.size(), 3 * r->frames);
      for (const auto& a : r->analogs) {
        ASSERT_EQ(a.values.size() * r->rate_hz, r->frames * r->analog_rate_hz);
      }
    } else {
      ++failed;
      ASSERT_NE(r.error().message().find(path), std::string::npos);
      ASSERT_FALSE(r.error().reason.empty());
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(failed, 0);
}

}  // namespace
}  // namespace holostep::io
