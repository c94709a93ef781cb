// TRC as OpenSim and its tools write it (../shared/data/opensim-trc-corpus), each layout pinned on
// a small synthetic file: runs of tabs and padded header values, a name row shifted against the
// coordinate row, names with no spacer columns and a coordinate row without leading tabs, NaN in
// any letter case (and space-padded) or empty fields for a missing sample, and a NumFrames that
// disagrees with the rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

const char* const kKeys =
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames";

std::string write_text(const std::string& name, const std::string& content) {
  std::string path = test::temp_dir("trc_layouts") + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

bool has_warning(const Capture& c, const std::string& fragment) {
  return std::any_of(c.warnings.begin(), c.warnings.end(),
                     [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

// Two markers A (x = 1, 2, 3 mm per frame) and B (x = 10, 20, 30), three frames, in mm.
const char* const kRows =
    "1\t0.00\t1\t0\t0\t10\t0\t0\n"
    "2\t0.01\t2\t0\t0\t20\t0\t0\n"
    "3\t0.02\t3\t0\t0\t30\t0\t0\n";

void expect_two_markers(const Result<Capture>& r) {
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->markers.size(), 2u);
  EXPECT_EQ(r->markers[0].label, "A");
  EXPECT_EQ(r->markers[1].label, "B");
  ASSERT_EQ(r->frames, 3u);
  EXPECT_NEAR(r->markers[0].x(2), 0.003, 1e-9);
  EXPECT_NEAR(r->markers[1].x(1), 0.020, 1e-9);
}

TEST(TrcOpenSimLayouts, PaddedAndTabRunHeaderValues) {
  // constraintTest.trc: "PathFileType  4" with spaces, right-aligned values; dataWithEformat.trc:
  // runs of trailing tabs; and a value row padded with extra tabs between its values.
  const std::string text =
      std::string("PathFileType  4\t(X/Y/Z) C:\\lab\\x.trc\t\t\t\t\n") + kKeys + "\t\t\t\t\t\n" +
      "  100.0\t\t  100.0\t\t      3\t\t      2\t\tmm\t\t  100.0\t\t 1\t\t 3\t\t\n" +
      "Frame#\tTime\tA\t\t\tB\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + kRows;
  const auto r = read_trc(write_text("padded.trc", text));
  expect_two_markers(r);
  EXPECT_DOUBLE_EQ(r->rate_hz, 100.0);
  EXPECT_TRUE(r->warnings.empty());
}

TEST(TrcOpenSimLayouts, NameRowShiftedAgainstTheCoordinateRow) {
  // subject01_synthetic_marker_data.trc: an empty third column, then a name every second column;
  // the coordinate row starts one column later than the data, the header rows are wider.
  const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tshifted.trc\n") + kKeys +
                           "\n100\t100\t3\t2\tmm\t100\t1\t3\n" +
                           "Frame#\tTime\t\tA\t\tB\t\t\t\t\n\t\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n" +
                           kRows;
  expect_two_markers(read_trc(write_text("shifted.trc", text)));
}

TEST(TrcOpenSimLayouts, NamesWithoutSpacerColumns) {
  // futureOrientationInverseKinematics.trc: "Frame#<tab>Time<tab>humerus<tab>ulna" and a
  // coordinate row with no leading tabs.
  const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tpacked.trc\n") + kKeys +
                           "\n100\t100\t3\t2\tmm\t100\t1\t3\n" +
                           "Frame#\tTime\tA\tB\nX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + kRows;
  expect_two_markers(read_trc(write_text("packed.trc", text)));
}

TEST(TrcOpenSimLayouts, NaNInAnyCaseAndEmptyFieldsAreMissingSamples) {
  // dataWithNaNsOfDifferentCases.trc and exampleFormat.trc: NaN / NAN / Nan / naN / nan, padded
  // with spaces, or empty fields; one non-finite coordinate makes the whole sample missing.
  const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tnan.trc\n") + kKeys +
                           "\n100\t100\t6\t2\tmm\t100\t1\t6\n" +
                           "Frame#\tTime\tA\t\t\tB\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"
                           "1\t0.00\tNaN\tNAN\tNan\t10\t0\t0\n"
                           "2\t0.01\t2\t0\t0\tnaN\tnan\tnan\n"
                           "3\t0.02\t  NaN \t0\t0\t30\t0\t0\n"
                           "4\t0.03\t\t\t\t40\t0\t0\n"
                           "5\t0.04\t5\tnan\t0\t50\t0\t0\n"
                           "6\t0.05\t6\t0\t0\t60\t0\t0";  // no newline at the end
  const auto r = read_trc(write_text("nan.trc", text));
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->frames, 6u);
  const Trajectory& a = r->markers[0];
  const Trajectory& b = r->markers[1];
  for (std::size_t f : {0u, 2u, 3u, 4u}) {
    EXPECT_FALSE(a.valid(f)) << f;
    EXPECT_TRUE(std::isnan(a.y(f)) && std::isnan(a.z(f))) << f;
  }
  EXPECT_TRUE(a.valid(1));
  EXPECT_TRUE(a.valid(5));
  EXPECT_FALSE(b.valid(1));
  EXPECT_NEAR(b.x(4), 0.05, 1e-9);
  EXPECT_NEAR(a.x(5), 0.006, 1e-9);
}

TEST(TrcOpenSimLayouts, InfinityIsStillAnError) {
  const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tinf.trc\n") + kKeys +
                           "\n100\t100\t1\t1\tmm\t100\t1\t1\n" +
                           "Frame#\tTime\tA\t\t\t\n\t\tX1\tY1\tZ1\n\n1\t0.00\t1\t-inf\t0\n";
  const auto r = read_trc(write_text("inf.trc", text));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("y of marker A is not a finite number ('-inf')"),
            std::string::npos)
      << r.error().message();
}

TEST(TrcOpenSimLayouts, NumFramesThatDisagreesWithTheRowsIsAWarning) {
  // abdbonepin.trc: NumFrames 3514 for 1991 whole rows; and the other way round.
  for (const char* declared : {"7", "2"}) {
    SCOPED_TRACE(declared);
    const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tframes.trc\n") + kKeys +
                             "\n100\t100\t" + declared + "\t2\tmm\t100\t1\t" + declared + "\n" +
                             "Frame#\tTime\tA\t\t\tB\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + kRows;
    const auto r = read_trc(write_text(std::string("frames") + declared + ".trc", text));
    expect_two_markers(r);
    EXPECT_TRUE(has_warning(
        r.value(), std::string("NumFrames says ") + declared + " but the file has 3 data rows"));
  }
}

TEST(TrcOpenSimLayouts, ARowCutShortIsStillAnError) {
  const std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tcut.trc\n") + kKeys +
                           "\n100\t100\t3\t2\tmm\t100\t1\t3\n" +
                           "Frame#\tTime\tA\t\t\tB\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"
                           "1\t0.00\t1\t0\t0\t10\t0\t0\n2\t0.01\t2\t0";
  const auto r = read_trc(write_text("cut.trc", text));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("truncated row"), std::string::npos) << r.error().message();
}

