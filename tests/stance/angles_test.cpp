#include "analysis/stance/angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;

TEST(Unwrap, BitIdenticalToNumpy) {
  for (const auto& c : test::scipy_vectors()["unwrap"]) {
    const auto p = doubles(c["p"]);
    const auto expected = doubles(c["expected"]);
    const auto up = unwrap(p);
    ASSERT_EQ(up.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(up[i], expected[i]) << c["name"] << " sample " << i;
    }
  }
}

TEST(Unwrap, RemovesTwoPiJumpsOfATurningSubject) {
  // A steady turn of 0.1 rad per frame, wrapped into (-π, π]: unwrapping recovers the ramp.
  std::vector<double> wrapped;
  for (int i = 0; i < 200; ++i) wrapped.push_back(std::remainder(0.1 * i, 2 * std::numbers::pi));
  const auto up = unwrap(wrapped);
  for (int i = 0; i < 200; ++i) EXPECT_NEAR(up[i], 0.1 * i, 1e-12) << i;
  EXPECT_TRUE(unwrap(std::vector<double>{}).empty());
  EXPECT_EQ(unwrap(std::vector<double>{4.0}), std::vector<double>{4.0});
}

TEST(Unwrap, NanPoisonsLaterSamplesLikeNumpy) {
  const auto up = unwrap(std::vector<double>{0.0, 0.1, std::nan(""), 0.2, 0.3});
  EXPECT_EQ(up[1], 0.1);
  EXPECT_TRUE(std::isnan(up[2]));
  EXPECT_TRUE(std::isnan(up[3]));
  EXPECT_TRUE(std::isnan(up[4]));
}

TEST(WrapDeg180, MapsIntoHalfOpenInterval) {
  EXPECT_EQ(wrap_deg_180(0.0), 0.0);
  EXPECT_EQ(wrap_deg_180(190.0), -170.0);
  EXPECT_EQ(wrap_deg_180(-190.0), 170.0);
  EXPECT_EQ(wrap_deg_180(180.0), -180.0);
  EXPECT_EQ(wrap_deg_180(-180.0), -180.0);
  EXPECT_EQ(wrap_deg_180(720.0 + 15.0), 15.0);
  EXPECT_EQ(wrap_deg_180(-725.0), -5.0);
  for (double d = -1000.0; d <= 1000.0; d += 0.37) {
    const double w = wrap_deg_180(d);
    EXPECT_GE(w, -180.0);
    EXPECT_LT(w, 180.0);
    EXPECT_NEAR(std::remainder(w - d, 360.0), 0.0, 1e-9);
  }
  EXPECT_GE(wrap_deg_180(-1e-300), -180.0);
  EXPECT_LT(wrap_deg_180(-1e-300), 180.0);
}

TEST(Degrees, RoundTrip) {
  EXPECT_DOUBLE_EQ(to_degrees(std::numbers::pi), 180.0);
  EXPECT_DOUBLE_EQ(to_radians(90.0), std::numbers::pi / 2);
}

}  // namespace
}  // namespace holostep::stance
