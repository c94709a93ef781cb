#include "runtime/gltf/gltf_character.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "runtime/gltf/mannequin.h"
#include "runtime/motion/evaluate_pose.h"
#include "tests/gltf/gltf_fixtures.h"
#include "tests/support/plan_fixtures.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime::gltf {
namespace {

LoadResult load(tinygltf::Model m, const LoadOptions& o = {}) {
  return load_character_model(std::move(m), "fixture", o);
}

// World positions of every joint over a plan, the yardstick two loads of one character share.
std::vector<glm::vec3> motion_of(const Character& c) {
  const Plan plan = test::make_fixture_plan(test::fixture_goals()[9], 1.75f);
  MotionAgent agent;
  EXPECT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "");
  std::vector<JointTransform> l(static_cast<std::size_t>(c.joint_count()));
  std::vector<ModelTransform> m(static_cast<std::size_t>(c.joint_count()));
  std::vector<glm::vec3> out;
  for (float t = 0.0f; t < plan.duration_s; t += 0.25f) {
    agent.time_s = t;
    EvaluatePoseJob job;
    job.character = &c;
    job.agent = &agent;
    job.locals = l;
    job.models = m;
    EXPECT_TRUE(job.Run());
    for (const ModelTransform& x : m) out.push_back(x.translation);
  }
  return out;
}

void expect_same_motion(const Character& a, const Character& b, float tolerance_m) {
  const std::vector<glm::vec3> ma = motion_of(a);
  const std::vector<glm::vec3> mb = motion_of(b);
  ASSERT_EQ(ma.size(), mb.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < ma.size(); ++i) worst = std::max(worst, glm::length(ma[i] - mb[i]));
  EXPECT_LT(worst, tolerance_m);
}

TEST(GltfLoader, MannequinHasItsJointsLegsAndHeight) {
  const LoadResult r = load(make_mannequin());
  ASSERT_TRUE(r.file) << r.error;
  const Character& c = r.file->character;
  EXPECT_EQ(c.joint_count(), kMannequinJointCount);
  EXPECT_NEAR(c.rest_height_m, kMannequinHeightM, 1e-4f);
  EXPECT_NEAR(c.ground_height_m, 0.0f, 1e-5f);
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.pelvis)], "pelvis");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.root_motion)], "root");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.legs[0].joints.toe)], "ball_l");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.legs[1].joints.knee)], "calf_r");
  EXPECT_TRUE(r.file->rest_from_mesh);
  // Joint index = skin.joints order; the node map is explicit both ways.
  for (int j = 0; j < c.joint_count(); ++j) {
    const int node = r.file->joint_nodes[static_cast<std::size_t>(j)];
    EXPECT_EQ(r.file->node_joints[static_cast<std::size_t>(node)], j);
    EXPECT_EQ(r.file->model.nodes[static_cast<std::size_t>(node)].name,
              c.names[static_cast<std::size_t>(j)]);
  }
  // Every node name unique.
  for (std::size_t a = 0; a < r.file->model.nodes.size(); ++a) {
    for (std::size_t b = a + 1; b < r.file->model.nodes.size(); ++b) {
      EXPECT_NE(r.file->model.nodes[a].name, r.file->model.nodes[b].name);
    }
  }
}

TEST(GltfLoader, ZUpRootMatrixAndNoSkeletonPropertyGiveTheSameWorldMotion) {
  const LoadResult plain = load(make_mannequin());
  const LoadResult z = load(test::z_up_mannequin());
  ASSERT_TRUE(z.file) << z.error;
  EXPECT_NEAR(z.file->character.rest_height_m, 1.75f, 1e-4f);
  EXPECT_NEAR(z.file->character.rest_facing_rad, 0.0f, 1e-5f);
  bool noted = false;
  for (const std::string& n : z.file->notes)
    noted = noted || n.find("skeleton") != std::string::npos;
  EXPECT_TRUE(noted);
  expect_same_motion(plain.file->character, z.file->character, 1e-5f);
}

TEST(GltfLoader, MissingInverseBindMatricesAreIdentity) {
  const LoadResult plain = load(make_mannequin());
  const LoadResult r = load(test::mannequin_without_ibms());
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_NEAR(r.file->character.rest_height_m, 1.75f, 1e-4f);
  expect_same_motion(plain.file->character, r.file->character, 1e-6f);
}

