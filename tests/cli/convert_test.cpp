// `holostep convert`: C3D to CSV and TRC, read back and compared with the capture read directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  cells.push_back(cur);
  return cells;
}

template <typename T>
T parse_number(const std::string& s) {
  T v{};
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(res.ec == std::errc() && res.ptr == s.data() + s.size()) << "'" << s << "'";
  return v;
}

// Files in `dir` other than `keep`: leftovers of a non-atomic write would show up here.
std::vector<std::string> other_files(const std::string& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) {
      out.push_back(name);
    }
  }
  return out;
}

TEST(ConvertCliTest, C3dToCsvEqualsTheCaptureCoordinates) {
  // sub_labels: DEC integer data with gaps, so empty cells are exercised too.
  HOLOSTEP_SHARED_FILE(input, "btkdata-c3d/sub_labels.c3d");
  const std::string dir = temp_dir("convert_csv");
  const std::string out = dir + "/sub_labels.csv";
  const CliRun run = run_holostep({"convert", input, out}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(other_files(dir, {"sub_labels.csv", "stdout.txt", "stderr.txt"}),
            std::vector<std::string>{});

  auto capture = io::read_c3d(input);
  ASSERT_TRUE(capture) << capture.error().message();
  std::ifstream csv(out);
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const auto header = split_commas(line);
  ASSERT_EQ(header.size(), 2 + 3 * capture->markers.size());
  EXPECT_EQ(header[0], "frame");
  EXPECT_EQ(header[1], "time_s");
  for (std::size_t m = 0; m < capture->markers.size(); ++m) {
    EXPECT_EQ(header[2 + 3 * m], capture->markers[m].label + "_x");
    EXPECT_EQ(header[4 + 3 * m], capture->markers[m].label + "_z");
  }
  std::size_t rows = 0, empty_cells = 0;
  while (std::getline(csv, line)) {
    const std::size_t f = rows++;
    ASSERT_LT(f, capture->frames);
    const auto cells = split_commas(line);
    ASSERT_EQ(cells.size(), header.size()) << "row " << f;
    EXPECT_EQ(parse_number<long>(cells[0]), capture->first_frame + static_cast<long>(f));
    EXPECT_NEAR(parse_number<double>(cells[1]), static_cast<double>(f) / capture->rate_hz, 1e-12);
    for (std::size_t m = 0; m < capture->markers.size(); ++m) {
      const auto& t = capture->markers[m];
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string& cell = cells[2 + 3 * m + k];
        if (!t.valid(f)) {
          EXPECT_TRUE(cell.empty()) << t.label << " frame " << f;
          ++empty_cells;
          continue;
        }
        // Shortest round-trip text: the float comes back bit for bit.
        ASSERT_EQ(parse_number<float>(cell), t.xyz[3 * f + k]) << t.label << " frame " << f;
      }
    }
  }
  EXPECT_EQ(rows, capture->frames);
  EXPECT_EQ(rows, 333u);  // SOURCE.md
  EXPECT_GT(empty_cells, 0u);
}

TEST(ConvertCliTest, C3dToTrcReadsBackWithinAMicrometre) {
  HOLOSTEP_SHARED_FILE(input, "btkdata-c3d/sub_labels.c3d");
  const std::string dir = temp_dir("convert_trc");
  const std::string out = dir + "/sub_labels.trc";
  const CliRun run = run_holostep({"convert", input, out}, dir);
  ASSERT_EQ(run.status, 0) << run.err;

  auto original = io::read_c3d(input);
  ASSERT_TRUE(original) << original.error().message();
  auto back = io::read_trc(out);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->format, "trc");
  EXPECT_EQ(back->frames, original->frames);
  EXPECT_DOUBLE_EQ(back->rate_hz, original->rate_hz);
  ASSERT_EQ(back->markers.size(), original->markers.size());
  double worst = 0.0;
  for (std::size_t m = 0; m < original->markers.size(); ++m) {
    const auto& a = original->markers[m];
    const auto& b = back->markers[m];
    ASSERT_EQ(b.label, a.label);
    for (std::size_t f = 0; f < original->frames; ++f) {
      ASSERT_EQ(b.valid(f), a.valid(f)) << a.label << " frame " << f;
      if (!a.valid(f)) {
        continue;
      }
      for (std::size_t k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(static_cast<double>(b.xyz[3 * f + k]) - a.xyz[3 * f + k]));
      }
    }
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(ConvertCliTest, FormatOptionOverridesTheExtension) {
  HOLOSTEP_SHARED_FILE(input, "opensim-core-gait/subject01_walk1.trc");
  const std::string dir = temp_dir("convert_format");
  const std::string out = dir + "/walk.txt";
  const CliRun run = run_holostep({"convert", input, out, "--format", "csv"}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream csv(out);
  std::string header;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_EQ(header.rfind("frame,time_s,R.ASIS_x,R.ASIS_y,R.ASIS_z,", 0), 0u) << header;
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) {
    ++rows;
  }
  EXPECT_EQ(rows, 151u);  // SOURCE.md: 151 frames
}

TEST(ConvertCliTest, UnknownOutputFormatWritesNothing) {
  HOLOSTEP_SHARED_FILE(input, "opensim-core-gait/subject01_walk1.trc");
  const std::string dir = temp_dir("convert_unknown");
  const CliRun run = run_holostep({"convert", input, dir + "/walk.xlsx"}, dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("walk.xlsx"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir + "/walk.xlsx"));
}

TEST(ConvertCliTest, BadInputLeavesAnExistingOutputUntouched) {
  const std::string dir = temp_dir("convert_bad");
  const std::string input = dir + "/broken.c3d";
  std::ofstream(input, std::ios::binary) << std::string(700, '\x01');
  const std::string out = dir + "/out.csv";
  std::ofstream(out) << "previous contents\n";
  const CliRun run = run_holostep({"convert", input, out}, dir);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(input), std::string::npos) << run.err;
  EXPECT_EQ(slurp(out), "previous contents\n");
  EXPECT_EQ(other_files(dir, {"broken.c3d", "out.csv", "stdout.txt", "stderr.txt"}),
            std::vector<std::string>{});
}

TEST(ConvertCliTest, UnwritableOutputIsAnError) {
  HOLOSTEP_SHARED_FILE(input, "opensim-core-gait/subject01_walk1.trc");
  const std::string dir = temp_dir("convert_unwritable");
  const CliRun run = run_holostep({"convert", input, dir + "/no/such/dir/out.csv"}, dir);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("out.csv"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace holostep::test
