// Characters and models through the C ABI: the mannequin is the runtime's (joints, parents,
// legs, rest pose); a real glTF rig loads the same from a file and from memory, by names and by a
// rig map; a model loads the same from a file, from memory and built in.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "tests/plugin/plugin_fixture.h"
#include "tests/support/shared_data.h"

namespace holostep::test {
namespace {

namespace rt = holostep::runtime;

std::string joint_name(const holostep_character* c, int32_t i) {
  size_t n = 0;
  holostep_character_joint_name(c, i, nullptr, 0, &n);  // asks for the length
  std::string s(n + 1, '#');
  EXPECT_EQ(holostep_character_joint_name(c, i, s.data(), s.size(), &n), HOLOSTEP_OK);
  EXPECT_EQ(s[n], '\0');
  s.resize(n);
  return s;
}

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int32_t> parents;
  holostep_character_info info{};
};

Skeleton skeleton_of(const holostep_character* c) {
  Skeleton s;
  s.info.size = sizeof s.info;
  EXPECT_EQ(holostep_character_info_get(c, &s.info), HOLOSTEP_OK);
  s.parents.resize(static_cast<std::size_t>(s.info.joint_count));
  size_t written = 0;
  EXPECT_EQ(holostep_character_parents(c, s.parents.data(), s.parents.size(), &written),
            HOLOSTEP_OK);
  for (int32_t j = 0; j < s.info.joint_count; ++j) s.names.push_back(joint_name(c, j));
  return s;
}

TEST(CharacterApi, MannequinIsTheRuntimes) {
  holostep_character* c = nullptr;
  ASSERT_OK(holostep_character_load_mannequin(&c));
  const Skeleton s = skeleton_of(c);
  rt::gltf::LoadResult r =
      rt::gltf::load_character_model(rt::gltf::make_mannequin(), "mannequin", {});
  ASSERT_TRUE(r.file != nullptr) << r.error;
  const rt::Character& e = r.file->character;
  ASSERT_EQ(s.info.joint_count, rt::gltf::kMannequinJointCount);
  ASSERT_EQ(s.info.joint_count, e.joint_count());
  for (int32_t j = 0; j < e.joint_count(); ++j) {
    EXPECT_EQ(s.names[static_cast<std::size_t>(j)], e.names[static_cast<std::size_t>(j)]);
    EXPECT_EQ(s.parents[static_cast<std::size_t>(j)], e.parents[static_cast<std::size_t>(j)]);
    // A parent comes first or the joint is a root.
    EXPECT_LT(s.parents[static_cast<std::size_t>(j)], s.info.joint_count);
  }
  EXPECT_EQ(s.names[static_cast<std::size_t>(s.info.pelvis)], "pelvis");
  EXPECT_EQ(s.names[static_cast<std::size_t>(s.info.legs[HOLOSTEP_FOOT_LEFT][0])], "thigh_l");
  EXPECT_EQ(s.names[static_cast<std::size_t>(s.info.legs[HOLOSTEP_FOOT_LEFT][2])], "foot_l");
  EXPECT_EQ(s.names[static_cast<std::size_t>(s.info.legs[HOLOSTEP_FOOT_RIGHT][1])], "calf_r");
  EXPECT_EQ(s.names[static_cast<std::size_t>(s.info.legs[HOLOSTEP_FOOT_RIGHT][3])], "ball_r");
  EXPECT_NEAR(s.info.rest_height_m, rt::gltf::kMannequinHeightM, 0.05f);
  int32_t index = -1;
  ASSERT_OK(holostep_character_find_joint(c, "foot_r", &index));
  EXPECT_EQ(index, s.info.legs[HOLOSTEP_FOOT_RIGHT][2]);

  std::vector<holostep_joint_transform> rest(static_cast<std::size_t>(s.info.joint_count));
  std::vector<float> models(rest.size() * HOLOSTEP_MATRIX_FLOATS);
  ASSERT_OK(holostep_character_rest_pose(c, rest.data(), models.data(), rest.size()));
  for (std::size_t j = 0; j < rest.size(); ++j) {
    EXPECT_EQ(rest[j].translation[1], e.rest_locals[j].translation.y);
    EXPECT_EQ(rest[j].rotation[3], e.rest_locals[j].rotation.w);
    EXPECT_EQ(models[j * 16 + 13], e.rest_models[j].translation.y);
  }
  // The rest ankles stand above the ground, the head's top at the rest height.
  const int ankle = s.info.legs[HOLOSTEP_FOOT_LEFT][2];
  EXPECT_GT(models[static_cast<std::size_t>(ankle) * 16 + 13], s.info.ground_height_m);
  ASSERT_OK(holostep_character_destroy(c));
}

// Khronos's Rigged Figure: 19 joints, legs leg_joint_{L,R}_{1,2,3} and toes leg_joint_*_5
// (../shared/data/gltf-rigged-figure/SOURCE.md).
TEST(CharacterApi, RealRigFromFileMemoryAndRigMap) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rigged-figure/RiggedFigure.glb");
  holostep_character* from_file = nullptr;
  ASSERT_OK(holostep_character_load_file(path.c_str(), nullptr, &from_file));
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  holostep_character* from_memory = nullptr;
  ASSERT_OK(holostep_character_load_memory(data.data(), data.size(), "RiggedFigure.glb", nullptr,
                                           &from_memory));
  holostep_character_options o;
  ASSERT_OK(holostep_character_options_init(&o));
  const char* map = R"({"schema": "holostep.rig-map/1", "pelvis": "torso_joint_1",
      "left": {"hip": "leg_joint_L_1", "knee": "leg_joint_L_2", "ankle": "leg_joint_L_3",
               "toe": "leg_joint_L_5"},
      "right": {"hip": "leg_joint_R_1", "knee": "leg_joint_R_2", "ankle": "leg_joint_R_3",
                "toe": "leg_joint_R_5"}})";
  o.rig_map_json = map;
  holostep_character* mapped = nullptr;
  ASSERT_OK(holostep_character_load_file(path.c_str(), &o, &mapped));

  const Skeleton a = skeleton_of(from_file);
  const Skeleton b = skeleton_of(from_memory);
  const Skeleton c = skeleton_of(mapped);
  EXPECT_EQ(a.info.joint_count, 19);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.parents, b.parents);
  EXPECT_EQ(a.names, c.names);
  const char* expect[2][4] = {{"leg_joint_L_1", "leg_joint_L_2", "leg_joint_L_3", "leg_joint_L_5"},
                              {"leg_joint_R_1", "leg_joint_R_2", "leg_joint_R_3", "leg_joint_R_5"}};
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(a.names[static_cast<std::size_t>(a.info.legs[f][k])], expect[f][k]) << f << k;
      EXPECT_EQ(c.info.legs[f][k], a.info.legs[f][k]);
      EXPECT_EQ(b.info.legs[f][k], a.info.legs[f][k]);
    }
  }
  EXPECT_EQ(a.names[static_cast<std::size_t>(a.info.pelvis)], "torso_joint_1");
  // 1.45 units tall, metres-scale (SOURCE.md).
  EXPECT_NEAR(a.info.rest_height_m, 1.45f, 0.1f);

  // The rig animates: a plan sized to it drives its feet to their footprints.
  holostep_plan_request r;
  holostep_plan_request_init(&r);
  r.body_height_m = a.info.rest_height_m;
  r.goal = {0.15f, 0.1f, 1.2f};
  holostep_plan* plan = nullptr;
  ASSERT_OK(holostep_plan_create(nullptr, &r, &plan));
  holostep_agent* agent = nullptr;
  ASSERT_OK(holostep_agent_create(from_memory, plan, nullptr, &agent));
  holostep_agent_state s;
  s.size = sizeof s;
  float duration = 0.0f;
  ASSERT_OK(holostep_agent_duration(agent, &duration));
  ASSERT_OK(holostep_agent_state_get(agent, duration, &s));
  holostep_footprint fp[HOLOSTEP_MAX_FOOTPRINTS];
  size_t n = 0;
  ASSERT_OK(holostep_plan_footprints(plan, fp, HOLOSTEP_MAX_FOOTPRINTS, &n));
  for (size_t i = 0; i < n; ++i) {
    if (i + 2 < n) continue;  // the last footprint of each foot
    EXPECT_NEAR(s.feet[fp[i].foot].pose.x_m, fp[i].pose.x_m, 2e-3f) << i;
    EXPECT_NEAR(s.feet[fp[i].foot].pose.y_m, fp[i].pose.y_m, 2e-3f) << i;
  }
  holostep_agent_destroy(agent);
  holostep_plan_destroy(plan);
  holostep_character_destroy(from_file);
  holostep_character_destroy(from_memory);
  holostep_character_destroy(mapped);
}

