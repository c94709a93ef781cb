// write_c3d → read_c3d in all six basic variants: values back within one POINT:SCALE step, invalid
// samples still missing, events/analogs/plates unchanged; plus a > 65535-frame take.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// 19 markers at 480 Hz moving on sinusoids of up to ~1.2 m, with gaps, residuals, three events,
// six analog channels at 960 Hz and one type-2 plate on them.
Capture synthetic_capture(std::size_t frames = 500, std::size_t markers = 19) {
  Capture c;
  c.format = "synthetic";
  c.rate_hz = 480;
  c.frames = frames;
  c.first_frame = 31;  // not 1, so event times must be shifted on write and back on read
  for (std::size_t m = 0; m < markers; ++m) {
    Trajectory t;
    t.label = "M" + std::to_string(100 + m).substr(1);
    t.xyz.resize(3 * frames);
    t.residual.resize(frames);
    for (std::size_t f = 0; f < frames; ++f) {
      const double s = static_cast<double>(f) / c.rate_hz;
      t.xyz[3 * f] = static_cast<float>(0.8 * std::sin(2.1 * s + 0.3 * m) - 0.1);
      t.xyz[3 * f + 1] = static_cast<float>(1.2 * std::cos(1.3 * s + 0.7 * m));
      t.xyz[3 * f + 2] = static_cast<float>(0.05 + 0.9 * (1 + std::sin(0.5 * s + m)) / 2);
      t.residual[f] = static_cast<float>(0.0005 * ((f + m) % 7));  // metres, 0 .. 3 mm
      if ((f + 3 * m) % 97 < 4) {                                  // gaps of four frames
        t.xyz[3 * f] = t.xyz[3 * f + 1] = t.xyz[3 * f + 2] = kNaN;
        t.residual[f] = -1;
      }
    }
    c.markers.push_back(std::move(t));
  }
  c.events = {
      {"Foot Strike", "Left", 0.125}, {"Foot Off", "Right", 0.4375}, {"Start", "General", 0.9}};
  c.analog_rate_hz = 960;
  for (int a = 0; a < 6; ++a) {
    AnalogChannel ch;
    ch.label = "FP1" + std::string(1, "XYZxyz"[a]);
    ch.unit = a < 3 ? "N" : "Nmm";
    for (std::size_t i = 0; i < 2 * frames; ++i) {
      ch.values.push_back(static_cast<float>((a + 1) * 100.0 * std::sin(0.01 * i + a)));
    }
    c.analogs.push_back(std::move(ch));
  }
  ForcePlate p;
  p.type = 2;
  p.channels = {0, 1, 2, 3, 4, 5};
  p.vertical_channel = 2;
  p.corners = {0.5f, 0.6f, 0, 0, 0.6f, 0, 0, 0, 0, 0.5f, 0, 0};
  p.origin = {1.0f, -2.0f, -40.0f};
  c.force_plates.push_back(p);
  return c;
}

struct Variant {
  C3dProcessor processor;
  C3dStorage storage;
  const char* processor_name;
  const char* storage_name;
};

class C3dRoundTrip : public ::testing::TestWithParam<Variant> {};

