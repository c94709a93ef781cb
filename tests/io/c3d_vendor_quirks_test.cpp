// The C3D quirks of other writers (../shared/data/c3d-vendor-corpus), each pinned on a small
// synthetic file of its kind so the behaviour holds without the corpus: parameter records beyond
// the declared section (Peak, Vicon), a section that ends in the point data (c3d.org SGI samples,
// sample18), frame counts that disagree (PhoeniX), unit names cut short (Peak), an EVENT group
// without times (sample18).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/io/c3d_bytes.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

using test::Bytes;
using test::find_record;
using test::last_record;
using test::put_u16;
using test::u16;

constexpr std::size_t kFrames = 20;

// 3 markers, 20 frames at 100 Hz, 2 analog channels at 200 Hz, two events; float storage.
Capture small_capture() {
  Capture c;
  c.rate_hz = 100;
  c.frames = kFrames;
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

bool has_warning(const Capture& c, const std::string& fragment) {
  return std::any_of(c.warnings.begin(), c.warnings.end(),
                     [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

std::string all_warnings(const Capture& c) {
  std::string out;
  for (const auto& w : c.warnings) out += w + "\n";
  return out;
}

class C3dVendorQuirks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("c3d_vendor_quirks");
    const std::string good = dir_ + "/good.c3d";
    ASSERT_TRUE(write_c3d(small_capture(), good).ok());
    good_ = test::read_bytes(good);
    param_offset_ = (std::size_t{good_[0]} - 1) * 512;
    data_offset_ = (std::size_t{u16(good_, 16)} - 1) * 512;
  }

  Result<Capture> read(const Bytes& b) {
    const std::string path = dir_ + "/case_" + std::to_string(++count_) + ".c3d";
    test::write_bytes(path, b);
    return read_c3d(path);
  }

  // Every value of the good file survived.
  static void expect_intact(const Capture& c) {
    ASSERT_EQ(c.frames, kFrames);
    ASSERT_EQ(c.markers.size(), 3u);
    EXPECT_EQ(c.markers[1].label, "MKB");
    EXPECT_NEAR(c.markers[1].x(4), 0.14, 1e-6);
    EXPECT_DOUBLE_EQ(c.rate_hz, 100.0);
    ASSERT_EQ(c.analogs.size(), 2u);
    EXPECT_NEAR(c.analogs[1].values[7], 20.0, 1e-4);
  }

  std::string dir_;
  Bytes good_;
  std::size_t param_offset_ = 0, data_offset_ = 0;
  int count_ = 0;
};

TEST_F(C3dVendorQuirks, ValidRecordsBeyondTheDeclaredBlocksAreRead) {
  // sample15_FP1 / parameterOverflow: the section header declares fewer blocks than the records
  // take; what lies beyond is valid and is read, with a warning.
  Bytes b = good_;
  b[param_offset_ + 2] = 0;
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_intact(*r);
  EXPECT_TRUE(has_warning(*r, "read to the terminator")) << all_warnings(*r);
}

TEST_F(C3dVendorQuirks, AnInvalidRecordBeyondTheDeclaredBlocksEndsTheSection) {
  // The last record is beyond the declared blocks and damaged (unknown element type): the section
  // ends before it with a warning, everything before it is kept.
  Bytes b = good_;
  b[param_offset_ + 2] = 0;
  const test::Record last = last_record(b);
  ASSERT_GT(last.type_byte, 0u) << "the writer's last record should be a parameter";
  b[last.type_byte] = 3;
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_TRUE(has_warning(*r, "the record there is not valid (parameter")) << all_warnings(*r);
  EXPECT_TRUE(has_warning(*r, "unknown element type 3")) << all_warnings(*r);
  EXPECT_EQ(r->frames, kFrames);
}

TEST_F(C3dVendorQuirks, InsideTheDeclaredBlocksTheSameDamageIsAnError) {
  Bytes b = good_;
  const test::Record last = last_record(b);
  b[last.type_byte] = 3;
  auto r = read(b);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("unknown element type 3"), std::string::npos);
}

TEST_F(C3dVendorQuirks, ALastRecordPointingIntoTheDataEndsTheSection) {
  // c3d.org's SGI samples: the last record's next-offset is not 0 but points into the point data.
  // The data section is not parsed as parameters.
  Bytes b = good_;
  const test::Record last = last_record(b);
  put_u16(b, last.offset_word, static_cast<std::uint16_t>(data_offset_ + 8 - last.offset_word));
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_intact(*r);
  EXPECT_TRUE(has_warning(*r, "the next record would lie in the data section (from byte " +
                                  std::to_string(data_offset_)))
      << all_warnings(*r);
}

TEST_F(C3dVendorQuirks, GarbageInTheDataSectionEndsAnOverlongSection) {
  // sample18_bad_parameter_section: the section declares more blocks than lie before the data,
  // its last record points into the data, and there a "group" of control bytes with offset -1
  // sits. The records before it are read, the read goes on.
  Bytes b = good_;
  b[param_offset_ + 2] = 40;  // declared blocks run far past the data start
  const std::size_t garbage = data_offset_ + kFrames * (3 * 16 + 2 * 2 * 4) + 16;  // in padding
  ASSERT_LT(garbage + 13, b.size());
  const std::uint8_t record[] = {
      9, static_cast<std::uint8_t>(-31), 0, 0x11, 0x1e, 0, 0, 0, 0, 0, 0, 0xff, 0xff};
  std::copy(std::begin(record), std::end(record), b.begin() + static_cast<long>(garbage));
  const test::Record last = last_record(good_);
  put_u16(b, last.offset_word, static_cast<std::uint16_t>(garbage - last.offset_word));
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_intact(*r);
  EXPECT_TRUE(has_warning(*r, "parameter section ends at byte " + std::to_string(garbage)))
      << all_warnings(*r);
  EXPECT_TRUE(has_warning(*r, "its name holds non-printable bytes")) << all_warnings(*r);
}

TEST_F(C3dVendorQuirks, ABrokenLinkBeyondTheDeclaredBlocksEndsTheSection) {
  Bytes b = good_;
  b[param_offset_ + 2] = 0;
  const test::Record last = last_record(b);
  put_u16(b, last.offset_word, 30000);  // past the end of the file
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  expect_intact(*r);
  EXPECT_TRUE(has_warning(*r, "record offset out of range")) << all_warnings(*r);
}

TEST_F(C3dVendorQuirks, FrameCountsThatDisagreeReadWhatTheFileHolds) {
  // sample13_Dance: POINT:FRAMES says more than the data holds, the header's range (and the data)
  // say 20. (The writer pads the data to whole blocks, so 24 frames' worth of bytes are there.)
  for (const std::uint16_t claimed : {std::uint16_t{25}, std::uint16_t{60000}}) {
    SCOPED_TRACE(claimed);
    Bytes b = good_;
    put_u16(b, find_record(b, "POINT", "FRAMES").data, claimed);
    auto r = read(b);
    ASSERT_TRUE(r.ok()) << r.error().message();
    expect_intact(*r);
    EXPECT_TRUE(has_warning(
        *r, "POINT:FRAMES says " + std::to_string(claimed) + " frames but the data section holds"))
        << all_warnings(*r);
    EXPECT_TRUE(has_warning(*r, "header's frame range (1-20)")) << all_warnings(*r);
  }
}

TEST_F(C3dVendorQuirks, UnitNamesCutShortAreTheUnitTheyBegin) {
  // Peak's sample15_FP1: POINT:UNITS 'mete' (4 characters of "meters"): metres, not mm.
  const test::Record units = find_record(good_, "POINT", "UNITS");
  ASSERT_EQ(good_[units.type_byte + 1], 1);  // one dimension: the string length
  const std::size_t len = good_[units.type_byte + 2];
  ASSERT_GE(len, 2u);
  struct Case {
    const char* text;
    double metres;
  };
  // The writer's UNITS holds as many characters as "mm": cut every case to that length.
  for (const Case& c : {Case{"mete", 1.0}, Case{"mill", 0.001}, Case{"cent", 0.01}}) {
    SCOPED_TRACE(c.text);
    Bytes b = good_;
    // Widen the string in place: the record's own length byte, then 4 characters.
    if (len < 4) {
      // Rewrite the record with room for 4 characters: move everything after the UNITS data.
      const std::size_t grow = 4 - len;
      b.insert(b.begin() + static_cast<long>(units.data + len), grow, ' ');
      b[units.type_byte + 2] = 4;
      put_u16(b, units.offset_word, static_cast<std::uint16_t>(u16(b, units.offset_word) + grow));
      // The inserted bytes shift the data start: drop as many bytes of the section's zero tail.
      const std::size_t section_end = data_offset_ + grow;
      b.erase(b.begin() + static_cast<long>(section_end - grow),
              b.begin() + static_cast<long>(section_end));
    }
    std::copy(c.text, c.text + 4, b.begin() + static_cast<long>(units.data));
    auto r = read(b);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->source_units, c.text);
    EXPECT_NEAR(r->markers[1].x(4), 0.14 * 1000.0 * c.metres, 1e-5 * c.metres * 1000);
    EXPECT_TRUE(has_warning(*r, "a unit name cut short")) << all_warnings(*r);
  }
}

