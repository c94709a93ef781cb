// The rest pose from the skin's bind pose when the node pose does not stand or disagrees with it
// (bind_pose.h): on the mannequin with its nodes moved (the inverse bind matrices still hold its
// rest, so the answer is known), and on Quaternius RobotExpressive (SOURCE.md: arms down in the
// nodes, a T-pose bind; IK pole targets in the skin).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "tests/gltf/gltf_fixtures.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime::gltf {
namespace {

void set_rotation(tinygltf::Model& m, const char* node, float deg, glm::vec3 axis) {
  const glm::quat q = glm::angleAxis(glm::radians(deg), glm::normalize(axis));
  m.nodes[static_cast<std::size_t>(test::node_named(m, node))].rotation = {q.x, q.y, q.z, q.w};
}

void expect_same_rest(const Character& a, const Character& b, float tol_m) {
  ASSERT_EQ(a.joint_count(), b.joint_count());
  for (int j = 0; j < a.joint_count(); ++j) {
    EXPECT_LT(glm::length(a.rest_models[static_cast<std::size_t>(j)].translation -
                          b.rest_models[static_cast<std::size_t>(j)].translation),
              tol_m)
        << a.names[static_cast<std::size_t>(j)];
  }
}

TEST(BindPose, NodesThatDisagreeWithTheBindPoseGiveWayToIt) {
  const LoadResult plain = load_character_model(make_mannequin(), "plain", {});
  ASSERT_TRUE(plain.file);
  EXPECT_EQ(plain.file->rest_pose, "node pose");
  // Arms down and a knee bent in the nodes; the inverse bind matrices still hold the A pose.
  tinygltf::Model m = make_mannequin();
  set_rotation(m, "upperarm_l", 60.0f, {0, 0, 1});
  set_rotation(m, "calf_r", 25.0f, {1, 0, 0});
  const LoadResult r = load_character_model(std::move(m), "posed", {});
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->rest_pose, "bind pose (inverse bind matrices)");
  EXPECT_NE(r.file->rest_pose_why.find("by up to 60 deg ('upperarm_l')"), std::string::npos)
      << r.file->rest_pose_why;
  expect_same_rest(plain.file->character, r.file->character, 1e-5f);
  EXPECT_NEAR(r.file->character.rest_height_m, 1.75f, 1e-4f);
  // The written document holds the rest pose too.
  const tinygltf::Node& arm =
      r.file->model.nodes[static_cast<std::size_t>(test::node_named(r.file->model, "upperarm_l"))];
  ASSERT_EQ(arm.rotation.size(), 4u);
  EXPECT_NEAR(std::abs(arm.rotation[3]), 1.0, 1e-5);
}

TEST(BindPose, ANodeMovedOffItsBindPlaceGivesWayToTheBindPose) {
  const LoadResult plain = load_character_model(make_mannequin(), "plain", {});
  tinygltf::Model m = make_mannequin();
  // 2 cm sideways (1.3 % of the joints' 1.57 m extent; the arm below moves as much), no
  // rotation; 0.5 mm stays within the agreement.
  std::vector<double>& t =
      m.nodes[static_cast<std::size_t>(test::node_named(m, "clavicle_l"))].translation;
  tinygltf::Model nudged = m;
  t[0] += 0.02;
  std::vector<double>& n =
      nudged.nodes[static_cast<std::size_t>(test::node_named(nudged, "clavicle_l"))].translation;
  n[0] += 0.0005;
  const LoadResult r = load_character_model(std::move(m), "moved", {});
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->rest_pose, "bind pose (inverse bind matrices)");
  EXPECT_NE(r.file->rest_pose_why.find("by up to 1.27"), std::string::npos)
      << r.file->rest_pose_why;
  EXPECT_NE(r.file->rest_pose_why.find("% of the height"), std::string::npos)
      << r.file->rest_pose_why;
  expect_same_rest(plain.file->character, r.file->character, 1e-5f);
  const LoadResult small = load_character_model(std::move(nudged), "nudged", {});
  ASSERT_TRUE(small.file) << small.error;
  EXPECT_EQ(small.file->rest_pose, "node pose");
}

TEST(BindPose, ANodePoseThatDoesNotStandGivesWayToTheBindPose) {
  const LoadResult plain = load_character_model(make_mannequin(), "plain", {});
  tinygltf::Model m = make_mannequin();
  set_rotation(m, "thigh_l", 180.0f, {1, 0, 0});  // the left leg folded up
  const LoadResult r = load_character_model(std::move(m), "folded", {});
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->rest_pose, "bind pose (inverse bind matrices)");
  EXPECT_NE(r.file->rest_pose_why.find("does not stand"), std::string::npos)
      << r.file->rest_pose_why;
  expect_same_rest(plain.file->character, r.file->character, 1e-5f);
}

TEST(BindPose, RobotExpressiveStandsInItsBindTPoseAndLeavesItsPoleTargetsAlone) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rig-corpus/RobotExpressive.glb");
  const LoadResult r = load_character_file(path, {});
  ASSERT_TRUE(r.file) << r.error;
  const CharacterFile& f = *r.file;
  const Character& c = f.character;
  EXPECT_EQ(f.rest_pose, "bind pose (inverse bind matrices)");
  // T-pose: each upper arm within 20 degrees of horizontal; in the node pose it hangs.
  for (const ArmJoints& a : c.body.arms) {
    ASSERT_GE(a.lower, 0);
    const glm::vec3 d = c.rest_models[static_cast<std::size_t>(a.lower)].translation -
                        c.rest_models[static_cast<std::size_t>(a.upper)].translation;
    const float from_horizontal = glm::degrees(std::atan2(std::abs(d.y), std::hypot(d.x, d.z)));
    EXPECT_LT(from_horizontal, 20.0f) << c.names[static_cast<std::size_t>(a.upper)];
  }
  // The pole targets (not part of the body) keep their node transforms.
  for (const char* pole : {"PoleTarget.L", "PoleTarget.R"}) {
    const int j = c.find(pole);
    ASSERT_GE(j, 0);
    const int node = f.joint_nodes[static_cast<std::size_t>(j)];
    tinygltf::Model original;
    tinygltf::TinyGLTF loader;
    std::string err;
    std::string warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&original, &err, &warn, path));
    EXPECT_EQ(f.model.nodes[static_cast<std::size_t>(node)].translation,
              original.nodes[static_cast<std::size_t>(node)].translation)
        << pole;
    EXPECT_EQ(c.roles[static_cast<std::size_t>(j)], JointRole::kRest) << pole;
  }
}

}  // namespace
}  // namespace holostep::runtime::gltf