TEST_P(C3dRoundTrip, ValuesEventsAnalogsAndPlatesSurvive) {
  const Variant v = GetParam();
  const Capture in = synthetic_capture();
  const std::string path = test::temp_dir("c3d_round_trip") + "/take_" + v.processor_name + "_" +
                           v.storage_name + ".c3d";
  C3dWriteOptions opt;
  opt.processor = v.processor;
  opt.storage = v.storage;
  auto written = write_c3d(in, path, opt);
  ASSERT_TRUE(written.ok()) << written.error().message();
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& out = *r;

  EXPECT_EQ(out.format, "c3d");
  EXPECT_EQ(out.processor, v.processor_name);
  EXPECT_EQ(out.point_storage, v.storage_name);
  EXPECT_DOUBLE_EQ(out.rate_hz, 480.0);
  EXPECT_EQ(out.frames, in.frames);
  EXPECT_EQ(out.first_frame, 31);
  EXPECT_EQ(out.source_units, "mm");
  EXPECT_EQ(out.up, UpAxis::kZ);
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  ASSERT_EQ(out.markers.size(), in.markers.size());
  EXPECT_TRUE(out.computed.empty());

  // The writer picks POINT:SCALE = max |coord| / 32000 in mm; one step of it, in metres.
  float max_abs_mm = 0;
  for (const auto& m : in.markers) {
    for (float x : m.xyz) {
      if (!std::isnan(x)) max_abs_mm = std::max(max_abs_mm, std::abs(x) * 1000);
    }
  }
  const double step_m = max_abs_mm / 32000.0 / 1000.0;
  const double coord_tol = v.storage == C3dStorage::kFloat ? 1e-6 : step_m;
  std::size_t invalid = 0;
  for (std::size_t m = 0; m < in.markers.size(); ++m) {
    const Trajectory& a = in.markers[m];
    const Trajectory& b = out.markers[m];
    EXPECT_EQ(b.label, a.label);
    ASSERT_EQ(b.xyz.size(), a.xyz.size());
    ASSERT_EQ(b.residual.size(), a.residual.size());
    for (std::size_t f = 0; f < in.frames; ++f) {
      ASSERT_EQ(b.valid(f), a.valid(f)) << a.label << " frame " << f;
      if (!a.valid(f)) {
        ++invalid;
        EXPECT_TRUE(std::isnan(b.y(f)) && std::isnan(b.z(f)));
        EXPECT_LT(b.residual[f], 0);
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        ASSERT_NEAR(b.xyz[3 * f + k], a.xyz[3 * f + k], coord_tol) << a.label << " f" << f;
      }
      EXPECT_NEAR(b.residual[f], a.residual[f], step_m / 2 + 1e-7);
    }
  }
  EXPECT_GT(invalid, 100u);

  ASSERT_EQ(out.events.size(), in.events.size());
  for (std::size_t e = 0; e < in.events.size(); ++e) {
    EXPECT_EQ(out.events[e].label, in.events[e].label);
    EXPECT_EQ(out.events[e].context, in.events[e].context);
    EXPECT_NEAR(out.events[e].time_s, in.events[e].time_s, 1e-5);
  }

  EXPECT_DOUBLE_EQ(out.analog_rate_hz, 960.0);
  ASSERT_EQ(out.analogs.size(), in.analogs.size());
  for (std::size_t a = 0; a < in.analogs.size(); ++a) {
    EXPECT_EQ(out.analogs[a].label, in.analogs[a].label);
    EXPECT_EQ(out.analogs[a].unit, in.analogs[a].unit);
    ASSERT_EQ(out.analogs[a].values.size(), in.analogs[a].values.size());
    const double amp = (a + 1) * 100.0;
    const double tol = v.storage == C3dStorage::kFloat ? 1e-4 : amp / 32000.0;
    for (std::size_t i = 0; i < in.analogs[a].values.size(); ++i) {
      ASSERT_NEAR(out.analogs[a].values[i], in.analogs[a].values[i], tol) << "channel " << a;
    }
  }
  ASSERT_EQ(out.force_plates.size(), 1u);
  EXPECT_EQ(out.force_plates[0].type, 2);
  EXPECT_EQ(out.force_plates[0].channels, in.force_plates[0].channels);
  EXPECT_EQ(out.force_plates[0].vertical_channel, 2);
  ASSERT_EQ(out.force_plates[0].corners.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(out.force_plates[0].corners[k], in.force_plates[0].corners[k], 1e-6);
  }
  EXPECT_EQ(out.force_plates[0].origin, in.force_plates[0].origin);
}

INSTANTIATE_TEST_SUITE_P(
    AllVariants, C3dRoundTrip,
    ::testing::Values(Variant{C3dProcessor::kIntel, C3dStorage::kFloat, "intel", "float"},
                      Variant{C3dProcessor::kIntel, C3dStorage::kInteger, "intel", "integer"},
                      Variant{C3dProcessor::kDec, C3dStorage::kFloat, "dec", "float"},
                      Variant{C3dProcessor::kDec, C3dStorage::kInteger, "dec", "integer"},
                      Variant{C3dProcessor::kMips, C3dStorage::kFloat, "mips", "float"},
                      Variant{C3dProcessor::kMips, C3dStorage::kInteger, "mips", "integer"}),
    [](const auto& info) {
      return std::string(info.param.processor_name) + "_" + info.param.storage_name;
    });

