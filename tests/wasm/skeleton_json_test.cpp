// holostep.skeleton/1 (plugin/wasm/skeleton_json.h): a character written and read back drives
// the same motion as the loaded one (the module in the web preview gets nothing else), and every
// malformed field is refused by name; the module's C entry (built natively here) gives the
// library's plan bytes and its poses.
#include "plugin/wasm/skeleton_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/wasm/holostep_wasm.h"
#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "tests/support/plan_fixtures.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime {
namespace {

const gltf::CharacterFile& mannequin() {
  static const gltf::LoadResult loaded =
      gltf::load_character_model(gltf::make_mannequin(), "mannequin", {});
  EXPECT_TRUE(loaded.file) << loaded.error;
  return *loaded.file;
}

std::string mannequin_json() {
  SkeletonPlacement placement;
  placement.source = "mannequin";
  placement.nodes = mannequin().joint_nodes;
  return skeleton_to_json(mannequin().character, placement);
}

// Model-space joint positions of `c` following `plan` at time t.
std::vector<glm::vec3> pose_of(const Character& c, const Plan& plan, float t) {
  MotionAgent agent;
  EXPECT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "");
  agent.time_s = t;
  std::vector<JointTransform> locals(static_cast<std::size_t>(c.joint_count()));
  std::vector<ModelTransform> models(static_cast<std::size_t>(c.joint_count()));
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &agent;
  job.locals = locals;
  job.models = models;
  EXPECT_TRUE(job.Run());
  std::vector<glm::vec3> out;
  for (const ModelTransform& m : models) out.push_back(m.translation);
  return out;
}

// Writes `file`'s character, reads it back and drives both through the fixture plans.
void expect_same_motion_after_read_back(const gltf::CharacterFile& file) {
  const Character& original = file.character;
  SkeletonPlacement placement;
  placement.source = file.source;
  placement.nodes = file.joint_nodes;
  placement.scene_scale = file.units_node >= 0 ? file.metres_per_unit : 1.0f;
  const std::string text = skeleton_to_json(original, placement);
  RawCharacter raw;
  SkeletonPlacement read_placement;
  const SkeletonJsonResult parsed = parse_skeleton_json(text, &raw, &read_placement);
  ASSERT_TRUE(parsed.ok) << parsed.error;
  EXPECT_EQ(read_placement.nodes, file.joint_nodes);
  EXPECT_EQ(read_placement.scene_scale, placement.scene_scale);
  Character rebuilt;
  ASSERT_EQ(build_character(raw, &rebuilt), "");
  ASSERT_EQ(rebuilt.joint_count(), original.joint_count());
  EXPECT_EQ(rebuilt.names, original.names);
  EXPECT_EQ(rebuilt.pelvis, original.pelvis);
  EXPECT_EQ(rebuilt.root_motion, original.root_motion);
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(rebuilt.legs[side].joints.ankle, original.legs[side].joints.ankle);
    EXPECT_NEAR(rebuilt.legs[side].thigh_length_m, original.legs[side].thigh_length_m, 1e-6f);
  }
  EXPECT_EQ(rebuilt.rest_height_m, original.rest_height_m);
  EXPECT_EQ(rebuilt.layer_rotations.size(), original.layer_rotations.size());
  EXPECT_EQ(rebuilt.layer_name, original.layer_name);
  float worst = 0.0f;
  int poses = 0;
  for (const test::FixtureGoal& g : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(g, original.rest_height_m);
    for (int k = 0; k <= 10; ++k) {
      const float t = plan.duration_s * static_cast<float>(k) / 10.0f;
      const auto a = pose_of(original, plan, t);
      const auto b = pose_of(rebuilt, plan, t);
      for (std::size_t j = 0; j < a.size(); ++j) worst = std::max(worst, glm::length(a[j] - b[j]));
      ++poses;
    }
  }
  // Parent offsets go through a matrix and back: a float's rounding, no more.
  EXPECT_LT(worst, 1e-5f) << file.source << " over " << poses << " poses";
  std::printf("%s: %d poses of %d joints, the read-back character within %.2g m\n",
              file.source.c_str(), poses, original.joint_count(), worst);
}

TEST(SkeletonJson, ReadBackDrivesTheSameMotionAsTheMannequin) {
  expect_same_motion_after_read_back(mannequin());
  // Written again, the same text: every float goes through its shortest round-trip form.
  RawCharacter raw;
  SkeletonPlacement placement;
  ASSERT_TRUE(parse_skeleton_json(mannequin_json(), &raw, &placement).ok);
  Character rebuilt;
  ASSERT_EQ(build_character(raw, &rebuilt), "");
  EXPECT_EQ(skeleton_to_json(rebuilt, placement), mannequin_json());
}

