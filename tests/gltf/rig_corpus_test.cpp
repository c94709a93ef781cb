// The body parts the loader finds in the real characters of ../shared/data (gltf-rig-corpus,
// RiggedFigure, the Quaternius robot), against what each file is (its SOURCE.md, its own VRM
// map, its joint names), and the shape finder against the names: run on the rest pose of a rig
// whose names are known, it must find the same joints.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/gltf/rig_structure.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime::gltf {
namespace {

std::string name_of(const CharacterFile& f, int joint) {
  return joint < 0 ? std::string("-") : f.character.names[static_cast<std::size_t>(joint)];
}

// Every part as names, in one line: legs, arms, spine, neck, head.
std::string parts_by_name(const CharacterFile& f) {
  const Character& c = f.character;
  std::ostringstream os;
  os << "pelvis " << name_of(f, c.pelvis);
  for (const LegRig& l : c.legs) {
    os << " | leg " << name_of(f, l.joints.hip) << " " << name_of(f, l.joints.knee) << " "
       << name_of(f, l.joints.ankle) << " " << name_of(f, l.joints.toe);
  }
  for (const ArmJoints& a : c.body.arms) {
    os << " | arm " << name_of(f, a.clavicle) << " " << name_of(f, a.upper) << " "
       << name_of(f, a.lower) << " " << name_of(f, a.hand);
  }
  os << " | spine";
  for (const int s : c.body.spine) os << " " << name_of(f, s);
  os << " | neck " << name_of(f, c.body.neck) << " | head " << name_of(f, c.body.head);
  return os.str();
}

std::unique_ptr<CharacterFile> load_shared(const std::string& path, const LoadOptions& o = {}) {
  LoadResult r = load_character_file(path, o);
  EXPECT_TRUE(r.file) << r.error;
  return std::move(r.file);
}

// The shape finder on a loaded character's rest pose, as node indices in the same layout.
struct ShapeParts {
  FoundRig rig;
  BodyJoints body;
};
ShapeParts by_shape(const Character& c) {
  std::vector<int> parents(c.parents.begin(), c.parents.end());
  std::vector<glm::dvec3> pos;
  for (const ModelTransform& m : c.rest_models) pos.emplace_back(m.translation);
  StructureRig s;
  EXPECT_EQ(find_legs_by_structure(parents, pos, &s), "");
  return {s.rig, find_body_by_structure(parents, pos, s.rig.pelvis, s.rig.legs, s.facing)};
}

void expect_same_parts(const Character& c, const ShapeParts& s, const std::string& what) {
  EXPECT_EQ(s.rig.pelvis, c.pelvis) << what;
  for (int side = 0; side < 2; ++side) {
    const LegJoints& a = s.rig.legs[static_cast<std::size_t>(side)];
    const LegJoints& b = c.legs[static_cast<std::size_t>(side)].joints;
    EXPECT_EQ(a.hip, b.hip) << what << " side " << side;
    EXPECT_EQ(a.knee, b.knee) << what << " side " << side;
    EXPECT_EQ(a.ankle, b.ankle) << what << " side " << side;
    EXPECT_EQ(a.toe, b.toe) << what << " side " << side;
    const ArmJoints& x = s.body.arms[static_cast<std::size_t>(side)];
    const ArmJoints& y = c.body.arms[static_cast<std::size_t>(side)];
    EXPECT_EQ(x.clavicle, y.clavicle) << what << " side " << side;
    EXPECT_EQ(x.upper, y.upper) << what << " side " << side;
    EXPECT_EQ(x.lower, y.lower) << what << " side " << side;
    EXPECT_EQ(x.hand, y.hand) << what << " side " << side;
  }
  EXPECT_EQ(s.body.spine, c.body.spine) << what;
  EXPECT_EQ(s.body.neck, c.body.neck) << what;
  EXPECT_EQ(s.body.head, c.body.head) << what;
}

TEST(RigCorpus, MixamoRigsByNames) {
  const std::string mixamo =
      "pelvis mixamorig:Hips"
      " | leg mixamorig:LeftUpLeg mixamorig:LeftLeg mixamorig:LeftFoot mixamorig:LeftToeBase"
      " | leg mixamorig:RightUpLeg mixamorig:RightLeg mixamorig:RightFoot mixamorig:RightToeBase"
      " | arm mixamorig:LeftShoulder mixamorig:LeftArm mixamorig:LeftForeArm mixamorig:LeftHand"
      " | arm mixamorig:RightShoulder mixamorig:RightArm mixamorig:RightForeArm "
      "mixamorig:RightHand"
      " | spine mixamorig:Spine mixamorig:Spine1 mixamorig:Spine2"
      " | neck mixamorig:Neck | head mixamorig:Head";
  for (const char* file : {"gltf-rig-corpus/Xbot.glb", "gltf-rig-corpus/Soldier.glb"}) {
    HOLOSTEP_SHARED_FILE(path, file);
    const auto f = load_shared(path);
    ASSERT_TRUE(f);
    EXPECT_EQ(parts_by_name(*f), mixamo) << file;
    EXPECT_EQ(f->legs_from, "joint names");
    EXPECT_EQ(f->arms_from, "joint names");
    // The shape alone finds the same joints.
    expect_same_parts(f->character, by_shape(f->character), file);
  }
  HOLOSTEP_SHARED_FILE(rpm, "gltf-rig-corpus/readyplayer.me.glb");
  const auto f = load_shared(rpm);
  ASSERT_TRUE(f);
  std::string unprefixed = mixamo;
  for (std::size_t at; (at = unprefixed.find("mixamorig:")) != std::string::npos;) {
    unprefixed.erase(at, 10);
  }
  EXPECT_EQ(parts_by_name(*f), unprefixed);
  expect_same_parts(f->character, by_shape(f->character), "readyplayer.me");
}

TEST(RigCorpus, QuaterniusRobotsAndRiggedFigureByNames) {
  const std::string robot =
      "pelvis Body | leg UpperLeg.L LowerLeg.L Foot.L - | leg UpperLeg.R LowerLeg.R Foot.R -"
      " | arm Shoulder.L UpperArm.L LowerArm.L - | arm Shoulder.R UpperArm.R LowerArm.R -"
      " | spine Hips Abdomen Torso | neck Neck | head Head";
  {
    HOLOSTEP_SHARED_FILE(path, "gltf-quaternius-robot/robot.glb");
    LoadOptions o;
    o.metres_per_unit = 0.4f;
    const auto f = load_shared(path, o);
    ASSERT_TRUE(f);
    EXPECT_EQ(parts_by_name(*f), robot);
  }
  {
    HOLOSTEP_SHARED_FILE(path, "gltf-rig-corpus/RobotExpressive.glb");
    const auto f = load_shared(path);
    ASSERT_TRUE(f);
    EXPECT_EQ(parts_by_name(*f), robot);
  }
  HOLOSTEP_SHARED_FILE(path, "gltf-rigged-figure/RiggedFigure.glb");
  const auto f = load_shared(path);
  ASSERT_TRUE(f);
  EXPECT_EQ(parts_by_name(*f),
            "pelvis torso_joint_1 | leg leg_joint_L_1 leg_joint_L_2 leg_joint_L_3 leg_joint_L_5"
            " | leg leg_joint_R_1 leg_joint_R_2 leg_joint_R_3 leg_joint_R_5"
            " | arm - arm_joint_L_1 arm_joint_L_2 arm_joint_L_3"
            " | arm - arm_joint_R_1 arm_joint_R_2 arm_joint_R_3"
            " | spine torso_joint_2 torso_joint_3 | neck neck_joint_1 | head neck_joint_2");
  expect_same_parts(f->character, by_shape(f->character), "RiggedFigure");
}

TEST(RigCorpus, CesiumMansUnnamedJointsByShapeAreRiggedFiguresByName) {
  // SOURCE.md: CesiumMan's 19 joints have no names; it is Khronos's RiggedFigure skeleton (same
  // node layout, same rest pose), whose joints are named. The shape must find what the names do.
  HOLOSTEP_SHARED_FILE(cesium, "gltf-rig-corpus/CesiumMan.gltf");
  HOLOSTEP_SHARED_FILE(figure, "gltf-rigged-figure/RiggedFigure.glb");
  const auto c = load_shared(cesium);
  const auto r = load_shared(figure);
  ASSERT_TRUE(c && r);
  ASSERT_EQ(c->joint_nodes, r->joint_nodes);
  for (const std::string& n : c->character.names) EXPECT_EQ(n, "");
  EXPECT_EQ(c->legs_from, "the skeleton's shape (facing from the toes)");
  EXPECT_EQ(c->arms_from, "the skeleton's shape");
  expect_same_parts(
      r->character,
      ShapeParts{{c->character.pelvis, {c->character.legs[0].joints, c->character.legs[1].joints}},
                 c->character.body},
      "CesiumMan");
}

TEST(RigCorpus, VrmHumanoidMapComesFirst) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rig-corpus/Example_vrm1.vrm");
  const auto f = load_shared(path);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->legs_from, "VRM humanoid (VRMC_vrm)");
  EXPECT_EQ(f->arms_from, "VRM humanoid (VRMC_vrm)");
  EXPECT_EQ(f->head_from, "VRM humanoid (VRMC_vrm)");
  // The file's own map, read here with a plain JSON parser from the GLB's JSON chunk.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 20u);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  const nlohmann::json j = nlohmann::json::parse(bytes.substr(20, length));
  const nlohmann::json& bones = j["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"];
  const Character& c = f->character;
  const auto node = [&f](int joint) {
    return joint < 0 ? -1 : f->joint_nodes[static_cast<std::size_t>(joint)];
  };
  EXPECT_EQ(node(c.pelvis), bones["hips"]["node"]);
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = sides[s];
    const LegJoints& l = c.legs[static_cast<std::size_t>(s)].joints;
    EXPECT_EQ(node(l.hip), bones[p + "UpperLeg"]["node"]);
    EXPECT_EQ(node(l.knee), bones[p + "LowerLeg"]["node"]);
    EXPECT_EQ(node(l.ankle), bones[p + "Foot"]["node"]);
    EXPECT_EQ(node(l.toe), bones[p + "Toes"]["node"]);
    const ArmJoints& a = c.body.arms[static_cast<std::size_t>(s)];
    EXPECT_EQ(node(a.clavicle), bones[p + "Shoulder"]["node"]);
    EXPECT_EQ(node(a.upper), bones[p + "UpperArm"]["node"]);
    EXPECT_EQ(node(a.lower), bones[p + "LowerArm"]["node"]);
    EXPECT_EQ(node(a.hand), bones[p + "Hand"]["node"]);
  }
  EXPECT_EQ(node(c.body.neck), bones["neck"]["node"]);
  EXPECT_EQ(node(c.body.head), bones["head"]["node"]);
  ASSERT_EQ(c.body.spine.size(), 2u);
  EXPECT_EQ(node(c.body.spine[0]), bones["spine"]["node"]);
  EXPECT_EQ(node(c.body.spine[1]), bones["chest"]["node"]);
}

TEST(RigCorpus, AQuadrupedIsRefusedSayingWhy) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rig-corpus/Fox.glb");
  const LoadResult r = load_character_file(path, {});
  EXPECT_FALSE(r.file);
  EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("not a humanoid"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("from vertical"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace holostep::runtime::gltf