TEST(C3dRoundTripLong, MoreThan65535FramesKeepTheirCountAndValues) {
  Capture in;
  in.rate_hz = 480;
  in.frames = 70001;
  in.first_frame = 1;
  for (int m = 0; m < 2; ++m) {
    Trajectory t;
    t.label = m == 0 ? "LTOE" : "RTOE";
    for (std::size_t f = 0; f < in.frames; ++f) {
      t.xyz.push_back(static_cast<float>(f) * 1e-5f + m);  // distinct per frame: catches offsets
      t.xyz.push_back(0.25f);
      t.xyz.push_back(static_cast<float>(m) * 0.1f);
    }
    in.markers.push_back(std::move(t));
  }
  in.events = {{"Foot Strike", "Left", 140.0}};  // past two minutes: minutes word is used
  for (auto storage : {C3dStorage::kFloat, C3dStorage::kInteger}) {
    const std::string path = test::temp_dir("c3d_long") + "/long.c3d";
    C3dWriteOptions opt;
    opt.storage = storage;
    ASSERT_TRUE(write_c3d(in, path, opt).ok());
    auto r = read_c3d(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->frames, 70001u);
    EXPECT_EQ(r->first_frame, 1);
    ASSERT_EQ(r->markers.size(), 2u);
    const double tol = storage == C3dStorage::kFloat ? 1e-6 : 1700.0 / 32000.0 / 1000.0 + 1e-7;
    for (std::size_t f : {std::size_t{0}, std::size_t{65534}, std::size_t{65535},
                          std::size_t{65536}, std::size_t{70000}}) {
      EXPECT_NEAR(r->markers[1].x(f), in.markers[1].x(f), tol) << "frame " << f;
      EXPECT_NEAR(r->markers[0].y(f), 0.25, tol);
    }
    ASSERT_EQ(r->events.size(), 1u);
    EXPECT_NEAR(r->events[0].time_s, 140.0, 1e-4);
  }
}

TEST(C3dRoundTripLong, FirstFrameBeyond65535Survives) {
  Capture in = synthetic_capture(50, 2);
  in.first_frame = 100000;
  const std::string path = test::temp_dir("c3d_first") + "/late.c3d";
  ASSERT_TRUE(write_c3d(in, path).ok());
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->first_frame, 100000);
  EXPECT_EQ(r->frames, 50u);
  ASSERT_EQ(r->events.size(), 3u);
  EXPECT_NEAR(r->events[0].time_s, 0.125, 1e-4);  // float seconds after ~208 s of capture clock
}

TEST(C3dRoundTripLong, ZeroBasedFirstFrameSurvives) {
  Capture in = synthetic_capture(50, 2);
  in.first_frame = 0;  // some writers count from 0
  const std::string path = test::temp_dir("c3d_first0") + "/zero.c3d";
  ASSERT_TRUE(write_c3d(in, path).ok());
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->first_frame, 0);
  ASSERT_EQ(r->events.size(), 3u);
  EXPECT_NEAR(r->events[0].time_s, 0.125, 1e-5);
}

TEST(C3dWriter, ExplicitScaleSetsTheIntegerStep) {
  const Capture in = synthetic_capture(100, 3);
  const std::string path = test::temp_dir("c3d_scale") + "/scaled.c3d";
  C3dWriteOptions opt;
  opt.storage = C3dStorage::kInteger;
  opt.point_scale = 0.1;  // mm per count
  ASSERT_TRUE(write_c3d(in, path, opt).ok());
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  double worst = 0;
  for (std::size_t f = 0; f < in.frames; ++f) {
    if (!in.markers[0].valid(f)) continue;
    worst = std::max(worst, std::abs(double(r->markers[0].x(f)) - in.markers[0].x(f)));
  }
  EXPECT_LE(worst, 0.05e-3 + 1e-7);  // half a 0.1 mm step
  EXPECT_GT(worst, 1e-6);            // and really quantised
  opt.point_scale = 0.01;            // 32767 counts = 0.33 m: too small for 1.2 m
  auto too_small = write_c3d(in, path, opt);
  ASSERT_FALSE(too_small.ok());
  EXPECT_NE(too_small.error().reason.find("too small"), std::string::npos);
}

