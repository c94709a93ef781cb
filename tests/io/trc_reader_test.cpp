#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

std::string write_text(const std::string& name, const std::string& content) {
  std::string path = test::temp_dir("trc_reader") + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

float min_y(const Trajectory& t) {
  float lowest = std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f < t.frames(); ++f) {
    if (t.valid(f)) lowest = std::min(lowest, t.y(f));
  }
  return lowest;
}

TEST(TrcReader, OpenSimGaitMatchesSourceNotes) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/subject01_walk1.trc");
  const auto r = read_trc(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.format, "trc");
  EXPECT_DOUBLE_EQ(c.rate_hz, 60.0);
  EXPECT_EQ(c.frames, 151u);
  EXPECT_EQ(c.first_frame, 1);
  EXPECT_NEAR(c.duration_s(), 2.5, 1e-12);
  EXPECT_EQ(c.up, UpAxis::kY);
  EXPECT_EQ(c.source_units, "mm");
  ASSERT_EQ(c.markers.size(), 41u);
  EXPECT_EQ(c.markers.front().label, "R.ASIS");
  EXPECT_EQ(c.markers.back().label, "Top.Head");
  EXPECT_TRUE(c.warnings.empty());
  for (const char* name : {"R.Heel", "L.Heel", "R.Midfoot.Sup", "L.Midfoot.Lat", "R.Toe.Tip",
                           "L.Toe.Tip", "R.Toe.Lat", "L.Toe.Med", "R.ASIS", "L.ASIS", "V.Sacral"}) {
    const Trajectory* m = c.find_marker(name);
    ASSERT_NE(m, nullptr) << name;
    ASSERT_EQ(m->frames(), 151u) << name;
    // The trailing tab on every row is not a missing marker: all samples are present.
    for (std::size_t f = 0; f < m->frames(); ++f) ASSERT_TRUE(m->valid(f)) << name << " " << f;
  }
  // SOURCE.md: the lowest heel Y is 56-59 mm (the markers sit on the shoe), so mm became metres.
  const float right = min_y(*c.find_marker("R.Heel"));
  const float left = min_y(*c.find_marker("L.Heel"));
  EXPECT_GT(right, 0.056f);
  EXPECT_LT(right, 0.059f);
  EXPECT_GT(left, 0.056f);
  EXPECT_LT(left, 0.059f);
  // Y is up: the head is far above the heels.
  EXPECT_GT(min_y(*c.find_marker("Top.Head")), 1.5f);
}