TEST_F(C3dVendorQuirks, AnEventGroupWithoutTimesFallsBackToTheHeaderEvents) {
  // sample18: EVENT:USED 6 but no EVENT:TIMES; the header's event table still holds the events.
  // Rename TIMES so the group no longer has it, and write two header events.
  Bytes b = good_;
  const test::Record times = find_record(b, "EVENT", "TIMES");
  b[times.start + 2] = 'X';         // "TIMES" -> "XIMES"
  constexpr std::size_t kWord = 2;  // header word n is at byte 2 (n - 1)
  put_u16(b, kWord * 149, 12345);   // word 150: events present
  put_u16(b, kWord * 150, 2);       // word 151: two events
  test::put_f32(b, kWord * 152, 0.07f);
  test::put_f32(b, kWord * 152 + 4, 0.12f);
  std::copy_n("LHS RTO ", 8, b.begin() + static_cast<long>(kWord * 198));
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->events.size(), 2u) << all_warnings(*r);
  EXPECT_EQ(r->events[0].label, "LHS");
  EXPECT_NEAR(r->events[1].time_s, 0.12, 1e-6);
  EXPECT_TRUE(has_warning(*r, "read the 2 events of the header")) << all_warnings(*r);
}

TEST_F(C3dVendorQuirks, WithoutYScreenTheUpAxisIsTheBodysLongAxis) {
  // BTS (sample28_dynamic) writes no POINT:Y_SCREEN and records Y up. A "body" of 6 markers 1.7 m
  // tall along y and 0.4 m wide: with Y_SCREEN gone, y is up; with it, the file's word stands.
  Capture body;
  body.rate_hz = 100;
  body.frames = 10;
  const float ys[] = {0.02f, 0.05f, 0.5f, 0.95f, 1.4f, 1.72f};
  for (int m = 0; m < 6; ++m) {
    Trajectory t;
    t.label = "P" + std::to_string(m + 1);
    for (std::size_t f = 0; f < body.frames; ++f) {
      t.xyz.insert(t.xyz.end(), {0.4f * static_cast<float>(m % 2) + 0.01f * static_cast<float>(f),
                                 ys[m], 0.1f * static_cast<float>(m % 3)});
    }
    body.markers.push_back(std::move(t));
  }
  const std::string path = dir_ + "/y_up.c3d";
  ASSERT_TRUE(write_c3d(body, path).ok());
  Bytes b = test::read_bytes(path);
  {
    auto r = read(b);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->up, UpAxis::kZ);  // the writer's Y_SCREEN says +Z
  }
  const test::Record y_screen = find_record(b, "POINT", "Y_SCREEN");
  b[y_screen.start + 2] = 'W';  // "Y_SCREEN" -> "W_SCREEN": the parameter is gone
  auto r = read(b);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->up, UpAxis::kY);
  EXPECT_TRUE(has_warning(*r, "no POINT:Y_SCREEN; the markers spread furthest along y"))
      << all_warnings(*r);
  // The same body standing along z keeps Z without Y_SCREEN, and without a warning.
  for (Trajectory& t : body.markers) {
    for (std::size_t fr = 0; fr < body.frames; ++fr)
      std::swap(t.xyz[3 * fr + 1], t.xyz[3 * fr + 2]);
  }
  ASSERT_TRUE(write_c3d(body, path).ok());
  Bytes z_up = test::read_bytes(path);
  z_up[find_record(z_up, "POINT", "Y_SCREEN").start + 2] = 'W';
  auto z = read(z_up);
  ASSERT_TRUE(z.ok()) << z.error().message();
  EXPECT_EQ(z->up, UpAxis::kZ);
  EXPECT_FALSE(has_warning(*z, "Y_SCREEN")) << all_warnings(*z);
}

}  // namespace
}  // namespace holostep::io
