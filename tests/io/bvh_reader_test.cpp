// BVH reader against the facts stated in the SOURCE.md of each shared data folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/io/bvh_hierarchy.h"
#include "analysis/io/bvh_units.h"
#include "analysis/io/readers.h"
#include "analysis/io/text_scan.h"
#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

struct Counts {
  std::size_t joints = 0;     // ROOT + JOINT
  std::size_t end_sites = 0;  // End Site pseudo joints
  std::size_t channels = 0;
};

Counts hierarchy_counts(const std::string& path) {
  auto bytes = text::load_file(path);
  EXPECT_TRUE(bytes.ok());
  text::LineCursor cursor(*bytes);
  auto h = bvh::parse_hierarchy(path, cursor);
  EXPECT_TRUE(h.ok()) << h.error().message();
  Counts c;
  for (const auto& j : h->joints) (j.end_site ? c.end_sites : c.joints)++;
  c.channels = h->channel_count;
  return c;
}

const Trajectory& marker(const Capture& c, const std::string& name) {
  const Trajectory* t = c.find_marker(name);
  EXPECT_NE(t, nullptr) << name;
  static const Trajectory kEmpty;
  return t != nullptr ? *t : kEmpty;
}

float min_y(const Trajectory& t) {
  float lowest = std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f < t.frames(); ++f) lowest = std::min(lowest, t.y(f));
  return lowest;
}