TEST(GltfLoader, CentimetresAreReadFromTheRestHeightAndScaledToMetres) {
  const LoadResult plain = load(make_mannequin());
  const LoadResult r = load(test::centimetre_mannequin());
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_FLOAT_EQ(r.file->metres_per_unit, 0.01f);
  EXPECT_NEAR(r.file->character.rest_height_m, 1.75f, 1e-4f);
  ASSERT_GE(r.file->units_node, 0);
  EXPECT_EQ(r.file->model.scenes[0].nodes, std::vector<int>{r.file->units_node});
  expect_same_motion(plain.file->character, r.file->character, 1e-5f);
  // Given explicitly, the scale is taken as is.
  LoadOptions o;
  o.metres_per_unit = 0.01f;
  EXPECT_TRUE(load(test::centimetre_mannequin(), o).file);
  // A size that is no human in m, cm or mm (an 8.75 m mannequin) is refused, naming the fix.
  tinygltf::Model giant = make_mannequin();
  for (tinygltf::Node& n : giant.nodes) {
    for (double& t : n.translation) t *= 5.0;
  }
  const LoadResult bad = load(giant);
  ASSERT_FALSE(bad.file);
  EXPECT_NE(bad.error.find("--metres-per-unit"), std::string::npos) << bad.error;
}

TEST(GltfLoader, UnnamedNodesAreFoundByShapeOrARigMapByNodeIndex) {
  tinygltf::Model m = make_mannequin();
  for (tinygltf::Node& n : m.nodes) n.name.clear();
  const LoadResult by_shape = load(m);
  ASSERT_TRUE(by_shape.file) << by_shape.error;
  EXPECT_EQ(
      by_shape.file
          ->joint_nodes[static_cast<std::size_t>(by_shape.file->character.legs[0].joints.ankle)],
      18);
  // The legs folded up (hips turned 180 degrees): neither names nor shape find them.
  tinygltf::Model folded = m;
  for (const int hip : {16, 20})
    folded.nodes[static_cast<std::size_t>(hip)].rotation = {1, 0, 0, 0};
  const LoadResult none = load(folded);
  ASSERT_FALSE(none.file);
  EXPECT_NE(none.error.find("--rig-map"), std::string::npos) << none.error;
  EXPECT_NE(none.error.find("by the skeleton's shape"), std::string::npos) << none.error;
  RigMap map;
  ASSERT_EQ(parse_rig_map(R"({"schema": "holostep.rig-map/1",
      "left": {"hip": 16, "knee": 17, "ankle": "#18", "toe": 19},
      "right": {"hip": 20, "knee": 21, "ankle": 22, "toe": null}})",
                          &map),
            "");
  LoadOptions o;
  o.rig_map = &map;
  const LoadResult r = load(m, o);
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->joint_nodes[static_cast<std::size_t>(r.file->character.legs[0].joints.ankle)],
            18);
  EXPECT_EQ(r.file->character.legs[1].joints.toe, -1);
  EXPECT_EQ(r.file->joint_nodes[static_cast<std::size_t>(r.file->character.pelvis)], 2);
}

TEST(GltfLoader, RigMapErrorsAreNamed) {
  RigMap map;
  EXPECT_NE(parse_rig_map("{", &map), "");
  EXPECT_NE(parse_rig_map(R"({"schema": "other"})", &map).find("schema"), std::string::npos);
  EXPECT_NE(parse_rig_map(R"({"schema": "holostep.rig-map/1", "left": {}})", &map).find("left.hip"),
            std::string::npos);
  ASSERT_EQ(parse_rig_map(R"({"schema": "holostep.rig-map/1", "pelvis": "nope",
      "left": {"hip": "thigh_l", "knee": "calf_l", "ankle": "foot_l"},
      "right": {"hip": "thigh_r", "knee": "calf_r", "ankle": "foot_r"}})",
                          &map),
            "");
  LoadOptions o;
  o.rig_map = &map;
  const LoadResult r = load(make_mannequin(), o);
  ASSERT_FALSE(r.file);
  EXPECT_NE(r.error.find("no joint is named 'nope'"), std::string::npos) << r.error;
}

