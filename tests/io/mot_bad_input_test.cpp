// Malformed OpenSim .mot tables: each must fail with its own reason, naming the file and the line.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/io/text_lines.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

const std::vector<std::string> kGood = {
    "bad_grf.mot",                                              // 1
    "version=1",                                                // 2
    "nRows=3",                                                  // 3
    "nColumns=4",                                               // 4
    "inDegrees=yes",                                            // 5
    "endheader",                                                // 6
    "time\tground_force_vx\tground_force_vy\tground_force_vz",  // 7
    "0\t1.5\t700\t-3",                                          // 8
    "0.0017\t1.6\t710\t-3.1",                                   // 9
    "0.0033\t1.7\t720\t-3.2"};                                  // 10

using BadCase = test::BadTextCase;

std::vector<std::string> with(std::size_t line, const std::string& text) {
  return test::with_line(kGood, line, text);
}

std::vector<std::string> without(std::size_t line) { return test::without_line(kGood, line); }

std::string join(const std::vector<std::string>& lines) { return test::join_lines(lines); }

TEST(MotBadInput, TheGoodBaseFileReads) {
  const std::string path = test::temp_dir("mot_bad") + "/good.mot";
  std::ofstream(path, std::ios::binary) << join(kGood);
  const auto r = read_mot(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->frames, 3u);
  EXPECT_EQ(r->force_plates.size(), 1u);
}

TEST(MotBadInput, EachMalformationHasItsOwnMessage) {
  const std::vector<BadCase> cases = {
      {"missing_endheader", without(6), "line 9", "missing 'endheader'"},
      {"row_column_count", with(9, "0.0017\t1.6\t710"), "line 9",
       "column count mismatch: row has 3 values, the label row (line 7) has 4 columns"},
      {"row_extra_column", with(10, "0.0033\t1.7\t720\t-3.2\t9"), "line 10",
       "column count mismatch: row has 5 values"},
      {"ncolumns_mismatch", with(4, "nColumns=5"), "line 7",
       "column count mismatch: nColumns=5 but the label row has 4 labels"},
      {"nrows_mismatch", with(3, "nRows=4"), "line 10", "nRows=4 but the file has 3 data rows"},
      {"nrows_not_a_number", with(3, "nRows=many"), "line 3",
       "nRows must be a non-negative integer, found 'many'"},
      {"non_numeric_value", with(8, "0\t1.5\tseven\t-3"), "line 8, column 7",
       "non-numeric text 'seven' where column 'ground_force_vy' should be a number"},
      {"infinite_value", with(10, "0.0033\t1.7\t-inf\t-3.2"), "line 10, column 12",
       "column 'ground_force_vy' is not a finite number ('-inf')"},
      {"time_backwards", with(10, "0.0010\t1.7\t720\t-3.2"), "line 10", "time goes backwards"},
      {"first_column_not_time", with(7, "t\tground_force_vx\tground_force_vy\tground_force_vz"),
       "line 7, column 1", "the first column must be 'time', found 't'"},
      {"no_labels", {"x", "endheader", ""}, "line 3", "no column label row after 'endheader'"},
  };
  const std::string dir = test::temp_dir("mot_bad");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + ".mot";
    std::ofstream(path, std::ios::binary) << join(c.lines);
    test::expect_line_error(read_mot(path), path, c.where, c.reason);
  }
}

}  // namespace
}  // namespace holostep::io
