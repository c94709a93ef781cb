// Every developer C3D file reads, and matches the ground truth in its folder's SOURCE.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

Capture must_read(const std::string& path) {
  auto r = read_c3d(path);
  EXPECT_TRUE(r.ok()) << r.error().message();
  return r.ok() ? std::move(r).value() : Capture{};
}

std::size_t valid_frames(const Capture& c, const std::string& label) {
  const Trajectory* t = c.find_marker(label);
  if (t == nullptr) return 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < t->frames(); ++f) n += t->valid(f);
  return n;
}

// Same labels, same missing samples, coordinates within `tol` metres (plus float32 resolution of
// metre values, ~2e-7 m near 2 m).
void expect_same_points(const Capture& a, const Capture& b, double tol) {
  ASSERT_EQ(a.frames, b.frames);
  ASSERT_EQ(a.markers.size(), b.markers.size());
  double worst = 0;
  for (std::size_t m = 0; m < a.markers.size(); ++m) {
    ASSERT_EQ(a.markers[m].label, b.markers[m].label);
    for (std::size_t f = 0; f < a.frames; ++f) {
      ASSERT_EQ(a.markers[m].valid(f), b.markers[m].valid(f)) << a.markers[m].label << " " << f;
      if (!a.markers[m].valid(f)) continue;
      for (int k = 0; k < 3; ++k) {
        worst = std::max(
            worst, std::abs(double(a.markers[m].xyz[3 * f + k]) - b.markers[m].xyz[3 * f + k]));
      }
    }
  }
  EXPECT_LE(worst, tol > 0 ? tol + 1e-6 : 0.0);
}

struct Expected {
  const char* context;
  const char* label;
  double capture_s;  // SOURCE.md: seconds from capture frame 1
};

void expect_events(const Capture& c, const std::vector<Expected>& expected) {
  ASSERT_EQ(c.events.size(), expected.size());
  const double t0 = (c.first_frame - 1) / c.rate_hz;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(c.events[i].context, expected[i].context) << i;
    EXPECT_EQ(c.events[i].label, expected[i].label) << i;
    EXPECT_NEAR(c.events[i].time_s, expected[i].capture_s - t0, 1e-3) << i;
  }
}

float median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(C3dSharedFiles, Sample01FourEncodingsHoldTheSameTrial) {
  HOLOSTEP_SHARED_FILE(pi, "c3d-org-samples/Sample01_Eb015pi.c3d");
  HOLOSTEP_SHARED_FILE(pr, "c3d-org-samples/Sample01_Eb015pr.c3d");
  HOLOSTEP_SHARED_FILE(vi, "c3d-org-samples/Sample01_Eb015vi.c3d");
  HOLOSTEP_SHARED_FILE(vr, "c3d-org-samples/Sample01_Eb015vr.c3d");
  const Capture a = must_read(pi), b = must_read(pr), c = must_read(vi), d = must_read(vr);
  EXPECT_EQ(a.processor, "intel");
  EXPECT_EQ(a.point_storage, "integer");
  EXPECT_EQ(b.point_storage, "float");
  EXPECT_EQ(c.processor, "dec");
  EXPECT_EQ(c.point_storage, "integer");
  EXPECT_EQ(d.processor, "dec");
  EXPECT_EQ(d.point_storage, "float");
  EXPECT_EQ(a.markers.size(), 26u);
  EXPECT_EQ(a.frames, 450u);
  EXPECT_DOUBLE_EQ(a.rate_hz, 50.0);
  const double step = 0.0833333 / 1000;  // POINT:SCALE 0.0833 mm, in metres
  expect_same_points(a, b, step);
  expect_same_points(a, c, step);
  expect_same_points(a, d, step);
  EXPECT_EQ(a.force_plates.size(), 2u);
  EXPECT_EQ(d.force_plates.size(), 2u);
}

