#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

const AnalogChannel* find_analog(const Capture& c, const std::string& label) {
  for (const auto& a : c.analogs) {
    if (a.label == label) return &a;
  }
  return nullptr;
}

using Window = std::pair<double, double>;

// Spans where |force| > threshold for at least 50 ms, timed from the file's own time column (first
// and last sample above threshold), as groundtruth-dev.json defines a contact. The 50 ms rule drops
// the left foot's 40 ms touch-down cut off by the end of the record at 2.46 s.
std::vector<Window> contacts(const std::vector<float>& force, const std::vector<float>& time,
                             double threshold) {
  constexpr double kMinimumS = 0.050;
  std::vector<Window> out;
  bool in = false;
  for (std::size_t i = 0; i < force.size(); ++i) {
    const bool loaded = std::abs(force[i]) > threshold;
    if (loaded && !in) out.push_back({time[i], time[i]});
    if (loaded) out.back().second = time[i];
    in = loaded;
  }
  std::erase_if(out, [&](const Window& w) { return w.second - w.first < kMinimumS; });
  return out;
}

void expect_windows(const std::vector<Window>& got, const std::vector<Window>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    // Ground truth is given to the millisecond; one 600 Hz sample is 1.7 ms.
    EXPECT_NEAR(got[i].first, want[i].first, 0.002) << "window " << i;
    EXPECT_NEAR(got[i].second, want[i].second, 0.002) << "window " << i;
  }
}

TEST(MotReader, OpenSimGrfGivesPlatesAndTheReferenceContacts) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/subject01_walk1_grf.mot");
  const auto r = read_mot(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.format, "mot");
  EXPECT_EQ(c.frames, 1501u);
  // 1500 steps over 0..2.5 s: 600 Hz, although each printed step says 0.0017 (588 Hz).
  EXPECT_NEAR(c.rate_hz, 600.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.analog_rate_hz, c.rate_hz);
  EXPECT_EQ(c.up, UpAxis::kY);
  ASSERT_EQ(c.analogs.size(), 19u);  // 18 data columns + the time column
  for (const auto& a : c.analogs) EXPECT_EQ(a.values.size(), 1501u) << a.label;
  const AnalogChannel* time = find_analog(c, "time");
  ASSERT_NE(time, nullptr);
  EXPECT_FLOAT_EQ(time->values.front(), 0.0f);
  EXPECT_FLOAT_EQ(time->values.back(), 2.5f);
  EXPECT_EQ(c.analogs[0].label, "ground_force_vx");  // column order kept

  ASSERT_EQ(c.force_plates.size(), 2u);
  const ForcePlate& right = c.force_plates[0];
  const ForcePlate& left = c.force_plates[1];
  EXPECT_EQ(c.analogs[right.vertical_channel].label, "ground_force_vy");
  EXPECT_EQ(c.analogs[left.vertical_channel].label, "1_ground_force_vy");
  ASSERT_EQ(right.channels.size(), 9u);
  EXPECT_EQ(c.analogs[right.channels[3]].label, "ground_force_px");
  EXPECT_EQ(c.analogs[right.channels[8]].label, "ground_torque_z");
  EXPECT_EQ(c.analogs[left.channels[6]].label, "1_ground_torque_x");
  EXPECT_EQ(c.analogs[right.vertical_channel].unit, "N");

  expect_windows(contacts(c.analogs[right.vertical_channel].values, time->values, 20.0),
                 {{0.000, 0.163}, {0.618, 1.408}, {1.853, 2.500}});
  expect_windows(contacts(c.analogs[left.vertical_channel].values, time->values, 20.0),
                 {{0.000, 0.787}, {1.247, 2.017}});
}

TEST(MotReader, StoWithoutCountsAndWithSpacesReads) {
  const std::string path = test::temp_dir("mot_reader") + "/angles.sto";
  std::ofstream(path) << "Coordinates\nversion=1\ninDegrees=no\nendheader\n"
                         "time pelvis_tilt knee_angle_r\n"
                         "0.5  0.1 -0.2\n"
                         "0.75 0.2 -0.3\n"
                         "1.0  +0.3 -4e-1\n\n";
  const auto r = read_mot(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.format, "sto");
  EXPECT_EQ(c.source_units, "rad");
  EXPECT_EQ(c.frames, 3u);
  EXPECT_DOUBLE_EQ(c.rate_hz, 4.0);
  ASSERT_EQ(c.analogs.size(), 3u);
  EXPECT_EQ(c.analogs[1].label, "knee_angle_r");
  EXPECT_FLOAT_EQ(c.analogs[1].values[2], -0.4f);
  EXPECT_FLOAT_EQ(c.analogs[2].values[0], 0.5f);  // time kept, starting where the file starts
  EXPECT_TRUE(c.force_plates.empty());
}

TEST(MotReader, OldSimmHeaderAndNanSamples) {
  const std::string dir = test::temp_dir("mot_reader");
  const std::string path = dir + "/simm.mot";
  std::ofstream(path) << "simm\ndatacolumns 3\ndatarows 3\nrange 0 1\nendheader\n"
                         "time\tr_heel_x\tr_heel_y\n"
                         "0\t1\t2\n0.5\tNaN\tnan\n1\t5\t6\n";
  const auto r = read_mot(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->frames, 3u);
  EXPECT_TRUE(std::isnan(r->analogs[0].values[1]));  // OpenSim's NaN = sample not available
  EXPECT_FLOAT_EQ(r->analogs[1].values[2], 6.0f);
  // The declared datarows is checked like nRows.
  std::ofstream(dir + "/short.mot") << "simm\ndatarows 4\nendheader\ntime\ta\n0\t1\n1\t2\n";
  const auto s = read_mot(dir + "/short.mot");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().reason.find("nRows=4 but the file has 2 data rows"), std::string::npos);
  // A NaN time cannot be placed on the time axis.
  std::ofstream(dir + "/nan_time.mot") << "endheader\ntime\ta\n0\t1\nnan\t2\n";
  const auto t = read_mot(dir + "/nan_time.mot");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().where, "line 4, column 1");
  EXPECT_NE(t.error().reason.find("column 'time' is not a finite number"), std::string::npos);
}

}  // namespace
}  // namespace holostep::io