TEST(GltfLoader, NonJointNodesInsideTheHierarchyAreFoldedIn) {
  tinygltf::Model m = make_mannequin();
  const int pelvis = test::node_named(m, "pelvis");
  const int thigh = test::node_named(m, "thigh_l");
  tinygltf::Node socket;
  socket.name = "hip_socket_l";
  socket.translation = {0.03, -0.02, 0.0};
  socket.rotation = {0.0, 0.0, std::sin(0.2), std::cos(0.2)};  // turned 0.4 rad about Z
  socket.children = {thigh};
  // The thigh keeps its world place and frame: its local undoes the socket.
  const glm::quat undo = glm::conjugate(glm::angleAxis(0.4f, glm::vec3(0, 0, 1)));
  const glm::vec3 t = undo * (glm::vec3(0.09f, -0.06f, 0.0f) - glm::vec3(0.03f, -0.02f, 0.0f));
  m.nodes[static_cast<std::size_t>(thigh)].translation = {t.x, t.y, t.z};
  m.nodes[static_cast<std::size_t>(thigh)].rotation = {undo.x, undo.y, undo.z, undo.w};
  auto& kids = m.nodes[static_cast<std::size_t>(pelvis)].children;
  std::replace(kids.begin(), kids.end(), thigh, static_cast<int>(m.nodes.size()));
  m.nodes.push_back(socket);
  const LoadResult plain = load(make_mannequin());
  const LoadResult r = load(m);
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->node_joints.back(), -1);  // the socket is not a joint
  expect_same_motion(plain.file->character, r.file->character, 2e-5f);
}

TEST(GltfLoader, SeveralSkinsChooseTheOneWithLegsOrAsTold) {
  tinygltf::Model m = make_mannequin();
  tinygltf::Skin arms;
  arms.name = "arms_only";
  for (const char* n : {"upperarm_l", "lowerarm_l", "hand_l"})
    arms.joints.push_back(test::node_named(m, n));
  m.skins.insert(m.skins.begin(), arms);
  m.nodes[0].skin = 1;
  const LoadResult r = load(m);
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->skin, 1);
  EXPECT_FALSE(r.file->notes.empty());
  LoadOptions o;
  o.skin = "arms_only";
  const LoadResult told = load(m, o);
  ASSERT_FALSE(told.file);
  EXPECT_NE(told.error.find("no left leg"), std::string::npos) << told.error;
  o.skin = "7";
  EXPECT_NE(load(m, o).error.find("no skin named or numbered '7'"), std::string::npos);
}

TEST(GltfLoader, JointGivenAsAMatrixIsRewrittenAsTrs) {
  tinygltf::Model m = make_mannequin();
  tinygltf::Node& pelvis = m.nodes[static_cast<std::size_t>(test::node_named(m, "pelvis"))];
  pelvis.translation.clear();
  pelvis.matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.98, 0, 1};
  const LoadResult r = load(m);
  ASSERT_TRUE(r.file) << r.error;
  const tinygltf::Node& out =
      r.file->model.nodes[static_cast<std::size_t>(test::node_named(m, "pelvis"))];
  EXPECT_TRUE(out.matrix.empty());
  ASSERT_EQ(out.translation.size(), 3u);
  EXPECT_NEAR(out.translation[1], 0.98, 1e-6);
}

