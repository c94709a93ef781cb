// Malformed TRC files: each must fail with its own reason, naming the file and the line. (What
// other writers do that is not malformed, NaN samples, NumFrames off, names spaced differently, is
// in trc_opensim_layouts_test.cpp.)
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/io/text_lines.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

// Lines 1-9 of a valid file (line 6 is the blank line OpenSim writes before the data).
const std::vector<std::string> kGood = {
    "PathFileType\t4\t(X/Y/Z)\tbad.trc",
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames",
    "100\t100\t3\t2\tmm\t100\t1\t3",
    "Frame#\tTime\tHeel\t\t\tToe\t\t\t",
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2",
    "",
    "1\t0.00\t1\t2\t3\t4\t5\t6\t",
    "2\t0.01\t1.5\t2.5\t3.5\t4.5\t5.5\t6.5\t",
    "3\t0.02\t1\t2\t3\t\t\t\t"};

using BadCase = test::BadTextCase;

std::vector<std::string> with(std::size_t line, const std::string& text) {
  return test::with_line(kGood, line, text);
}

std::vector<std::string> without(std::size_t line) { return test::without_line(kGood, line); }

std::string join(const std::vector<std::string>& lines) { return test::join_lines(lines); }

TEST(TrcBadInput, TheGoodBaseFileReads) {
  const std::string path = test::temp_dir("trc_bad") + "/good.trc";
  std::ofstream(path, std::ios::binary) << join(kGood);
  const auto r = read_trc(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->frames, 3u);
  EXPECT_FALSE(r->markers[1].valid(2));
}

TEST(TrcBadInput, EachMalformationHasItsOwnMessage) {
  const std::vector<BadCase> cases = {
      {"missing_path_line", without(1), "line 1",
       "missing header line: expected 'PathFileType ...'"},
      {"missing_field_names", without(2), "line 2",
       "missing header line: expected the header field names"},
      {"missing_axis_row", without(5), "line 5",
       "missing header line: expected the coordinate label row (X1 Y1 Z1 ...)"},
      {"nummarkers_mismatch", with(3, "100\t100\t3\t3\tmm\t100\t1\t3"), "line 4",
       "NumMarkers says 3 but the marker name row names 2"},
      {"non_numeric_field", with(8, "2\t0.01\t1.5\t2.5\t3.5\t4.5\t5.5x\t6.5\t"),
       "line 8, column 24", "non-numeric text '5.5x' where y of marker Toe should be a number"},
      {"comma_decimal", with(8, "2\t0.01\t1,5\t2.5\t3.5\t4.5\t5.5\t6.5\t"), "line 8, column 8",
       "non-numeric text '1,5' where x of marker Heel should be a number"},
      {"inf_coordinate", with(7, "1\t0.00\tinf\t2\t3\t4\t5\t6\t"), "line 7, column 8",
       "x of marker Heel is not a finite number ('inf')"},
      {"names_fewer_than_nummarkers", with(4, "Frame#\tTime\tHeel\t\t\t\t\t\t"), "line 4",
       "NumMarkers says 2 but the marker name row names 1"},
      {"zero_data_rate", with(3, "0\t100\t3\t2\tmm\t100\t1\t3"), "line 3, column 1",
       "DataRate must be positive, found '0'"},
      {"negative_data_rate", with(3, "-60\t100\t3\t2\tmm\t100\t1\t3"), "line 3, column 1",
       "DataRate must be positive, found '-60'"},
      {"non_numeric_rate", with(3, "fast\t100\t3\t2\tmm\t100\t1\t3"), "line 3, column 1",
       "non-numeric text 'fast' where DataRate should be a number"},
      {"unknown_units", with(3, "100\t100\t3\t2\tinch\t100\t1\t3"), "line 3, column 13",
       "unknown Units 'inch' (expected mm, cm or m)"},
      {"truncated_row", with(8, "2\t0.01\t1.5\t2.5\t3.5"), "line 8",
       "truncated row: 5 of 8 fields"},
      {"too_many_fields", with(7, "1\t0.00\t1\t2\t3\t4\t5\t6\t7"), "line 7, column 20",
       "row has 9 fields, more than the 8 that NumMarkers 2 allows"},
      {"bad_frame_number", with(8, "two\t0.01\t1.5\t2.5\t3.5\t4.5\t5.5\t6.5"), "line 8, column 1",
       "non-numeric text 'two' where Frame# (an integer) should be a number"},
      {"empty_file", {}, "line 1", "missing header line: expected 'PathFileType ...'"},
  };
  const std::string dir = test::temp_dir("trc_bad");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + ".trc";
    std::ofstream(path, std::ios::binary) << join(c.lines);
    test::expect_line_error(read_trc(path), path, c.where, c.reason);
  }
}

TEST(TrcBadInput, MissingFileNamesThePath) {
  const std::string path = test::temp_dir("trc_bad") + "/does_not_exist.trc";
  const auto r = read_trc(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, path);
  EXPECT_NE(r.error().reason.find("cannot open file"), std::string::npos);
}

}  // namespace
}  // namespace holostep::io
