// Malformed BVH files: each must fail with its own reason, naming the file and the line.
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
    "HIERARCHY",                                                                 // 1
    "ROOT Hips",                                                                 // 2
    "{",                                                                         // 3
    "  OFFSET 0 0 0",                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",  // 5
    "  JOINT Knee",                                                              // 6
    "  {",                                                                       // 7
    "    OFFSET 0 -40 0",                                                        // 8
    "    CHANNELS 3 Zrotation Yrotation Xrotation",                              // 9
    "    End Site",                                                              // 10
    "    {",                                                                     // 11
    "      OFFSET 0 -45 0",                                                      // 12
    "    }",                                                                     // 13
    "  }",                                                                       // 14
    "}",                                                                         // 15
    "MOTION",                                                                    // 16
    "Frames: 2",                                                                 // 17
    "Frame Time: 0.01",                                                          // 18
    "0 90 0 0 0 0 0 0 0",                                                        // 19
    "1 90 0 10 20 30 5 0 0"};                                                    // 20

struct BadCase {
  const char* name;
  std::string content;
  const char* where;
  const char* reason;
};

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::string with(std::size_t line, const std::string& text) {
  auto lines = kGood;
  lines[line - 1] = text;
  return join(lines);
}

std::string without(std::size_t line) {
  auto lines = kGood;
  lines.erase(lines.begin() + static_cast<long>(line) - 1);
  return join(lines);
}

std::string inserted(std::size_t before, const std::string& text) {
  auto lines = kGood;
  lines.insert(lines.begin() + static_cast<long>(before) - 1, text);
  return join(lines);
}

TEST(BvhBadInput, TheGoodBaseFileReads) {
  const std::string path = test::temp_dir("bvh_bad") + "/good.bvh";
  std::ofstream(path, std::ios::binary) << join(kGood);
  const auto r = read_bvh(path, BvhReadOptions{0.01, {}});
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->frames, 2u);
  EXPECT_EQ(r->markers.size(), 3u);  // Hips, Knee, Knee_End
}

TEST(BvhBadInput, EachMalformationHasItsOwnMessage) {
  const std::string full = join(kGood);
  const std::vector<BadCase> cases = {
      {"missing_close_brace", without(14), "line 15",
       "unbalanced braces: MOTION reached with 1 block(s) still open ('Hips' opened at line 2)"},
      {"extra_close_brace", inserted(16, "}"), "line 16, column 1",
       "unbalanced braces: '}' without a matching '{'"},
      {"unknown_channel", with(9, "    CHANNELS 3 Zrotation Wrotation Xrotation"),
       "line 9, column 26", "unknown channel name 'Wrotation' in joint 'Knee'"},
      {"channel_count", with(9, "    CHANNELS 3 Zrotation Yrotation"), "line 9, column 5",
       "CHANNELS of 'Knee' says 3 but lists 2 channel names"},
      {"frames_too_many", with(17, "Frames: 3"), "line 20",
       "Frames count mismatch: 'Frames: 3' but the file has 2 motion rows"},
      {"frames_too_few", with(17, "Frames: 1"), "line 20",
       "more motion rows than 'Frames: 1' (line 17)"},
      {"negative_frame_time", with(18, "Frame Time: -0.01"), "line 18",
       "Frame Time must be positive, found '-0.01'"},
      {"zero_frame_time", with(18, "Frame Time: 0"), "line 18",
       "Frame Time must be positive, found '0'"},
      {"too_few_values", with(19, "0 90 0 0 0 0 0 0"), "line 19",
       "too few values: motion row 1 (frame 0) has 8 values, expected 9"},
      {"too_many_values", with(20, "1 90 0 10 20 30 5 0 0 7"), "line 20",
       "too many values: motion row 2 (frame 1) has 10 values, expected 9"},
      {"truncated_in_motion", full.substr(0, full.size() - 8), "line 20",
       "truncated: file ends inside motion row 2 (frame 1) has 6 values"},
      {"truncated_in_hierarchy", join({kGood.begin(), kGood.begin() + 8}), "line 8",
       "truncated: file ends inside the HIERARCHY with 2 block(s) still open"},
      {"non_numeric_value", with(20, "1 90 0 10 abc 30 5 0 0"), "line 20, column 11",
       "non-numeric text 'abc' where a channel value of frame 1 should be a number"},
      {"nan_value", with(19, "0 nan 0 0 0 0 0 0 0"), "line 19, column 3",
       "a channel value of frame 0 is not a finite number ('nan')"},
      {"missing_hierarchy", without(1), "line 1", "expected 'HIERARCHY'"},
      {"short_offset", with(8, "    OFFSET 0 -40"), "line 8, column 5",
       "OFFSET of 'Knee' needs 3 numbers on its line, found 2"},
      {"missing_frames_line", without(17), "line 17", "expected 'Frames: <count>' after MOTION"},
      {"frames_not_a_number", with(17, "Frames: lots"), "line 17",
       "Frames must be a non-negative integer, found 'lots'"},
      {"stray_keyword", with(4, "  OFSET 0 0 0"), "line 4, column 3",
       "unexpected 'OFSET' in joint 'Hips'"},
  };
  const std::string dir = test::temp_dir("bvh_bad");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + ".bvh";
    std::ofstream(path, std::ios::binary) << c.content;
    test::expect_line_error(read_bvh(path), path, c.where, c.reason);
  }
}

}  // namespace
}  // namespace holostep::io