double distance(const Trajectory& a, const Trajectory& b, std::size_t f) {
  const double dx = a.x(f) - b.x(f), dy = a.y(f) - b.y(f), dz = a.z(f) - b.z(f);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double horizontal_displacement(const Trajectory& t) {
  const std::size_t last = t.frames() - 1;
  return std::hypot(t.x(last) - t.x(0), t.z(last) - t.z(0));
}

bool has_warning(const Capture& c, const std::string& text) {
  return std::any_of(c.warnings.begin(), c.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// FK invariant: a rigid bone keeps its rest length in every frame.
void expect_bone_lengths_constant(const Capture& c, const std::string& parent,
                                  const std::string& child, double rest_m) {
  const Trajectory& p = marker(c, parent);
  const Trajectory& q = marker(c, child);
  for (std::size_t f = 0; f < c.frames; f += 7) {
    ASSERT_NEAR(distance(p, q, f), rest_m, 2e-5) << parent << "->" << child << " frame " << f;
  }
}

TEST(BvhReader, Cmu13102ReadsWithCmuUnitsAndTouchesTheFloor) {
  HOLOSTEP_SHARED_FILE(path, "cmu-stepping/131_02.bvh");
  const Counts counts = hierarchy_counts(path);
  EXPECT_EQ(counts.joints, 31u);
  EXPECT_EQ(counts.channels, 96u);
  const auto r = read_bvh(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.format, "bvh");
  EXPECT_EQ(c.frames, 1247u);
  EXPECT_NEAR(c.rate_hz, 120.0, 0.01);  // Frame Time .0083333
  EXPECT_EQ(c.up, UpAxis::kY);
  EXPECT_EQ(c.source_units, "cmu");
  EXPECT_TRUE(has_warning(c, "CMU units")) << (c.warnings.empty() ? "" : c.warnings[0]);
  ASSERT_TRUE(c.skeleton.has_value());
  const Skeleton& s = *c.skeleton;
  EXPECT_EQ(s.joints(), counts.joints + counts.end_sites);
  EXPECT_EQ(s.end_sites.size(), counts.end_sites);
  EXPECT_EQ(s.joint_names[0], "Hips");
  EXPECT_EQ(s.parents[0], -1);
  EXPECT_NE(std::find(s.end_sites.begin(), s.end_sites.end(), "LeftToe_End"), s.end_sites.end());
  EXPECT_EQ(c.markers.size(), s.joints());
  EXPECT_EQ(s.world_position.size(), c.frames * s.joints() * 3);
  EXPECT_EQ(s.world_rotation.size(), c.frames * s.joints() * 4);

  // SOURCE.md: hip-to-ankle chain = 14.21 units = 0.80 m with the 0.056444 factor.
  const double leg = distance(marker(c, "LeftHip"), marker(c, "LeftKnee"), 0) +
                     distance(marker(c, "LeftKnee"), marker(c, "LeftAnkle"), 0);
  EXPECT_NEAR(leg, 0.80, 0.005);
  expect_bone_lengths_constant(c, "LeftKnee", "LeftAnkle", 6.923 * bvh::kCmuMetresPerUnit);
  // Lowest toe-joint height over the take is 0.3 cm: only right with the ZYX order and the unit.
  const float toe = std::min(min_y(marker(c, "LeftToe")), min_y(marker(c, "RightToe")));
  EXPECT_NEAR(toe, 0.003, 0.002);
  // First->last root displacement 1.68 m along +Z.
  const Trajectory& hips = marker(c, "Hips");
  EXPECT_NEAR(horizontal_displacement(hips), 1.68, 0.02);
  EXPECT_GT(hips.z(c.frames - 1) - hips.z(0), 1.6);
}

TEST(BvhReader, Cmu13103HopsAboveTheFloor) {
  HOLOSTEP_SHARED_FILE(path, "cmu-stepping/131_03.bvh");
  const auto r = read_bvh(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.frames, 1102u);
  EXPECT_EQ(c.markers.size(), 38u);
  const float toe = std::min(min_y(marker(c, "LeftToe")), min_y(marker(c, "RightToe")));
  EXPECT_NEAR(toe, 0.056, 0.002);
  EXPECT_NEAR(horizontal_displacement(marker(c, "Hips")), 3.27, 0.03);
}

TEST(BvhReader, Neutral100StyleIsCentimetresWithYxzOrder) {
  HOLOSTEP_SHARED_FILE(path, "100style-transitions/Neutral_TR1.bvh");
  const Counts counts = hierarchy_counts(path);
  EXPECT_EQ(counts.joints, 23u);
  EXPECT_EQ(counts.channels, 72u);
  const auto r = read_bvh(path);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Capture& c = r.value();
  EXPECT_EQ(c.frames, 1200u);
  EXPECT_NEAR(c.rate_hz, 60.0, 0.01);
  EXPECT_NEAR(c.duration_s(), 20.0, 0.02);
  EXPECT_EQ(c.source_units, "cm");
  EXPECT_TRUE(has_warning(c, "centimetres"));
  // hip-to-ankle 86.96 cm; minimum toe-joint height -0.09 cm; net displacement 1.71 m.
  const double leg = distance(marker(c, "LeftHip"), marker(c, "LeftKnee"), 500) +
                     distance(marker(c, "LeftKnee"), marker(c, "LeftAnkle"), 500);
  EXPECT_NEAR(leg, 0.8696, 0.0005);
  const float toe = std::min(min_y(marker(c, "LeftToe")), min_y(marker(c, "RightToe")));
  EXPECT_NEAR(toe, -0.0009, 0.0005);
  EXPECT_NEAR(horizontal_displacement(marker(c, "Hips")), 1.71, 0.02);
}

struct BandaiTake {
  const char* file;
  std::size_t frames;
  double hips_displacement_m;
};

TEST(BvhReader, BandaiSixChannelJointsMatchTheTable) {
  const BandaiTake takes[] = {{"dataset-2_walk-turn-left_normal_001.bvh", 102, 2.66},
                              {"dataset-2_walk-turn-right_normal_001.bvh", 100, 2.92},
                              {"dataset-1_walk-left_normal_001.bvh", 135, 4.88},
                              {"dataset-1_walk-right_normal_001.bvh", 135, 4.63},
                              {"dataset-1_walk-back_normal_001.bvh", 31, 1.20},
                              {"dataset-1_walk_normal_001.bvh", 195, 8.08}};
  for (const BandaiTake& take : takes) {
    HOLOSTEP_SHARED_FILE(path, std::string("bandai-namco-motion-nc/") + take.file);
    SCOPED_TRACE(take.file);
    const Counts counts = hierarchy_counts(path);
    EXPECT_EQ(counts.joints, 22u);
    EXPECT_EQ(counts.end_sites, 5u);
    EXPECT_EQ(counts.channels, 132u);
    const auto r = read_bvh(path);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Capture& c = r.value();
    EXPECT_EQ(c.frames, take.frames);
    EXPECT_NEAR(c.rate_hz, 30.0, 0.001);
    EXPECT_EQ(c.source_units, "cm");
    // Head at about 140 cm: position channels replace OFFSET (adding would put it near 230 cm).
    const Trajectory& head = marker(c, "Head");
    double mean_head = 0.0;
    for (std::size_t f = 0; f < c.frames; ++f) mean_head += head.y(f) / c.frames;
    EXPECT_NEAR(mean_head, 1.40, 0.05);
    // Minimum toe height about 4.1-4.3 cm in every file.
    const float toe = std::min(min_y(marker(c, "Toes_L")), min_y(marker(c, "Toes_R")));
    EXPECT_GT(toe, 0.040);
    EXPECT_LT(toe, 0.044);
    EXPECT_NEAR(horizontal_displacement(marker(c, "Hips")), take.hips_displacement_m, 0.03);
  }
}

TEST(BvhReader, ExplicitUnitOverridesTheGuess) {
  HOLOSTEP_SHARED_FILE(path, "100style-transitions/Neutral_TR1.bvh");
  const auto guessed = read_bvh(path);
  const auto metres = read_bvh(path, BvhReadOptions{1.0, {}});
  ASSERT_TRUE(guessed.ok() && metres.ok());
  EXPECT_EQ(metres->source_units, "m");
  EXPECT_TRUE(metres->warnings.empty());
  const Trajectory& a = marker(guessed.value(), "LeftAnkle");
  const Trajectory& b = marker(metres.value(), "LeftAnkle");
  for (std::size_t f = 0; f < a.frames(); f += 100) {
    EXPECT_NEAR(b.y(f), a.y(f) * 100.0, 1e-3);
  }
  EXPECT_FALSE(read_bvh(path, BvhReadOptions{-1.0, {}}).ok());
}

}  // namespace
}  // namespace holostep::io

namespace holostep::io {
namespace {

// keep_joint: the kept joints (and their end sites) come out exactly as in a full read, the others
// are not in the Capture, and the Skeleton still describes every joint.
TEST(BvhReader, KeptJointsMatchAFullReadAndTakeTheirEndSites) {
  HOLOSTEP_SHARED_FILE(path, "cmu-stepping/131_02.bvh");
  auto full = read_bvh(path);
  ASSERT_TRUE(full.ok()) << full.error().message();
  BvhReadOptions options;
  options.keep_joint = [](const std::string& name) {
    return name == "LeftAnkle" || name == "LeftToe" || name == "Hips";
  };
  auto part = read_bvh(path, options);
  ASSERT_TRUE(part.ok()) << part.error().message();
  std::vector<std::string> labels;
  for (const Trajectory& t : part->markers) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"Hips", "LeftAnkle", "LeftToe", "LeftToe_End"}));
  for (const Trajectory& t : part->markers) {
    const Trajectory* f = full->find_marker(t.label);
    ASSERT_NE(f, nullptr) << t.label;
    EXPECT_EQ(t.xyz, f->xyz) << t.label;
  }
  ASSERT_TRUE(part->skeleton.has_value());
  EXPECT_EQ(part->skeleton->joint_names, full->skeleton->joint_names);
  EXPECT_EQ(part->skeleton->offsets, full->skeleton->offsets);
}