TEST(C3dSharedFiles, Sample02FourVariantsAgreeWithinOneScaleStep) {
  HOLOSTEP_SHARED_FILE(pc_int, "c3d-org-samples/Sample02_pc_int.c3d");
  HOLOSTEP_SHARED_FILE(pc_real, "c3d-org-samples/Sample02_pc_real.c3d");
  HOLOSTEP_SHARED_FILE(dec_int, "c3d-org-samples/Sample02_dec_int.c3d");
  HOLOSTEP_SHARED_FILE(dec_real, "c3d-org-samples/Sample02_dec_real.c3d");
  const Capture a = must_read(pc_int), b = must_read(pc_real), c = must_read(dec_int),
                d = must_read(dec_real);
  for (const Capture* x : {&a, &b, &c, &d}) {
    EXPECT_EQ(x->markers.size(), 36u);
    EXPECT_EQ(x->frames, 89u);
    EXPECT_EQ(x->first_frame, 1);
    EXPECT_DOUBLE_EQ(x->rate_hz, 50.0);
    EXPECT_DOUBLE_EQ(x->analog_rate_hz, 200.0);
    EXPECT_EQ(x->analogs.size(), 16u);
    EXPECT_EQ(x->up, UpAxis::kZ);  // POINT:Y_SCREEN = +Z
    ASSERT_FALSE(x->markers.empty());
    EXPECT_EQ(valid_frames(*x, "RFT1"), 61u);
  }
  const double step = 0.281182 / 1000;
  expect_same_points(a, b, step);
  expect_same_points(a, c, step);
  expect_same_points(a, d, step);
  // Analog values agree too (integer raw vs float raw, same scaling).
  for (std::size_t ch = 0; ch < 16; ++ch) {
    for (std::size_t i = 0; i < a.analogs[ch].values.size(); ++i) {
      ASSERT_NEAR(a.analogs[ch].values[i], d.analogs[ch].values[i], 1e-3) << ch << " " << i;
    }
  }
  // Header events (no EVENT group): RHS at 0.38 s is the first of them.
  ASSERT_GE(a.events.size(), 8u);
  EXPECT_EQ(a.events[0].label, "RHS");
  EXPECT_NEAR(a.events[0].time_s, 0.38, 1e-6);
}

TEST(C3dSharedFiles, Sample08MovedSectionsReadIdentically) {
  HOLOSTEP_SHARED_FILE(ta, "c3d-org-samples/Sample08_TESTAPI.c3d");
  HOLOSTEP_SHARED_FILE(tb, "c3d-org-samples/Sample08_TESTBPI.c3d");
  HOLOSTEP_SHARED_FILE(tc, "c3d-org-samples/Sample08_TESTCPI.c3d");
  HOLOSTEP_SHARED_FILE(td, "c3d-org-samples/Sample08_TESTDPI.c3d");
  const Capture a = must_read(ta);
  EXPECT_EQ(a.frames, 450u);
  EXPECT_EQ(a.markers.size(), 26u);
  for (const auto& other : {tb, tc, td}) {
    const Capture b = must_read(other);
    expect_same_points(a, b, 0.0);
    ASSERT_EQ(b.analogs.size(), a.analogs.size());
    for (std::size_t ch = 0; ch < a.analogs.size(); ++ch) {
      EXPECT_EQ(b.analogs[ch].values, a.analogs[ch].values);
    }
  }
}

TEST(C3dSharedFiles, PiGFlatFootMatchesSource) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d");
  const Capture c = must_read(path);
  EXPECT_EQ(c.processor, "intel");
  EXPECT_EQ(c.point_storage, "float");
  EXPECT_DOUBLE_EQ(c.rate_hz, 100.0);
  EXPECT_EQ(c.frames, 315u);
  EXPECT_EQ(c.first_frame, 148);
  EXPECT_EQ(c.markers.size() + c.computed.size(), 193u);  // header word 2
  EXPECT_FALSE(c.computed.empty());
  for (const auto& t : c.computed) EXPECT_NE(t.kind, "marker") << t.label;
  for (const char* foot : {"LHEE", "LTOE", "LANK", "RHEE", "RTOE", "RANK"}) {
    EXPECT_EQ(valid_frames(c, foot), 315u) << foot;
  }
  EXPECT_DOUBLE_EQ(c.analog_rate_hz, 1000.0);
  EXPECT_EQ(c.analogs.size(), 38u);
  ASSERT_EQ(c.force_plates.size(), 2u);
  EXPECT_EQ(c.force_plates[0].type, 2);
  expect_events(c, {{"Right", "Foot Strike", 1.530},
                    {"Left", "Foot Strike", 2.020},
                    {"Right", "Foot Off", 2.120},
                    {"Right", "Foot Strike", 2.540},
                    {"Left", "Foot Off", 2.650},
                    {"Left", "Foot Strike", 3.050},
                    {"Right", "Foot Off", 3.140},
                    {"Right", "Foot Strike", 3.570},
                    {"Left", "Foot Off", 3.660},
                    {"Left", "Foot Strike", 4.050},
                    {"Right", "Foot Off", 4.170},
                    {"Right", "Foot Strike", 4.590}});
  // Heel height in metres (mm → m applied): PiG heels sit a few cm above the floor.
  const Trajectory* heel = c.find_marker("LHEE");
  ASSERT_NE(heel, nullptr);
  EXPECT_GT(heel->z(0), 0.0);
  EXPECT_LT(heel->z(0), 0.5);
}

