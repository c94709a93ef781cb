#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::vector<std::string>> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(split_commas(line));
  return rows;
}

float to_float(const std::string& s) {
  float v = 0.0f;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(res.ec == std::errc() && res.ptr == s.data() + s.size()) << s;
  return v;
}

Capture small_capture() {
  Capture c;
  c.rate_hz = 100.0;
  c.frames = 4;
  c.first_frame = 3;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.markers.push_back(
      {"Heel", {0.1f, 0.2f, 0.3f, 1e-7f, -2.5f, 3.0f, nan, nan, nan, 1.f, 2.f, 3.f}, {}, "marker"});
  c.markers.push_back({"Toe,Tip",
                       {4.f, 5.f, 6.f, 7.f, 8.f, 9.f, 10.f, 11.f, 12.f, 13.f, 14.f, 0.123456789f},
                       {},
                       "marker"});
  return c;
}

TEST(CsvWriter, ColumnsFollowMarkerOrderAndMissingIsEmpty) {
  const Capture c = small_capture();
  const std::string path = test::temp_dir("csv_writer") + "/small.csv";
  const auto w = write_csv(c, path);
  ASSERT_TRUE(w.ok()) << w.error().message();
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "frame,time_s,Heel_x,Heel_y,Heel_z,\"Toe,Tip_x\",\"Toe,Tip_y\",\"Toe,Tip_z\"");
  std::string row;
  std::getline(in, row);
  EXPECT_EQ(row, "3,0,0.1,0.2,0.3,4,5,6");
  std::getline(in, row);
  std::getline(in, row);
  EXPECT_EQ(row, "5,0.02,,,,10,11,12");  // frame 2 of Heel is missing
}

TEST(CsvWriter, ReparsedValuesEqualTheCaptureExactly) {
  HOLOSTEP_SHARED_FILE(trc, "opensim-core-gait/subject01_walk1.trc");
  const auto r = read_trc(trc);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  const std::string path = test::temp_dir("csv_writer") + "/walk.csv";
  ASSERT_TRUE(write_csv(c, path).ok());
  const auto rows = read_rows(path);
  ASSERT_EQ(rows.size(), c.frames + 1);
  ASSERT_EQ(rows[0].size(), 2 + 3 * c.markers.size());
  EXPECT_EQ(rows[0][2], c.markers[0].label + "_x");
  EXPECT_EQ(rows[0].back(), c.markers.back().label + "_z");
  for (std::size_t f = 0; f < c.frames; ++f) {
    const auto& cells = rows[f + 1];
    ASSERT_EQ(cells.size(), rows[0].size());
    EXPECT_EQ(std::stol(cells[0]), c.first_frame + static_cast<long>(f));
    EXPECT_NEAR(std::stod(cells[1]), f / c.rate_hz, 1e-12);
    for (std::size_t m = 0; m < c.markers.size(); ++m) {
      for (int k = 0; k < 3; ++k) {
        // Shortest round-trip text: the float comes back bit for bit.
        ASSERT_EQ(to_float(cells[2 + 3 * m + k]), c.markers[m].xyz[3 * f + k]);
      }
    }
  }
}

TEST(CsvWriter, RejectsInconsistentCapture) {
  Capture c = small_capture();
  c.markers[1].xyz.pop_back();
  const auto w = write_csv(c, test::temp_dir("csv_writer") + "/bad.csv");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().reason.find("Toe,Tip"), std::string::npos);
}

}  // namespace
}  // namespace holostep::io