// Third-party rigs: a Z-up root matrix and non-joint nodes (RiggedFigure); an IK-style robot in
// its own units (0.4 m per unit: the page scales its scene) with its idle clip layered on.
TEST(SkeletonJson, ReadBackDrivesTheSameMotionAsThirdPartyRigs) {
  {
    HOLOSTEP_SHARED_FILE(path, "gltf-rigged-figure/RiggedFigure.glb");
    const gltf::LoadResult loaded = gltf::load_character_file(path, {});
    ASSERT_TRUE(loaded.file) << loaded.error;
    expect_same_motion_after_read_back(*loaded.file);
  }
  HOLOSTEP_SHARED_FILE(path, "gltf-quaternius-robot/robot.glb");
  gltf::LoadOptions options;
  options.metres_per_unit = 0.4f;
  options.layer_clip = "Robot_Idle";
  const gltf::LoadResult loaded = gltf::load_character_file(path, options);
  ASSERT_TRUE(loaded.file) << loaded.error;
  ASSERT_FALSE(loaded.file->character.layer_rotations.empty());
  expect_same_motion_after_read_back(*loaded.file);
}

TEST(SkeletonJson, EveryMalformedFieldIsRefusedByName) {
  const nlohmann::json good = nlohmann::json::parse(mannequin_json());
  struct Case {
    const char* name;
    void (*mutate)(nlohmann::json&);
    const char* expected;  // in the error
  };
  const Case cases[] = {
      {"schema", [](nlohmann::json& j) { j["schema"] = "holostep.plan/1"; }, "schema"},
      {"no joints", [](nlohmann::json& j) { j["joints"] = nlohmann::json::array(); }, "joints"},
      {"parent", [](nlohmann::json& j) { j["joints"][2]["parent"] = 999; }, "joints[2].parent"},
      {"rest r",
       [](nlohmann::json& j) {
         j["joints"][1]["rest"]["r"] = {1, 2};
       },
       "joints[1].rest.r"},
      {"offset nan", [](nlohmann::json& j) { j["joints"][0]["offset"]["t"][1] = "x"; },
       "joints[0].offset.t[1]"},
      {"node", [](nlohmann::json& j) { j["joints"][3]["node"] = -4; }, "joints[3].node"},
      {"pelvis", [](nlohmann::json& j) { j.erase("pelvis"); }, "pelvis"},
      {"ankle", [](nlohmann::json& j) { j["legs"]["left"]["ankle"] = 1e9; }, "legs.left.ankle"},
      {"spine", [](nlohmann::json& j) { j["body"]["spine"] = 3; }, "body.spine"},
      {"height", [](nlohmann::json& j) { j["rest_height_m"] = 1e300; }, "rest_height_m"},
      {"scale", [](nlohmann::json& j) { j["scene_scale"] = 0; }, "scene_scale"},
      {"layer",
       [](nlohmann::json& j) {
         j["layer"] = {{"name", "x"}, {"rate_hz", 30}};
       },
       "layer.rotations"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    c.mutate(j);
    RawCharacter raw;
    SkeletonPlacement placement;
    const SkeletonJsonResult r = parse_skeleton_json(j.dump(), &raw, &placement);
    EXPECT_FALSE(r.ok) << c.name;
    EXPECT_NE(r.error.find(c.expected), std::string::npos) << c.name << ": " << r.error;
  }
  RawCharacter raw;
  SkeletonPlacement placement;
  EXPECT_EQ(parse_skeleton_json("{\"schema\": ", &raw, &placement).error, "not JSON");
}

// Mutated character files (truncations, flipped bytes, odd numbers, dropped tokens) through the
// reader and the builder, as the module meets them: a named error or a character, never a crash
// (the sanitizer lane runs this too).
TEST(SkeletonJson, MutatedFilesNeverCrashTheReaderOrTheBuilder) {
  const std::string good = mannequin_json();
  const char* const odd[] = {"nan", "1e309", "-1",     "99999999999", "\"x\"", "null",
                             "[]",  "{}",    "1e-400", "0",           "-0",    "3.5"};
  std::uint64_t x = 0x2545f4914f6cdd1dull;
  const auto next = [&x] {
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    return x * 0x2545f4914f6cdd1dull;
  };
  int refused = 0;
  int built = 0;
  constexpr int kCases = 1500;
  for (int i = 0; i < kCases; ++i) {
    std::string text = good;
    for (int m = 0, n = 1 + static_cast<int>(next() % 3); m < n; ++m) {
      const std::size_t at = next() % text.size();
      switch (next() % 4) {
        case 0:
          text.resize(at);
          break;
        case 1:
          text[at] = "0123456789-+.eE,:[]{}\"\x00\xff"[next() % 22];
          break;
        case 2: {  // a number replaced by an odd value
          const std::size_t start = text.find_first_of("-0123456789", at);
          if (start == std::string::npos) break;
          const std::size_t end = text.find_first_not_of("-+.eE0123456789", start);
          text.replace(start, end - start, odd[next() % std::size(odd)]);
          break;
        }
        default:
          text.erase(at, std::min<std::size_t>(text.size() - at, 1 + next() % 40));
      }
      if (text.empty()) break;
    }
    RawCharacter raw;
    SkeletonPlacement placement;
    const SkeletonJsonResult r = parse_skeleton_json(text, &raw, &placement);
    if (!r.ok) {
      EXPECT_FALSE(r.error.empty());
      ++refused;
      continue;
    }
    Character c;
    if (build_character(raw, &c).empty()) ++built;
  }
  std::printf(
      "%d mutated character files: %d refused by the reader, %d built, %d refused by the "
      "builder\n",
      kCases, refused, built, kCases - refused - built);
  EXPECT_GT(refused, kCases / 2);
}

TEST(WasmEntry, PlansAreTheLibrarysBytesAndRefusalsCarryItsMessage) {
  const auto model = load_default_model();
  ASSERT_TRUE(model.ok());
  for (const char* request :
       {R"({"to": [0.3, 0.2, 90]})", R"({"to": [-0.1, 0.4, -45], "foot": "right"})",
        R"({"to_world": [0.5, 0.1, 170], "steps": 4, "seed": 3, "variability": 1})"}) {
    const char* plan = holostep_wasm_plan(request);
    ASSERT_NE(plan, nullptr) << holostep_wasm_error();
    EXPECT_EQ(std::string(plan), plan_json_for_request(request, model.value().get()).json);
    EXPECT_STREQ(holostep_wasm_error(), "");
  }
  EXPECT_EQ(holostep_wasm_plan(R"({"to": [0.3, 0.2]})"), nullptr);
  EXPECT_EQ(std::string(holostep_wasm_error()),
            plan_json_for_request(R"({"to": [0.3, 0.2]})", model.value().get()).error);
  EXPECT_EQ(holostep_wasm_plan(nullptr), nullptr);
  EXPECT_EQ(holostep_wasm_set_model("{}"), 0);
  EXPECT_NE(std::string(holostep_wasm_error()).find("the model"), std::string::npos);
}

TEST(WasmEntry, PosesAreTheMotionsOfTheCharacterItWasGiven) {
  EXPECT_EQ(holostep_wasm_set_character("{\"schema\": \"holostep.skeleton/1\"}"), 0);
  EXPECT_NE(std::string(holostep_wasm_error()).find("scene_scale"), std::string::npos);
  ASSERT_EQ(holostep_wasm_set_character(mannequin_json().c_str()), 1) << holostep_wasm_error();
  const Character& c = mannequin().character;
  ASSERT_EQ(holostep_wasm_joint_count(), c.joint_count());
  EXPECT_EQ(holostep_wasm_pose(0.0f), nullptr) << "no plan started yet";
  EXPECT_EQ(holostep_wasm_start_plan("{}"), 0);
  const Plan plan = test::make_fixture_plan(test::fixture_goals()[9], c.rest_height_m);
  const std::string text = plan_to_json(plan);
  ASSERT_EQ(holostep_wasm_start_plan(text.c_str()), 1) << holostep_wasm_error();
  Plan read;
  ASSERT_TRUE(parse_plan_json(text, read).ok);
  EXPECT_EQ(holostep_wasm_duration(), read.duration_s);
  for (const float t : {0.0f, 0.5f, 1.0f, read.duration_s}) {
    const float* locals = holostep_wasm_pose(t);
    ASSERT_NE(locals, nullptr);
    const float* models = holostep_wasm_models();
    const auto expected = pose_of(c, read, t);
    for (int j = 0; j < c.joint_count(); ++j) {
      const glm::vec3 p(models[8 * j + 4], models[8 * j + 5], models[8 * j + 6]);
      EXPECT_LT(glm::length(p - expected[static_cast<std::size_t>(j)]), 1e-5f) << j << " at " << t;
      const float* l = locals + 10 * j;
      EXPECT_NEAR(l[3] * l[3] + l[4] * l[4] + l[5] * l[5] + l[6] * l[6], 1.0f, 1e-4f);
    }
  }
}

}  // namespace
}  // namespace holostep::runtime
