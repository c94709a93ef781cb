// A synthetic take written with write_c3d reads back with read_c3d within one scale step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/support/shared_data.h"
#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

double max_abs_coordinate_mm(const io::Capture& c) {
  double m = 0.0;
  for (const auto& t : c.markers) {
    for (float v : t.xyz) {
      if (!std::isnan(v)) m = std::max(m, std::abs(static_cast<double>(v)) * 1000.0);
    }
  }
  return m;
}

void expect_same_take(const io::Capture& a, const io::Capture& b, double tolerance_m) {
  ASSERT_EQ(b.frames, a.frames);
  EXPECT_EQ(b.rate_hz, a.rate_hz);
  ASSERT_EQ(b.markers.size(), a.markers.size());
  for (std::size_t m = 0; m < a.markers.size(); ++m) {
    EXPECT_EQ(b.markers[m].label, a.markers[m].label);
    ASSERT_EQ(b.markers[m].xyz.size(), a.markers[m].xyz.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.markers[m].xyz.size(); ++i) {
      const float x = a.markers[m].xyz[i];
      const float y = b.markers[m].xyz[i];
      ASSERT_EQ(std::isnan(x), std::isnan(y)) << a.markers[m].label << " sample " << i;
      if (!std::isnan(x)) worst = std::max(worst, std::abs(static_cast<double>(x) - y));
    }
    EXPECT_LE(worst, tolerance_m) << a.markers[m].label;
  }
  ASSERT_EQ(b.events.size(), a.events.size());
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    EXPECT_EQ(b.events[e].label, a.events[e].label);
    EXPECT_EQ(b.events[e].context, a.events[e].context);
    EXPECT_NEAR(b.events[e].time_s, a.events[e].time_s, 1e-5);
  }
}

TEST(SynthC3d, FloatAndIntegerRoundTripsStayWithinOneScaleStep) {
  TakeOptions o;
  o.noise_mm = 0.3;
  o.gaps = {{"M001", 1.2, 0.25}};
  const SyntheticTake take = test::take_or_die("turn135-left50", o);
  const std::string dir = ::holostep::test::temp_dir("synth_c3d");
  const double step_mm = max_abs_coordinate_mm(take.capture) / 32000.0;

  for (io::C3dStorage storage : {io::C3dStorage::kFloat, io::C3dStorage::kInteger}) {
    io::C3dWriteOptions w;
    w.storage = storage;
    const std::string path =
        dir + (storage == io::C3dStorage::kFloat ? "/float.c3d" : "/integer.c3d");
    const auto written = io::write_c3d(take.capture, path, w);
    ASSERT_TRUE(written.ok()) << written.error().message();
    const auto read = io::read_c3d(path);
    ASSERT_TRUE(read.ok()) << read.error().message();
    EXPECT_EQ(read->up, io::UpAxis::kZ);
    // Float files carry float millimetres (relative error ~1e-7); integer files one count.
    const double tolerance_m = storage == io::C3dStorage::kFloat ? 1e-6 : step_mm / 1000.0 * 1.0001;
    SCOPED_TRACE(storage == io::C3dStorage::kFloat ? "float" : "integer");
    expect_same_take(take.capture, read.value(), tolerance_m);
  }
}

}  // namespace
}  // namespace holostep::synth