TEST(C3dWriter, RejectsInconsistentCaptures) {
  const std::string path = test::temp_dir("c3d_reject") + "/bad.c3d";
  Capture no_rate = synthetic_capture(10, 1);
  no_rate.rate_hz = 0;
  auto a = write_c3d(no_rate, path);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().reason.find("rate"), std::string::npos);
  EXPECT_EQ(a.error().file, path);

  Capture short_marker = synthetic_capture(10, 2);
  short_marker.markers[1].xyz.resize(9);
  auto b = write_c3d(short_marker, path);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().reason.find("'M01' has 3 frames"), std::string::npos) << b.error().reason;

  Capture bad_analog = synthetic_capture(10, 1);
  bad_analog.analog_rate_hz = 700;  // not a multiple of 480
  auto c = write_c3d(bad_analog, path);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().reason.find("whole multiple"), std::string::npos);
}

TEST(C3dWriter, ManyLabelsSpillIntoLabels2AndComputedPointsStayApart) {
  Capture in;
  in.rate_hz = 100;
  in.frames = 3;
  for (int m = 0; m < 300; ++m) {
    Trajectory t;
    t.label = std::to_string(m);
    t.label.insert(t.label.begin(), 'P');  // not "P" + s: GCC 12 false -Wrestrict
    t.xyz = {0.001f * m, 0.5f, 1.0f, 0.001f * m, 0.5f, 1.0f, kNaN, kNaN, kNaN};
    in.markers.push_back(t);
  }
  Trajectory angle;
  angle.label = "LKneeAngles";
  angle.kind = "angle";
  angle.xyz = {10, 20, 30, 11, 21, 31, 12, 22, 32};
  in.computed.push_back(angle);
  const std::string path = test::temp_dir("c3d_labels") + "/many.c3d";
  ASSERT_TRUE(write_c3d(in, path).ok());
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->markers.size(), 300u);
  EXPECT_EQ(r->markers[299].label, "P299");
  EXPECT_NEAR(r->markers[299].x(1), 0.299, 1e-6);
  EXPECT_FALSE(r->markers[299].valid(2));
  ASSERT_EQ(r->computed.size(), 1u);
  EXPECT_EQ(r->computed[0].kind, "angle");
  EXPECT_NEAR(r->computed[0].z(2), 32.0, 1e-5);  // degrees: not scaled by POINT:UNITS
}

TEST(C3dRoundTripEmpty, ZeroFramesReadBackAsZeroFrames) {
  Capture in = synthetic_capture(0, 2);
  in.events.clear();
  const std::string path = test::temp_dir("c3d_empty") + "/empty.c3d";
  auto w = write_c3d(in, path);
  ASSERT_TRUE(w.ok()) << w.error().message();
  auto r = read_c3d(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->frames, 0u);
  ASSERT_EQ(r->markers.size(), 2u);
  EXPECT_TRUE(r->markers[0].xyz.empty());
}

TEST(C3dReader, AnalogCanBeSkipped) {
  const std::string path = test::temp_dir("c3d_noanalog") + "/take.c3d";
  ASSERT_TRUE(write_c3d(synthetic_capture(20, 2), path).ok());
  C3dReadOptions opt;
  opt.read_analog = false;
  auto r = read_c3d(path, opt);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->analogs.empty());
  EXPECT_TRUE(r->force_plates.empty());
  EXPECT_EQ(r->markers.size(), 2u);  // points are still read past the analog words
  EXPECT_NEAR(r->markers[1].y(19), synthetic_capture(20, 2).markers[1].y(19), 1e-6);
}

}  // namespace
}  // namespace holostep::io
