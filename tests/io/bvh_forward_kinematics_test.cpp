// Forward kinematics and unit guessing on tiny hand-made skeletons with answers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "analysis/io/bvh_forward_kinematics.h"
#include "analysis/io/bvh_units.h"
#include "analysis/io/readers.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

Capture read_text(const std::string& name, const std::string& content, double metres = 1.0) {
  const std::string path = test::temp_dir("bvh_fk") + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  auto r = read_bvh(path, BvhReadOptions{metres, {}});
  EXPECT_TRUE(r.ok()) << r.error().message();
  return r.ok() ? std::move(r).value() : Capture{};
}

void expect_position(const Capture& c, const std::string& joint, std::size_t f, double x, double y,
                     double z) {
  const Trajectory* t = c.find_marker(joint);
  ASSERT_NE(t, nullptr) << joint;
  EXPECT_NEAR(t->x(f), x, 1e-6) << joint;
  EXPECT_NEAR(t->y(f), y, 1e-6) << joint;
  EXPECT_NEAR(t->z(f), z, 1e-6) << joint;
}

// Root at (10, 0, 0) turned +90 deg about Z; child B one unit along the root's x, turned +90 deg
// about its x; B's end site one unit along B's y.
//   B   = (10,0,0) + Rz90 (1,0,0)            = (10, 1, 0)
//   End = B + Rz90 Rx90 (0,1,0) = B + (0,0,1) = (10, 1, 1)
const char* kChain =
    "HIERARCHY\nROOT A\n{\n OFFSET 5 5 5\n"
    " CHANNELS 5 Xposition Yposition Zposition Zrotation Xrotation\n"
    " JOINT B\n {\n  OFFSET 1 0 0\n  CHANNELS 2 Yrotation Xrotation\n"
    "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.5\n"
    "10 0 0 90 0 0 90\n"
    "0 0 0 0 0 0 0\n";

TEST(BvhForwardKinematics, ChainMatchesHandComputedPositions) {
  const Capture c = read_text("chain.bvh", kChain);
  ASSERT_EQ(c.frames, 2u);
  EXPECT_DOUBLE_EQ(c.rate_hz, 2.0);
  // Position channels replace the root OFFSET (5,5,5): the root sits at the channel values.
  expect_position(c, "A", 0, 10, 0, 0);
  expect_position(c, "B", 0, 10, 1, 0);
  expect_position(c, "B_End", 0, 10, 1, 1);
  // Zero pose: offsets simply add up.
  expect_position(c, "A", 1, 0, 0, 0);
  expect_position(c, "B", 1, 1, 0, 0);
  expect_position(c, "B_End", 1, 1, 1, 0);
  ASSERT_TRUE(c.skeleton.has_value());
  const Skeleton& s = *c.skeleton;
  ASSERT_EQ(s.joint_names, (std::vector<std::string>{"A", "B", "B_End"}));
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(s.end_sites, (std::vector<std::string>{"B_End"}));
  // World rotation of B = Rz90 * Rx90 = quaternion (0.5, 0.5, 0.5, 0.5); the end site inherits it.
  for (std::size_t j : {1u, 2u}) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.world_rotation[j * 4 + k], 0.5, 1e-7) << j;
  }
  EXPECT_FLOAT_EQ(s.offsets[3], 1.0f);  // B's rest offset
}

TEST(BvhForwardKinematics, RotationOrderFollowsTheChannelList) {
  // Same two angles, listed in the two orders. Intrinsic Z then X sends the end site (0,1,0) to
  // Rz90 Rx90 (0,1,0) = (0,0,1); X then Z sends it to Rx90 Rz90 (0,1,0) = (-1,0,0).
  const std::string zx =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 2 Zrotation Xrotation\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 1\n90 90\n";
  std::string xz = zx;
  xz.replace(xz.find("Zrotation Xrotation"), 19, "Xrotation Zrotation");
  expect_position(read_text("zx.bvh", zx), "R_End", 0, 0, 0, 1);
  expect_position(read_text("xz.bvh", xz), "R_End", 0, -1, 0, 0);
}

TEST(BvhForwardKinematics, ScaleAppliesToOffsetsAndPositionChannels) {
  const Capture c = read_text("chain_cm.bvh", kChain, 0.01);
  expect_position(c, "B_End", 0, 0.10, 0.01, 0.01);
  EXPECT_EQ(c.source_units, "cm");
}

TEST(BvhForwardKinematics, QuaternionHelpersComposeLikeMatrices) {
  const bvh::Quat q = bvh::multiply(bvh::axis_rotation(2, 90), bvh::axis_rotation(0, 90));
  const auto v = bvh::rotate(q, {0, 1, 0});
  EXPECT_NEAR(v[0], 0, 1e-12);
  EXPECT_NEAR(v[1], 0, 1e-12);
  EXPECT_NEAR(v[2], 1, 1e-12);
  const auto y = bvh::rotate(bvh::axis_rotation(1, 30), {1, 0, 0});  // about +Y: x tilts to -z
  EXPECT_NEAR(y[0], std::cos(std::numbers::pi / 6), 1e-12);
  EXPECT_NEAR(y[2], -std::sin(std::numbers::pi / 6), 1e-12);
}

std::string legs(double thigh, double shank) {
  return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
         " JOINT LeftKnee\n {\n  OFFSET 0 -" +
         std::to_string(thigh) +
         " 0\n  CHANNELS 1 Xrotation\n  JOINT LeftAnkle\n  {\n   OFFSET 0 -" +
         std::to_string(shank) +
         " 0\n   CHANNELS 1 Xrotation\n   End Site\n   {\n    OFFSET 0 0 1\n   }\n  }\n }\n}\n"
         "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0\n";
}

TEST(BvhUnitGuess, LegLengthPicksTheUnitAndWarns) {
  struct Case {
    double thigh, shank;
    const char* unit;
    double factor;
  };
  const Case cases[] = {{0.45, 0.42, "m", 1.0},
                        {45, 42, "cm", 0.01},
                        {450, 420, "mm", 0.001},
                        {7.29, 6.92, "cmu", bvh::kCmuMetresPerUnit},
                        {3, 3, "unknown", 1.0}};
  for (const Case& k : cases) {
    SCOPED_TRACE(k.unit);
    const std::string path = test::temp_dir("bvh_units") + "/legs.bvh";
    std::ofstream(path, std::ios::binary) << legs(k.thigh, k.shank);
    const auto r = read_bvh(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->source_units, k.unit);
    ASSERT_EQ(r->warnings.size(), 1u);
    EXPECT_NE(r->warnings[0].find(std::string(k.unit) == "unknown" ? "fits no known unit"
                                                                   : "BVH units guessed as"),
              std::string::npos)
        << r->warnings[0];
    // The ankle sits one leg length below the hips, in metres.
    EXPECT_NEAR(r->find_marker("LeftAnkle")->y(0), -(k.thigh + k.shank) * k.factor, 1e-6);
  }
}

}  // namespace
}  // namespace holostep::io
