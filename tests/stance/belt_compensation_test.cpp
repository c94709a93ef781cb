// Belt estimate and compensation on a synthetic treadmill walk with a known belt velocity: each
// foot alternates a stance carried by the belt (on the ground) and a swing (raised, moving
// forward), so the low-foot frames are exactly the stance frames.
#include "analysis/stance/belt_compensation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace holostep::stance {
namespace {

constexpr double kRate = 100.0;
constexpr double kBeltA = 0.3;  // m/s on ground axis a
constexpr double kBeltB = -1.0;
constexpr std::size_t kFrames = 400;
constexpr std::size_t kHalfCycle = 50;  // 0.5 s stance, 0.5 s swing

Segment walking_foot(bool left, bool belt, const GroundAxes& ax) {
  Segment foot;
  const double offsets[3][2] = {{0.0, 0.0}, {0.05, 0.15}, {-0.05, 0.15}};
  for (const auto& o : offsets) {
    MarkerTrack m;
    m.xyz.assign(3 * kFrames, 0.0);
    double a = (left ? -0.1 : 0.1) + o[0];
    double b = o[1];
    for (std::size_t f = 0; f < kFrames; ++f) {
      const bool stance = ((f / kHalfCycle) % 2 == 0) == left;
      double va = belt ? kBeltA : 0.0;
      double vb = belt ? kBeltB : 0.0;
      if (!stance) {  // swing: forward against the belt, 10 cm up
        va = -va;
        vb = -vb + (belt ? 0.0 : 1.0);
      }
      m.xyz[3 * f + static_cast<std::size_t>(ax.a)] = a;
      m.xyz[3 * f + static_cast<std::size_t>(ax.b)] = b;
      m.xyz[3 * f + static_cast<std::size_t>(ax.up)] = stance ? 0.03 : 0.13;
      a += va / kRate;
      b += vb / kRate;
    }
    foot.markers.push_back(m);
  }
  return foot;
}

BodyMarkers walk(bool belt) {
  BodyMarkers body;
  body.frames = kFrames;
  body.rate_hz = kRate;
  body.axes = GroundAxes{2, 0, 1};  // Y up, as OpenSim
  body.left = walking_foot(true, belt, body.axes);
  body.right = walking_foot(false, belt, body.axes);
  MarkerTrack pelvis;
  pelvis.xyz.assign(3 * kFrames, 1.0);
  body.pelvis.markers.push_back(pelvis);
  return body;
}

TEST(BeltCompensation, EstimatesTheBeltAndStillsTheStanceFoot) {
  BodyMarkers body = walk(true);
  std::vector<std::string> warnings;
  const BeltEstimate belt = compensate_treadmill(0.0, body, warnings);
  ASSERT_TRUE(belt.detected);
  EXPECT_NEAR(belt.a_mps, kBeltA, 1e-9);
  EXPECT_NEAR(belt.b_mps, kBeltB, 1e-9);
  EXPECT_NEAR(belt.speed_mps(), std::hypot(kBeltA, kBeltB), 1e-9);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("treadmill trial"), std::string::npos);
  EXPECT_NE(warnings[0].find("1.044 m/s"), std::string::npos) << warnings[0];
  // In the belt's frame each stance of the left foot keeps its markers in place.
  const MarkerTrack& m = body.left.markers[0];
  for (std::size_t f = 1; f + 1 < kHalfCycle; ++f) {
    EXPECT_NEAR(m.at(f, body.axes.a), m.at(0, body.axes.a), 1e-9) << f;
    EXPECT_NEAR(m.at(f, body.axes.b), m.at(0, body.axes.b), 1e-9) << f;
    EXPECT_EQ(m.at(f, body.axes.up), 0.03);
  }
  // Every segment is moved: the still pelvis now travels against the belt.
  const MarkerTrack& p = body.pelvis.markers[0];
  EXPECT_NEAR(p.at(kFrames - 1, body.axes.b) - p.at(0, body.axes.b),
              -kBeltB * static_cast<double>(kFrames - 1) / kRate, 1e-9);
}

TEST(BeltCompensation, TimeOriginIsTheFilesFirstFrame) {
  BodyMarkers body = walk(true);
  BeltEstimate belt;
  belt.a_mps = kBeltA;
  belt.b_mps = kBeltB;
  const double before = body.right.markers[0].at(0, body.axes.b);
  compensate_belt(belt, 2.0, body);
  EXPECT_NEAR(body.right.markers[0].at(0, body.axes.b), before - kBeltB * 2.0, 1e-12);
}

TEST(BeltCompensation, OvergroundWalkIsLeftUntouched) {
  BodyMarkers body = walk(false);
  const BodyMarkers original = body;
  std::vector<std::string> warnings;
  const BeltEstimate belt = compensate_treadmill(0.0, body, warnings);
  EXPECT_FALSE(belt.detected);
  EXPECT_EQ(belt.median_speed_mps, 0.0);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(body.left.markers[0].xyz, original.left.markers[0].xyz);
  EXPECT_EQ(body.pelvis.markers[0].xyz, original.pelvis.markers[0].xyz);
}

TEST(BeltCompensation, MissingMarkersStayMissingAndAreSkipped) {
  BodyMarkers body = walk(true);
  for (std::size_t f = 10; f < 20; ++f) body.left.markers[1].xyz[3 * f] = std::nan("");
  const BeltEstimate belt = estimate_belt(body);
  ASSERT_TRUE(belt.detected);
  EXPECT_NEAR(belt.b_mps, kBeltB, 1e-9);
  compensate_belt(belt, 0.0, body);
  EXPECT_TRUE(std::isnan(body.left.markers[1].xyz[std::size_t{3} * 15]));
}

}  // namespace
}  // namespace holostep::stance