// With keep_joint the channels of joints that need no world pose are skipped as tokens: a bad
// number there is no error (a full read names it), a kept joint comes out as in a full read, and a
// row with a token missing is still an error.
TEST(BvhReader, ChannelsOfUnneededJointsAreCountedButNotParsed) {
  const std::string hierarchy =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
      "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "  JOINT LeftLeg\n  {\n    OFFSET 1 -10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n    {\n      OFFSET 0 -10 0\n    }\n  }\n"
      "  JOINT Arm\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n    {\n      OFFSET 5 0 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.1\n";
  const auto write = [&](const std::string& name, const std::string& rows) {
    std::string path = test::temp_dir("bvh_skip") + "/" + name;
    std::ofstream(path, std::ios::binary) << hierarchy << rows;
    return path;
  };
  BvhReadOptions options;
  options.metres_per_unit = 0.01;
  const std::string good =
      write("good.bvh", "0 20 0 0 0 0 10 0 0 5 0 0\n0 20 1 0 0 0 20 0 0 1 0 0\n");
  const std::string bad_arm =
      write("bad_arm.bvh", "0 20 0 0 0 0 10 0 0 abc 0 0\n0 20 1 0 0 0 20 0 0 1 0 0\n");
  const auto full = read_bvh(good, options);
  ASSERT_TRUE(full.ok()) << full.error().message();
  options.keep_joint = [](const std::string& name) { return name == "LeftLeg"; };
  auto part = read_bvh(bad_arm, options);
  ASSERT_TRUE(part.ok()) << part.error().message();
  ASSERT_EQ(part->markers.size(), 2u);  // LeftLeg and its end site
  for (const Trajectory& t : part->markers) {
    const Trajectory* f = full->find_marker(t.label);
    ASSERT_NE(f, nullptr) << t.label;
    EXPECT_EQ(t.xyz, f->xyz) << t.label;
  }
  // The leg turned 10 degrees about z in frame 0: its end site is off the vertical.
  EXPECT_NEAR(marker(*part, "LeftLeg_End").x(0), 0.01 + 0.1 * std::sin(10 * std::numbers::pi / 180),
              1e-6);

  BvhReadOptions all;
  all.metres_per_unit = 0.01;
  const auto strict = read_bvh(bad_arm, all);
  ASSERT_FALSE(strict.ok());
  EXPECT_NE(strict.error().reason.find("a channel value of frame 0"), std::string::npos)
      << strict.error().reason;
  const auto cut =
      read_bvh(write("cut.bvh", "0 20 0 0 0 0 10 0 0 5 0\n0 20 1 0 0 0 20 0 0 1 0 0\n"), options);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().reason.find("has 11 values, expected 12"), std::string::npos)
      << cut.error().reason;
}

}  // namespace
}  // namespace holostep::io