TEST(TrcOpenSimLayouts, ACoordinateRowOfAnotherCountIsAWarning) {
  // The data rows hold 2 markers as the names say; the coordinate row labels three.
  const std::string text =
      std::string("PathFileType\t4\t(X/Y/Z)\tcoords.trc\n") + kKeys +
      "\n100\t100\t3\t2\tmm\t100\t1\t3\n" +
      "Frame#\tTime\tA\t\t\tB\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\n\n" + kRows;
  const auto r = read_trc(write_text("coords.trc", text));
  expect_two_markers(r);
  EXPECT_TRUE(
      has_warning(r.value(), "the coordinate row labels 9 columns, the name row names 2 markers"));
}

TEST(TrcOpenSimLayouts, AZUpExportKeepsItsUpAxis) {
  // TRC says nothing of its axes: OpenSim writes Y up, Vicon and Cortex exports keep Z up. Five
  // markers of a 1.7 m body standing along z read as Z up (with a warning saying why); the same
  // along y keep OpenSim's Y; a layout that is no body (6 m wide) keeps Y too.
  const auto body = [](int up_axis, float height_m) {
    std::string text = std::string("PathFileType\t4\t(X/Y/Z)\tbody.trc\n") + kKeys +
                       "\n100\t100\t3\t5\tm\t100\t1\t3\n" +
                       "Frame#\tTime\tA\t\t\tB\t\t\tC\t\t\tD\t\t\tE\t\t\t\n"
                       "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\tX4\tY4\tZ4\tX5\tY5\tZ5\n\n";
    for (int f = 1; f <= 3; ++f) {
      text += std::to_string(f) + "\t" + std::to_string(0.01 * (f - 1));
      for (int m = 0; m < 5; ++m) {
        float p[3] = {0.1f * static_cast<float>(m % 2), 0.05f * static_cast<float>(m % 3), 0.0f};
        p[up_axis] = height_m * static_cast<float>(m) / 4.0f;
        for (float v : p) text += "\t" + std::to_string(v);
      }
      text += "\n";
    }
    return text;
  };
  const auto z = read_trc(write_text("z_up.trc", body(2, 1.7f)));
  ASSERT_TRUE(z.ok()) << z.error().message();
  EXPECT_EQ(z->up, UpAxis::kZ);
  EXPECT_TRUE(has_warning(z.value(), "the markers spread furthest along z"));
  const auto y = read_trc(write_text("y_up.trc", body(1, 1.7f)));
  ASSERT_TRUE(y.ok()) << y.error().message();
  EXPECT_EQ(y->up, UpAxis::kY);
  EXPECT_TRUE(y->warnings.empty());
  const auto wide = read_trc(write_text("wide.trc", body(0, 6.0f)));
  ASSERT_TRUE(wide.ok()) << wide.error().message();
  EXPECT_EQ(wide->up, UpAxis::kY);
}

}  // namespace
}  // namespace holostep::io
