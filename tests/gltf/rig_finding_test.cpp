// The order in which the loader takes a rig's parts (rig map, VRM map, names, shape) on the
// built-in mannequin, whose every part is known by name: renamed, mapped or stripped of names,
// each source must give back the same joints.
#include <gtest/gtest.h>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "tests/gltf/gltf_fixtures.h"

namespace holostep::runtime::gltf {
namespace {

Character mannequin_character() {
  LoadResult r = load_character_model(make_mannequin(), "mannequin", {});
  EXPECT_TRUE(r.file) << r.error;
  return r.file->character;
}

void expect_parts_equal(const Character& want, const Character& got, const std::string& what) {
  EXPECT_EQ(got.pelvis, want.pelvis) << what;
  for (int s = 0; s < 2; ++s) {
    const auto& a = want.legs[static_cast<std::size_t>(s)].joints;
    const auto& b = got.legs[static_cast<std::size_t>(s)].joints;
    EXPECT_EQ(b.hip, a.hip) << what;
    EXPECT_EQ(b.knee, a.knee) << what;
    EXPECT_EQ(b.ankle, a.ankle) << what;
    EXPECT_EQ(b.toe, a.toe) << what;
    const auto& x = want.body.arms[static_cast<std::size_t>(s)];
    const auto& y = got.body.arms[static_cast<std::size_t>(s)];
    EXPECT_EQ(y.clavicle, x.clavicle) << what;
    EXPECT_EQ(y.upper, x.upper) << what;
    EXPECT_EQ(y.lower, x.lower) << what;
    EXPECT_EQ(y.hand, x.hand) << what;
  }
  EXPECT_EQ(got.body.spine, want.body.spine) << what;
  EXPECT_EQ(got.body.neck, want.body.neck) << what;
  EXPECT_EQ(got.body.head, want.body.head) << what;
}

// The mannequin with every joint renamed "bone_<node>".
tinygltf::Model unnamed_mannequin() {
  tinygltf::Model m = make_mannequin();
  for (const int nd : m.skins[0].joints) {
    m.nodes[static_cast<std::size_t>(nd)].name = "bone_" + std::to_string(nd);
  }
  return m;
}

TEST(RigFinding, MannequinNamesGiveEveryPart) {
  const Character c = mannequin_character();
  const auto name = [&c](int j) { return c.names[static_cast<std::size_t>(j)]; };
  EXPECT_EQ(name(c.body.arms[0].clavicle), "clavicle_l");
  EXPECT_EQ(name(c.body.arms[0].upper), "upperarm_l");
  EXPECT_EQ(name(c.body.arms[1].lower), "lowerarm_r");
  EXPECT_EQ(name(c.body.arms[1].hand), "hand_r");
  ASSERT_EQ(c.body.spine.size(), 3u);
  EXPECT_EQ(name(c.body.spine[0]), "spine_01");
  EXPECT_EQ(name(c.body.spine[2]), "spine_03");
  EXPECT_EQ(name(c.body.neck), "neck_01");
  EXPECT_EQ(name(c.body.head), "head");
}

TEST(RigFinding, UnnamedJointsAreFoundByShape) {
  const Character want = mannequin_character();
  LoadResult r = load_character_model(unnamed_mannequin(), "unnamed", {});
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->legs_from.rfind("the skeleton's shape", 0), 0u) << r.file->legs_from;
  EXPECT_EQ(r.file->arms_from, "the skeleton's shape");
  expect_parts_equal(want, r.file->character, "by shape");
}

TEST(RigFinding, VrmZeroHumanBonesComeBeforeNames) {
  // VRM 0.x: extensions.VRM.humanoid.humanBones = [{bone, node}], here with the arms swapped
  // against the names so that the map visibly wins.
  const Character want = mannequin_character();
  tinygltf::Model m = make_mannequin();
  const auto node = [&m](const char* n) { return tinygltf::Value(test::node_named(m, n)); };
  const std::pair<const char*, const char*> bones[] = {{"hips", "pelvis"},
                                                       {"leftUpperLeg", "thigh_l"},
                                                       {"leftLowerLeg", "calf_l"},
                                                       {"leftFoot", "foot_l"},
                                                       {"leftToes", "ball_l"},
                                                       {"rightUpperLeg", "thigh_r"},
                                                       {"rightLowerLeg", "calf_r"},
                                                       {"rightFoot", "foot_r"},
                                                       {"rightToes", "ball_r"},
                                                       {"leftUpperArm", "upperarm_l"},
                                                       {"leftLowerArm", "lowerarm_l"},
                                                       {"leftHand", "hand_l"},
                                                       {"rightUpperArm", "upperarm_r"},
                                                       {"rightLowerArm", "lowerarm_r"},
                                                       {"rightHand", "hand_r"},
                                                       {"neck", "neck_01"},
                                                       {"head", "head"},
                                                       {"leftShoulder", "clavicle_l"},
                                                       {"rightShoulder", "clavicle_r"}};
  tinygltf::Value::Array list;
  for (const auto& [bone, joint] : bones) {
    tinygltf::Value::Object b;
    b["bone"] = tinygltf::Value(std::string(bone));
    b["node"] = node(joint);
    list.emplace_back(b);
  }
  list.emplace_back(tinygltf::Value(std::string("not an object")));  // skipped with a note
  tinygltf::Value::Object humanoid;
  humanoid["humanBones"] = tinygltf::Value(list);
  tinygltf::Value::Object vrm;
  vrm["humanoid"] = tinygltf::Value(humanoid);
  m.extensions["VRM"] = tinygltf::Value(vrm);
  // Names that would read otherwise: swap the arms' names (the map above holds node indices).
  for (tinygltf::Node& n : m.nodes) {
    for (const auto& [a, b] : {std::pair<const char*, const char*>{"upperarm_l", "upperarm_r"},
                               {"lowerarm_l", "lowerarm_r"},
                               {"hand_l", "hand_r"},
                               {"clavicle_l", "clavicle_r"}}) {
      if (n.name == a) {
        n.name = b;
      } else if (n.name == b) {
        n.name = a;
      }
    }
  }
  LoadResult r = load_character_model(std::move(m), "vrm0", {});
  ASSERT_TRUE(r.file) << r.error;
  EXPECT_EQ(r.file->legs_from, "VRM humanoid (VRM)");
  EXPECT_EQ(r.file->arms_from, "VRM humanoid (VRM)");
  expect_parts_equal(want, r.file->character, "VRM 0.x");
  bool noted = false;
  for (const std::string& n : r.file->notes) noted = noted || n.find("humanBones[19]") != n.npos;
  EXPECT_TRUE(noted);
}

TEST(RigFinding, RigMapOverridesAndMayNameOnlyTheUpperBody) {
  const Character want = mannequin_character();
  // Only the arms, spine, neck and head (legs then come from the names).
  RigMap map;
  ASSERT_EQ(parse_rig_map(R"({"schema": "holostep.rig-map/1",
      "arms": {"left": {"upper": "upperarm_l", "lower": "lowerarm_l", "hand": null},
               "right": {"clavicle": "clavicle_r", "upper": "upperarm_r"}},
      "spine": ["spine_01", "spine_02"], "neck": "neck_01", "head": "#7"})",
                          &map),
            "");
  EXPECT_FALSE(map.has_legs);
  LoadOptions o;
  o.rig_map = &map;
  LoadResult r = load_character_model(make_mannequin(), "mapped", o);
  ASSERT_TRUE(r.file) << r.error;
  const Character& c = r.file->character;
  EXPECT_EQ(r.file->legs_from, "joint names");
  EXPECT_EQ(r.file->arms_from, "rig map");
  EXPECT_EQ(r.file->spine_from, "rig map");
  EXPECT_EQ(c.body.arms[0].upper, want.body.arms[0].upper);
  EXPECT_EQ(c.body.arms[0].hand, -1);  // the map said none
  EXPECT_EQ(c.body.arms[0].clavicle, -1);
  EXPECT_EQ(c.body.arms[1].lower, -1);
  EXPECT_EQ(c.body.spine, (std::vector<int>{want.body.spine[0], want.body.spine[1]}));
  EXPECT_EQ(c.body.head, want.body.head);
  EXPECT_EQ(c.legs[0].joints.hip, want.legs[0].joints.hip);
  // A map whose legs are given still reads as before (backward compatible).
  RigMap legs;
  ASSERT_EQ(parse_rig_map(R"({"schema": "holostep.rig-map/1",
      "left": {"hip": "thigh_l", "knee": "calf_l", "ankle": "foot_l"},
      "right": {"hip": "thigh_r", "knee": "calf_r", "ankle": "foot_r", "toe": null}})",
                          &legs),
            "");
  EXPECT_TRUE(legs.has_legs);
  o.rig_map = &legs;
  LoadResult l = load_character_model(unnamed_mannequin(), "legs mapped", o);
  ASSERT_FALSE(l.file);  // the names are gone, so the map's names do not resolve
  EXPECT_NE(l.error.find("no joint is named 'thigh_l'"), std::string::npos) << l.error;
  LoadResult k = load_character_model(make_mannequin(), "legs mapped", o);
  ASSERT_TRUE(k.file) << k.error;
  EXPECT_EQ(k.file->legs_from, "rig map");
  EXPECT_EQ(k.file->character.legs[0].joints.toe, -1);
  EXPECT_EQ(k.file->arms_from, "joint names");
  // Malformed upper-body entries are named.
  RigMap bad;
  EXPECT_NE(parse_rig_map(R"({"schema": "holostep.rig-map/1", "spine": "spine_01"})", &bad)
                .find("\"spine\" must be an array"),
            std::string::npos);
  EXPECT_NE(
      parse_rig_map(R"({"schema": "holostep.rig-map/1", "arms": {"left": {"hand": "x"}}})", &bad)
          .find("arms.left.upper"),
      std::string::npos);
}

}  // namespace
}  // namespace holostep::runtime::gltf