TEST(C3dSharedFiles, FunctionalWalkUnsignedAnalogAndEvents) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/FunctionalWalk.c3d");
  const Capture c = must_read(path);
  EXPECT_DOUBLE_EQ(c.rate_hz, 120.0);
  EXPECT_EQ(c.frames, 438u);
  EXPECT_EQ(c.first_frame, 480);
  EXPECT_EQ(c.markers.size() + c.computed.size(), 146u);
  for (const char* foot : {"LHEE", "LTOE", "LANK", "RHEE", "RTOE", "RANK"}) {
    EXPECT_EQ(valid_frames(c, foot), 438u) << foot;
  }
  EXPECT_DOUBLE_EQ(c.analog_rate_hz, 1080.0);
  EXPECT_EQ(c.analogs.size(), 36u);
  ASSERT_EQ(c.force_plates.size(), 3u);
  // ANALOG:FORMAT UNSIGNED: with unsigned raw and OFFSET the unloaded plates read near 0 N
  // (groundtruth-dev.json baselines 5.96, -0.98, 2.64 N), not about -2930 N.
  for (const auto& plate : c.force_plates) {
    ASSERT_GE(plate.vertical_channel, 0);
    EXPECT_LT(std::abs(median(c.analogs[plate.vertical_channel].values)), 20.0f);
  }
  expect_events(c, {{"Right", "Foot Strike", 4.525},
                    {"Left", "Foot Off", 4.621},
                    {"Left", "Foot Strike", 5.050},
                    {"Right", "Foot Off", 5.158},
                    {"Right", "Foot Strike", 5.583},
                    {"Left", "Foot Off", 5.708},
                    {"Left", "Foot Strike", 6.117},
                    {"Right", "Foot Off", 6.225},
                    {"Right", "Foot Strike", 6.642},
                    {"Left", "Foot Off", 6.758},
                    {"Left", "Foot Strike", 7.183}});
  // groundtruth-dev.json gives the same events as t_s (from the file's first frame).
  EXPECT_NEAR(c.events[0].time_s, 0.53333, 1e-4);
  EXPECT_NEAR(c.events.back().time_s, 3.19167, 1e-4);
}

TEST(C3dSharedFiles, SubLabelsDecIntegerWithPrefixedLabels) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/sub_labels.c3d");
  const Capture c = must_read(path);
  EXPECT_EQ(c.processor, "dec");
  EXPECT_EQ(c.point_storage, "integer");
  EXPECT_DOUBLE_EQ(c.rate_hz, 60.0);
  EXPECT_EQ(c.frames, 333u);
  EXPECT_EQ(c.markers.size() + c.computed.size(), 114u);
  EXPECT_DOUBLE_EQ(c.analog_rate_hz, 1200.0);
  EXPECT_EQ(c.analogs.size(), 36u);
  EXPECT_EQ(c.force_plates.size(), 2u);
  // Prefixes are kept; validity counts from SOURCE.md.
  EXPECT_EQ(valid_frames(c, "Matt:RANK"), 267u);
  EXPECT_EQ(valid_frames(c, "Matt:LANK"), 226u);
  EXPECT_EQ(valid_frames(c, "Matt:LHEE"), 0u);
  EXPECT_EQ(valid_frames(c, "Matt:RHEE"), 0u);
  EXPECT_NE(c.find_marker("Matt:LTOE"), nullptr);
  expect_events(c, {{"Left", "Foot Strike", 1.041},
                    {"Right", "Foot Off", 1.433},
                    {"Right", "Foot Strike", 1.883},
                    {"Left", "Foot Off", 2.067},
                    {"Left", "Foot Strike", 2.467},
                    {"Right", "Foot Off", 2.733},
                    {"Right", "Foot Strike", 3.200},
                    {"Left", "Foot Off", 3.267}});
}

