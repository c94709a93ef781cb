#include "runtime/motion/character.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "tests/motion/test_rig.h"

namespace holostep::runtime {
namespace {

TEST(CharacterBuilder, BuildsTheTestRigWithItsGeometry) {
  Character c;
  ASSERT_EQ(build_character(test::make_test_rig(), &c), "");
  EXPECT_EQ(c.joint_count(), 12);
  EXPECT_EQ(c.pelvis, 0);
  EXPECT_EQ(c.root_motion, -1);  // the pelvis is the root
  // Facing +Z (left hip at +X): heading 0.
  EXPECT_NEAR(c.rest_facing_rad, 0.0f, 1e-5f);
  const LegRig& l = c.legs[0];
  EXPECT_NEAR(l.thigh_length_m, std::hypot(0.42f, 0.02f), 1e-5f);
  EXPECT_NEAR(l.shin_length_m, std::hypot(0.41f, 0.02f), 1e-5f);
  // Rest positions survive the Z-up parent offset and the scrambled joint frames.
  EXPECT_NEAR(c.rest_models[6].translation.y, 0.09f, 1e-5f);
  EXPECT_NEAR(c.rest_models[7].translation.z, 0.13f, 1e-5f);
  // The foot's reference point is the ground projection of mid ankle-ball, plan axes.
  EXPECT_NEAR(l.rest_reference.position.x, -0.095f, 1e-5f);
  EXPECT_NEAR(l.rest_reference.position.y, 0.065f, 1e-5f);
  EXPECT_NEAR(l.rest_reference.heading_rad, std::atan2(0.01f, 0.13f), 1e-5f);
  // Roles.
  EXPECT_EQ(c.roles[0], JointRole::kPelvis);
  EXPECT_EQ(c.roles[4], JointRole::kHip);
  EXPECT_EQ(c.roles[5], JointRole::kKnee);
  EXPECT_EQ(c.roles[6], JointRole::kAnkle);
  EXPECT_EQ(c.roles[7], JointRole::kRest);
  EXPECT_EQ(c.roles[2], JointRole::kRest);  // no layered clip
}

TEST(CharacterBuilder, KeepsTheCallersJointOrderAndEvaluatesParentsFirst) {
  RawCharacter raw = test::make_test_rig();
  // Reverse the joint order: parents now come after their children.
  const int n = static_cast<int>(raw.joints.size());
  RawCharacter rev = raw;
  for (int j = 0; j < n; ++j) {
    rev.joints[static_cast<std::size_t>(n - 1 - j)] = raw.joints[static_cast<std::size_t>(j)];
    int& p = rev.joints[static_cast<std::size_t>(n - 1 - j)].parent;
    if (p >= 0) p = n - 1 - p;
  }
  rev.pelvis = n - 1;
  for (auto& leg : rev.legs) {
    for (int* j : {&leg.hip, &leg.knee, &leg.ankle, &leg.toe}) *j = n - 1 - *j;
  }
  Character a;
  Character b;
  ASSERT_EQ(build_character(raw, &a), "");
  ASSERT_EQ(build_character(rev, &b), "");
  for (int j = 0; j < n; ++j) {
    EXPECT_EQ(b.names[static_cast<std::size_t>(n - 1 - j)], a.names[static_cast<std::size_t>(j)]);
    EXPECT_LT(glm::length(b.rest_models[static_cast<std::size_t>(n - 1 - j)].translation -
                          a.rest_models[static_cast<std::size_t>(j)].translation),
              1e-6f);
  }
  std::vector<int> seen(static_cast<std::size_t>(n), 0);
  for (const std::int16_t j : b.eval_order) {
    const int p = b.parents[static_cast<std::size_t>(j)];
    if (p >= 0) {
      EXPECT_TRUE(seen[static_cast<std::size_t>(p)]) << "parent after child";
    }
    seen[static_cast<std::size_t>(j)] = 1;
  }
}

std::string build_error(const RawCharacter& raw) {
  Character c;
  return build_character(raw, &c);
}

TEST(CharacterBuilder, RefusesBrokenCharactersWithAReason) {
  {
    RawCharacter r = test::make_test_rig();
    r.joints[0].parent = 3;  // hips -> head -> chest -> spine -> hips
    EXPECT_NE(build_error(r).find("cycle"), std::string::npos) << build_error(r);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.joints[5].rest.translation.y = std::nanf("");
    EXPECT_NE(build_error(r).find("non-finite"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.joints[5].rest.scale = {1.0f, 2.0f, 1.0f};
    EXPECT_NE(build_error(r).find("non-uniform"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.joints[0].parent_offset[0][1] = 0.5f;  // shear above the root
    EXPECT_NE(build_error(r).find("sheared"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.legs[0].knee = 9;  // the right calf as the left knee
    EXPECT_NE(build_error(r).find("not a child of the hip"), std::string::npos) << build_error(r);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.legs[1] = r.legs[0];
    EXPECT_NE(build_error(r).find("used twice"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.pelvis = -1;
    EXPECT_NE(build_error(r).find("pelvis"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.legs[0].toe = 11;  // the right ball under the left ankle
    EXPECT_NE(build_error(r).find("toe"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.joints[1].parent = 40;
    EXPECT_NE(build_error(r).find("invalid parent"), std::string::npos);
  }
  {
    RawCharacter r = test::make_test_rig();
    r.rest_height_m = 0.0f;
    EXPECT_NE(build_error(r).find("height"), std::string::npos);
  }
  EXPECT_NE(build_error(RawCharacter{}).find("no joints"), std::string::npos);
}

TEST(CharacterBuilder, LegWithoutAToeUsesTheVirtualBallAlongTheFacing) {
  RawCharacter r = test::make_test_rig();
  r.legs[0].toe = -1;
  Character c;
  ASSERT_EQ(build_character(r, &c), "");
  const LegRig& l = c.legs[0];
  EXPECT_NEAR(l.rest_reference.heading_rad, 0.0f, 1e-5f);
  // Mid of the ankle (z 0) and the virtual ball 0.08 bh ahead.
  EXPECT_NEAR(l.rest_reference.position.y, 0.5f * kVirtualBallAheadOfAnkleBh * 1.75f, 1e-5f);
  EXPECT_NEAR(l.rest_reference.position.x, -0.09f, 1e-5f);
}

}  // namespace
}  // namespace holostep::runtime