TEST(GltfLoader, BadDocumentsAreRefusedWithTheReason) {
  {
    tinygltf::Model m = make_mannequin();
    m.skins.clear();
    m.nodes[0].skin = -1;
    EXPECT_NE(load(m).error.find("no skin"), std::string::npos);
  }
  {
    tinygltf::Model m = make_mannequin();
    // head -> root: a cycle through the hierarchy.
    m.nodes[static_cast<std::size_t>(test::node_named(m, "head"))].children.push_back(1);
    EXPECT_NE(load(m).error.find("cycle"), std::string::npos) << load(m).error;
  }
  {
    tinygltf::Model m = make_mannequin();
    m.nodes[static_cast<std::size_t>(test::node_named(m, "calf_l"))].translation[1] =
        std::numeric_limits<double>::infinity();
    EXPECT_NE(load(m).error.find("non-finite"), std::string::npos) << load(m).error;
  }
  {
    tinygltf::Model m = make_mannequin();
    std::vector<float> ibm;
    read_floats(m, m.skins[0].inverseBindMatrices, 16, &ibm);
    ibm[5 * 16 + 13] = std::numeric_limits<float>::quiet_NaN();
    test::set_floats(m, m.skins[0].inverseBindMatrices, ibm);
    EXPECT_NE(load(m).error.find("not finite"), std::string::npos) << load(m).error;
  }
  {
    tinygltf::Model m = make_mannequin();
    for (const char* n : {"thigh_l", "calf_l", "foot_l", "ball_l"}) {
      m.nodes[static_cast<std::size_t>(test::node_named(m, n))].name = std::string("bone_") + n[0];
    }
    // Renamed, the leg is still found by its shape; folded up as well, it is not.
    EXPECT_TRUE(load(m).file);
    m.nodes[static_cast<std::size_t>(test::node_named(m, "bone_t"))].rotation = {1, 0, 0, 0};
    const std::string e = load(m).error;
    EXPECT_NE(e.find("no left leg"), std::string::npos) << e;
  }
  {
    tinygltf::Model m = make_mannequin();
    m.accessors[static_cast<std::size_t>(m.skins[0].inverseBindMatrices)].count = 99999;
    EXPECT_NE(load(m).error.find("past the end"), std::string::npos) << load(m).error;
  }
  {
    const std::string bytes = test::to_glb_bytes(make_mannequin());
    const LoadResult full = load_character_bytes(bytes, "m.glb", ".", {});
    EXPECT_TRUE(full.file) << full.error;
    for (const std::size_t cut :
         {std::size_t{0}, std::size_t{11}, bytes.size() / 3, bytes.size() - 5}) {
      const LoadResult r = load_character_bytes(bytes.substr(0, cut), "m.glb", ".", {});
      EXPECT_FALSE(r.file) << cut;
      EXPECT_EQ(r.error.rfind("m.glb: ", 0), 0u) << r.error;
    }
  }
}

TEST(GltfLoader, RiggedFigureFromSharedData) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rigged-figure/RiggedFigure.glb");
  const LoadResult r = load_character_file(path, {});
  ASSERT_TRUE(r.file) << r.error;
  const Character& c = r.file->character;
  EXPECT_EQ(c.joint_count(), 19);
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.pelvis)], "torso_joint_1");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.legs[0].joints.hip)], "leg_joint_L_1");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.legs[1].joints.toe)], "leg_joint_R_5");
  // SOURCE.md: the mesh is 1.45 units tall; the scene's Z_UP matrix makes it stand on +Y.
  EXPECT_NEAR(c.rest_height_m, 1.45f, 0.01f);
  EXPECT_NEAR(c.rest_facing_rad, 0.0f, 0.05f);
  EXPECT_EQ(c.root_motion, -1);
  EXPECT_FLOAT_EQ(r.file->metres_per_unit, 1.0f);
}

TEST(GltfLoader, QuaterniusRobotNeedsItsUnitsAndDrivesItsLooseFeet) {
  HOLOSTEP_SHARED_FILE(path, "gltf-quaternius-robot/robot.glb");
  const LoadResult bare = load_character_file(path, {});
  ASSERT_FALSE(bare.file);
  EXPECT_NE(bare.error.find("--metres-per-unit"), std::string::npos) << bare.error;
  LoadOptions o;
  o.metres_per_unit = 0.4f;
  o.layer_clip = "Robot_Idle";
  const LoadResult r = load_character_file(path, o);
  ASSERT_TRUE(r.file) << r.error;
  const Character& c = r.file->character;
  EXPECT_EQ(c.joint_count(), 43);
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.pelvis)], "Body");
  EXPECT_EQ(c.names[static_cast<std::size_t>(c.root_motion)], "Bone");
  EXPECT_FALSE(c.legs[0].ankle_below_knee);  // Foot.L hangs from the root
  EXPECT_EQ(c.legs[0].joints.toe, -1);
  EXPECT_GT(c.layer_frame_count, 10);
  EXPECT_NEAR(c.rest_height_m, 0.4f * 4.56f, 0.02f);
}

}  // namespace
}  // namespace holostep::runtime::gltf