TEST(C3dSharedFiles, OpenSimWalking2) {
  HOLOSTEP_SHARED_FILE(path, "opensim-core-gait/walking2.c3d");
  const Capture c = must_read(path);
  EXPECT_EQ(c.processor, "intel");
  EXPECT_EQ(c.point_storage, "float");
  EXPECT_DOUBLE_EQ(c.rate_hz, 250.0);
  EXPECT_EQ(c.frames, 1249u);
  EXPECT_EQ(c.markers.size(), 44u);
  EXPECT_DOUBLE_EQ(c.analog_rate_hz, 2000.0);
  EXPECT_EQ(c.analogs.size(), 12u);
  for (const auto& a : c.analogs) EXPECT_EQ(a.values.size(), 1249u * 8);
  ASSERT_EQ(c.force_plates.size(), 2u);
  EXPECT_EQ(c.force_plates[1].channels, (std::vector<int>{6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(c.force_plates[1].vertical_channel, 8);
  EXPECT_TRUE(c.events.empty());  // EVENT group with USED = 0
  EXPECT_EQ(valid_frames(c, "RCAL"), 508u);
}

TEST(C3dSharedFiles, EpflSteppingTrialsInMetres) {
  for (const char* trial : {"epfl-stepping-subject12/101.c3d", "epfl-stepping-subject12/102.c3d",
                            "epfl-stepping-subject12/16.c3d"}) {
    HOLOSTEP_SHARED_FILE(path, trial);
    const Capture c = must_read(path);
    EXPECT_DOUBLE_EQ(c.rate_hz, 480.0) << trial;
    EXPECT_GE(c.frames, 1100u);
    EXPECT_LE(c.frames, 2000u);
    ASSERT_EQ(c.markers.size(), 19u);
    for (int m = 0; m < 19; ++m) {
      char label[8];
      std::snprintf(label, sizeof label, "M%03d", m);
      EXPECT_EQ(c.markers[m].label, label);
    }
    EXPECT_EQ(c.source_units, "mm");
    EXPECT_EQ(c.up, UpAxis::kZ);
    for (const char* foot : {"M000", "M001", "M002", "M003", "M006", "M007", "M008", "M009"}) {
      EXPECT_EQ(valid_frames(c, foot), c.frames) << trial << " " << foot;
    }
    // Every trial ends near the same pose: pelvis about (-0.08, -0.20) m (SOURCE.md).
    const std::size_t last = c.frames - 1;
    const Trajectory* l = c.find_marker("M012");
    const Trajectory* r = c.find_marker("M013");
    const double px = (l->x(last) + r->x(last)) / 2, py = (l->y(last) + r->y(last)) / 2;
    EXPECT_NEAR(px, -0.08, 0.15) << trial;
    EXPECT_NEAR(py, -0.20, 0.15) << trial;
    EXPECT_GT(l->z(last), 0.7);  // a pelvis marker is ~1 m high, not ~1000
    EXPECT_LT(l->z(last), 1.3);
  }
}

TEST(C3dSharedFiles, EpflBodyCalibrationIsOneFrame) {
  HOLOSTEP_SHARED_FILE(path, "epfl-stepping-subject12/Body.c3d");
  const Capture c = must_read(path);
  EXPECT_EQ(c.frames, 1u);
  EXPECT_EQ(c.markers.size(), 19u);
  for (const auto& m : c.markers) EXPECT_TRUE(m.valid(0)) << m.label;
}

}  // namespace
}  // namespace holostep::io