TEST(ModelApi, FileMemoryAndBuiltInAreTheSameModel) {
  const std::string text(rt::default_model_json());
  const std::string path = temp_dir("plugin_model") + "/default.model.json";
  std::ofstream(path, std::ios::binary) << text;
  holostep_model *file = nullptr, *memory = nullptr, *builtin = nullptr;
  ASSERT_OK(holostep_model_load_file(path.c_str(), &file));
  ASSERT_OK(holostep_model_load_memory(text.data(), text.size(), "default", &memory));
  ASSERT_OK(holostep_model_load_default(&builtin));
  int32_t subjects = -1;
  ASSERT_OK(holostep_model_subject_count(builtin, &subjects));
  EXPECT_EQ(subjects, rt::load_default_model().value()->subject_count());

  const char* request = R"({"to": [0.2, 0.3, -100], "seed": 5, "variability": 1})";
  std::string answers[3];
  holostep_model* models[3] = {file, memory, builtin};
  for (int i = 0; i < 3; ++i) {
    size_t n = 0;
    holostep_model_plan_json(models[i], request, nullptr, 0, &n);
    answers[i].resize(n);
    ASSERT_OK(holostep_model_plan_json(models[i], request, answers[i].data(), n, &n));
  }
  EXPECT_EQ(answers[0], answers[2]);
  EXPECT_EQ(answers[1], answers[2]);
  for (holostep_model* m : models) ASSERT_OK(holostep_model_destroy(m));
}

}  // namespace
}  // namespace holostep::test