TEST(TrcReader, ScalesUnitsAndTreatsEmptyFieldsAsMissing) {
  const std::string body =
      "Frame#\tTime\tA\t\t\tB\t\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n"
      "\n"
      "7\t0.0\t1.5\t2\t-3\t\t\t\t\n"
      "8\t0.5\t+4\t5e1\t6\t10\t\t30\t\n";
  for (const auto& [units, scale] :
       {std::pair<std::string, double>{"mm", 0.001}, {"cm", 0.01}, {"m", 1.0}}) {
    std::string text =
        "PathFileType\t4\t(X/Y/Z)\tx.trc\n"
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
        "OrigNumFrames\n2\t2\t2\t2\t";
    text += units;
    text += "\t2\t7\t2\n";
    text += body;
    const std::string path = write_text("units_" + units + ".trc", text);
    const auto r = read_trc(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    EXPECT_EQ(c.source_units, units);
    EXPECT_EQ(c.frames, 2u);
    EXPECT_EQ(c.first_frame, 7);  // from the first Frame#, not assumed to be 1
    EXPECT_DOUBLE_EQ(c.rate_hz, 2.0);
    const Trajectory& a = c.markers[0];
    const Trajectory& b = c.markers[1];
    EXPECT_FLOAT_EQ(a.x(0), static_cast<float>(1.5 * scale));
    EXPECT_FLOAT_EQ(a.z(0), static_cast<float>(-3 * scale));
    EXPECT_FLOAT_EQ(a.x(1), static_cast<float>(4 * scale));
    EXPECT_FLOAT_EQ(a.y(1), static_cast<float>(50 * scale));
    EXPECT_FALSE(b.valid(0));  // all three empty
    EXPECT_TRUE(std::isnan(b.y(0)) && std::isnan(b.z(0)));
    EXPECT_FALSE(b.valid(1));  // one empty coordinate makes the whole sample missing
    EXPECT_TRUE(std::isnan(b.z(1)));
  }
}

TEST(TrcReader, MatchesHeaderFieldsByNameInAnyOrder) {
  const std::string path =
      write_text("v3.trc",
                 "PathFileType\t3\t(X/Y/Z)\tv3.trc\n"
                 "NumMarkers\tUnits\tNumFrames\tDataRate\n1\tmm\t1\t100\n"
                 "Frame#\tTime\tHeel\n\t\tX1\tY1\tZ1\n1\t0\t1000\t2000\t3000\n");
  const auto r = read_trc(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_DOUBLE_EQ(r->rate_hz, 100.0);
  ASSERT_EQ(r->markers.size(), 1u);
  EXPECT_FLOAT_EQ(r->markers[0].z(0), 3.0f);
}

TEST(TrcReader, OptionalHeaderValuesMayBeLeftOff) {
  const std::string header =
      "PathFileType\t4\t(X/Y/Z)\tx.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\n";
  const std::string body = "Frame#\tTime\tP\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n";
  const auto ok = read_trc(write_text("short_header.trc", header + "50\t50\t1\t1\tm\n" + body));
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_DOUBLE_EQ(ok->rate_hz, 50.0);
  // Units is required: its value missing is an error naming line 3.
  const auto bad = read_trc(write_text("no_units.trc", header + "50\t50\t1\t1\n" + body));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "line 3");
  EXPECT_NE(bad.error().reason.find("header value for 'Units' is missing"), std::string::npos);
}

TEST(TrcReader, WarnsWhenTimeColumnDisagreesWithRate) {
  const std::string path = write_text(
      "time.trc",
      "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n10\t10\t3\t1\tm\n"
      "Frame#\tTime\tP\n\t\tX1\tY1\tZ1\n1\t0\t0\t0\t0\n2\t0.1\t0\t0\t0\n3\t0.5\t0\t0\t0\n");
  const auto r = read_trc(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("line 8"), std::string::npos) << r->warnings[0];
  EXPECT_NE(r->warnings[0].find("disagrees with DataRate"), std::string::npos);
}

// keep_marker: the kept markers come out exactly as in a full read, whatever form each row takes
// (plain rows go the one-pass way, the others field by field), and the others are not read.
TEST(TrcReader, KeptMarkersMatchAFullReadWhateverTheRowForm) {
  const std::string header =
      "PathFileType\t4\t(X/Y/Z)\tk.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t6\t3\tmm\n"
      "Frame#\tTime\tA\t\t\tB\t\t\tC\t\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\t\n";
  const std::string rows =
      "1\t0.00\t617.247620\t-1055.2\t170.78\t1\t2\t3\t4.5\t-5.5\t6\t\n"  // plain
      "2\t0.01\t1\t2\t3\t1\t2\t3\t\t\t\t\t\n"                            // C missing
      "3\t0.02\t+4\t5e1\t 6 \t1\t2\t3\t7\t8\t9\n"                        // forms, no tail
      "4\t0.03\t1\t\t3\t1\t2\t3\t0.000000\t-0.0\t12345678901234567890.5\n"
      "5\t0.04\t1\t2\t3\t1\t2\t3\t1\t2\t3\t\t\t\n"   // trailing tabs
      "6\t0.05\t-7.25\t8\t9\t1\t2\t3\t1\t2\t3\r\n";  // CRLF
  const std::string path = write_text("keep.trc", header + rows);
  const auto full = read_trc(path);
  ASSERT_TRUE(full.ok()) << full.error().message();
  TrcReadOptions options;
  options.keep_marker = [](const std::string& label) { return label != "B"; };
  const auto part = read_trc(path, options);
  ASSERT_TRUE(part.ok()) << part.error().message();
  ASSERT_EQ(part->markers.size(), 2u);
  EXPECT_EQ(part->frames, 6u);
  for (const Trajectory& t : part->markers) {
    const Trajectory* f = full->find_marker(t.label);
    ASSERT_NE(f, nullptr) << t.label;
    ASSERT_EQ(t.xyz.size(), f->xyz.size());
    for (std::size_t i = 0; i < t.xyz.size(); ++i) {
      const bool both_nan = std::isnan(t.xyz[i]) && std::isnan(f->xyz[i]);
      EXPECT_TRUE(both_nan || t.xyz[i] == f->xyz[i]) << t.label << " " << i;
    }
  }
  EXPECT_EQ(part->find_marker("B"), nullptr);
  const Trajectory& a = *part->find_marker("A");
  EXPECT_FLOAT_EQ(a.x(0), 0.61724762f);
  EXPECT_FLOAT_EQ(a.y(2), 0.05f);
  EXPECT_FLOAT_EQ(a.z(2), 0.006f);
  EXPECT_FALSE(a.valid(3));
  EXPECT_FLOAT_EQ(a.x(5), -0.00725f);
  EXPECT_FALSE(part->find_marker("C")->valid(1));
  EXPECT_FLOAT_EQ(part->find_marker("C")->z(3), 12345678901234567.8905f);
}

// A skipped marker's columns are not parsed, but every row still needs its field count, and a
// kept marker's bad value is still named.
TEST(TrcReader, SkippedColumnsAreCountedButNotParsed) {
  const std::string header =
      "PathFileType\t4\t(X/Y/Z)\ts.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t2\t2\tm\n"
      "Frame#\tTime\tA\t\t\tB\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n";
  TrcReadOptions keep_a;
  keep_a.keep_marker = [](const std::string& label) { return label == "A"; };
  const std::string bad_b = write_text("bad_b.trc", header +
                                                        "1\t0\t1\t2\t3\tx\t2\t3\n"
                                                        "2\t0.01\t1\t2\t3\t1\t2\t3\n");
  const auto part = read_trc(bad_b, keep_a);
  ASSERT_TRUE(part.ok()) << part.error().message();
  EXPECT_FLOAT_EQ(part->markers[0].z(1), 3.0f);
  const auto full = read_trc(bad_b);
  ASSERT_FALSE(full.ok());
  EXPECT_EQ(full.error().where, "line 6, column 11");
  EXPECT_NE(full.error().reason.find("x of marker B"), std::string::npos) << full.error().reason;

  const std::string short_row = write_text("short_row.trc", header +
                                                                "1\t0\t1\t2\t3\t1\t2\n"
                                                                "2\t0.01\t1\t2\t3\t1\t2\t3\n");
  const auto cut = read_trc(short_row, keep_a);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().where, "line 6");
  EXPECT_NE(cut.error().reason.find("truncated row: 7 of 8 fields"), std::string::npos)
      << cut.error().reason;

  const std::string bad_a = write_text("bad_a.trc", header +
                                                        "1\t0\t1\t2\t3\t1\t2\t3\n"
                                                        "2\t0.01\t1\t2,5\t3\t1\t2\t3\n");
  const auto named = read_trc(bad_a, keep_a);
  ASSERT_FALSE(named.ok());
  EXPECT_EQ(named.error().where, "line 7, column 10");
  EXPECT_NE(named.error().reason.find("y of marker A"), std::string::npos) << named.error().reason;
}

// On the shared treadmill take: the analysis's read keeps the feet, pelvis and head markers, bit
// for bit as a full read has them.
TEST(TrcReader, AnalysisReadOfTheOpenSimTakeMatchesAFullRead) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/subject01_walk1.trc");
  const auto full = read_trc(path);
  ASSERT_TRUE(full.ok()) << full.error().message();
  TrcReadOptions options;
  options.keep_marker = [](const std::string& label) {
    return label.find("Toe") != std::string::npos;
  };
  const auto part = read_trc(path, options);
  ASSERT_TRUE(part.ok()) << part.error().message();
  ASSERT_EQ(part->markers.size(), 6u);
  for (const Trajectory& t : part->markers) {
    const Trajectory* f = full->find_marker(t.label);
    ASSERT_NE(f, nullptr) << t.label;
    EXPECT_EQ(t.xyz, f->xyz) << t.label;
  }
}

}  // namespace
}  // namespace holostep::io
