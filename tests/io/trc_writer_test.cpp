#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

// A capture with awkward content: negative and large coordinates, a marker missing in some frames,
// a first frame other than 1 and a non-integer rate.
Capture synthetic_capture() {
  Capture c;
  c.rate_hz = 119.88;
  c.frames = 250;
  c.first_frame = 17;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int m = 0; m < 5; ++m) {
    Trajectory t;
    t.label = std::to_string(m);
    t.label.insert(0, 1, 'M');
    if (m == 3) t.label += ".Toe Tip";
    for (std::size_t f = 0; f < c.frames; ++f) {
      const double s = static_cast<double>(f) / c.rate_hz;
      const bool missing = m == 2 && (f % 11 == 3 || f >= 240);
      t.xyz.push_back(missing ? nan : static_cast<float>(3.2 * std::sin(2.1 * s + m)));
      t.xyz.push_back(missing ? nan : static_cast<float>(0.05 + 0.01 * m + 0.001 * f));
      t.xyz.push_back(missing ? nan : static_cast<float>(-12.5 + 0.37 * s * m));
    }
    c.markers.push_back(std::move(t));
  }
  return c;
}

void expect_same_markers(const Capture& a, const Capture& b, double tolerance_m) {
  ASSERT_EQ(a.frames, b.frames);
  ASSERT_EQ(a.markers.size(), b.markers.size());
  for (std::size_t m = 0; m < a.markers.size(); ++m) {
    const Trajectory& p = a.markers[m];
    const Trajectory& q = b.markers[m];
    EXPECT_EQ(p.label, q.label);
    for (std::size_t f = 0; f < a.frames; ++f) {
      ASSERT_EQ(p.valid(f), q.valid(f)) << p.label << " frame " << f;
      if (!p.valid(f)) continue;
      for (int k = 0; k < 3; ++k) {
        ASSERT_NEAR(p.xyz[3 * f + k], q.xyz[3 * f + k], tolerance_m) << p.label << " " << f;
      }
    }
  }
}

TEST(TrcWriter, SyntheticRoundTripKeepsValuesAndGaps) {
  const Capture c = synthetic_capture();
  const std::string path = test::temp_dir("trc_writer") + "/synthetic.trc";
  const auto w = write_trc(c, path);
  ASSERT_TRUE(w.ok()) << w.error().message();
  const auto r = read_trc(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->source_units, "mm");
  EXPECT_DOUBLE_EQ(r->rate_hz, c.rate_hz);
  EXPECT_EQ(r->first_frame, 17);
  EXPECT_TRUE(r->warnings.empty()) << r->warnings.front();  // Time column agrees with the rate
  // float metres -> mm with 6 decimals -> float metres: float rounding only (~1e-6 at 12 m).
  expect_same_markers(c, r.value(), 1e-6);
}

TEST(TrcWriter, OpenSimFileRoundTripsWithinAMicrometre) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/subject01_walk1.trc");
  const auto original = read_trc(path);
  ASSERT_TRUE(original.ok()) << original.error().message();
  const std::string out = test::temp_dir("trc_writer") + "/walk.trc";
  ASSERT_TRUE(write_trc(original.value(), out).ok());
  const auto again = read_trc(out);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->first_frame, original->first_frame);
  EXPECT_DOUBLE_EQ(again->rate_hz, original->rate_hz);
  expect_same_markers(original.value(), again.value(), 1e-6);
}

TEST(TrcWriter, WritesV4HeaderInMillimetres) {
  const Capture c = synthetic_capture();
  const std::string path = test::temp_dir("trc_writer") + "/header.trc";
  ASSERT_TRUE(write_trc(c, path).ok());
  std::ifstream in(path);
  std::string line1, line2, line3;
  std::getline(in, line1);
  std::getline(in, line2);
  std::getline(in, line3);
  EXPECT_EQ(line1, "PathFileType\t4\t(X/Y/Z)\theader.trc");
  EXPECT_EQ(line2.substr(0, 33), "DataRate\tCameraRate\tNumFrames\tNum");
  EXPECT_EQ(line3, "119.88\t119.88\t250\t5\tmm\t119.88\t17\t250");
}

TEST(TrcWriter, RejectsWhatTrcCannotHold) {
  const std::string dir = test::temp_dir("trc_writer");
  Capture c = synthetic_capture();
  c.markers[1].label = "bad\tlabel";
  auto w = write_trc(c, dir + "/tab.trc");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message().find("tab"), std::string::npos);
  c = synthetic_capture();
  c.markers[0].xyz.resize(30);
  w = write_trc(c, dir + "/short.trc");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().reason.find("has 10 frames, the capture has 250"), std::string::npos);
  c = synthetic_capture();
  c.rate_hz = 0.0;
  EXPECT_FALSE(write_trc(c, dir + "/rate.trc").ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/rate.trc"));  // nothing half-written
}

}  // namespace
}  // namespace holostep::io
