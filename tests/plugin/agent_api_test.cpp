// Agents through the C ABI: the pose is the runtime's EvaluatePoseJob pose bit for bit (locals as
// TRS in glTF quaternion order, models as column-major matrices); the state agrees with the
// plan's footprints (feet end on their last footprints, the swinging foot is the one between its
// lift and land); objects outlive their handles safely.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/evaluate_pose.h"
#include "tests/plugin/plugin_fixture.h"
#include "tests/plugin/runtime_plan.h"

namespace holostep::test {
namespace {

namespace rt = holostep::runtime;
constexpr double kPi = 3.14159265358979323846;

// The runtime's own pose of the same character and plan, evaluated here without the plugin.
struct RuntimeReference {
  std::unique_ptr<rt::gltf::CharacterFile> file;
  rt::Plan plan;
  rt::MotionAgent agent;
  explicit RuntimeReference(const holostep_plan_request& request) {
    rt::gltf::LoadResult r =
        rt::gltf::load_character_model(rt::gltf::make_mannequin(), "mannequin", {});
    EXPECT_TRUE(r.file != nullptr) << r.error;
    file = std::move(r.file);
    plan = runtime_plan(rt::load_default_model().value().get(), request);
    EXPECT_EQ(rt::start_plan(file->character, plan, rt::MotionSettings{}, &agent), "");
  }
  void pose(float t, std::vector<rt::JointTransform>* locals,
            std::vector<rt::ModelTransform>* models) {
    const auto n = static_cast<std::size_t>(file->character.joint_count());
    locals->resize(n);
    models->resize(n);
    agent.time_s = t;
    rt::EvaluatePoseJob job;
    job.character = &file->character;
    job.agent = &agent;
    job.locals = *locals;
    job.models = *models;
    ASSERT_TRUE(job.Run());
  }
};

class AgentApi : public PluginObjects {};

TEST_F(AgentApi, PoseIsTheRuntimePose) {
  RuntimeReference ref(sample_request());  // the fixture's plan
  float duration = 0.0f;
  ASSERT_OK(holostep_agent_duration(agent, &duration));
  ASSERT_GT(duration, 0.5f);
  const auto n = static_cast<std::size_t>(joints);
  std::vector<holostep_joint_transform> locals(n);
  std::vector<float> models(n * HOLOSTEP_MATRIX_FLOATS);
  std::vector<rt::JointTransform> rl;
  std::vector<rt::ModelTransform> rm;
  for (int k = 0; k <= 20; ++k) {
    const float t = duration * static_cast<float>(k) / 20.0f;
    ASSERT_OK(holostep_agent_evaluate(agent, t, locals.data(), models.data(), n));
    ref.pose(t, &rl, &rm);
    for (std::size_t j = 0; j < n; ++j) {
      const holostep_joint_transform& c = locals[j];
      EXPECT_EQ(c.translation[0], rl[j].translation.x);
      EXPECT_EQ(c.translation[1], rl[j].translation.y);
      EXPECT_EQ(c.translation[2], rl[j].translation.z);
      EXPECT_EQ(c.rotation[0], rl[j].rotation.x);
      EXPECT_EQ(c.rotation[1], rl[j].rotation.y);
      EXPECT_EQ(c.rotation[2], rl[j].rotation.z);
      EXPECT_EQ(c.rotation[3], rl[j].rotation.w);
      EXPECT_EQ(c.scale[1], rl[j].scale.y);
      // The matrix maps a joint-space point as the runtime's similarity does.
      const float* m = &models[j * HOLOSTEP_MATRIX_FLOATS];
      const glm::vec3 p(0.1f, -0.2f, 0.3f);
      const glm::vec3 expected = rt::apply(rm[j], p);
      for (int row = 0; row < 3; ++row) {
        const float got = m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row];
        EXPECT_NEAR(got, expected[row], 1e-6f) << "joint " << j << " t " << t;
      }
      EXPECT_EQ(m[12], rm[j].translation.x);
      EXPECT_EQ(m[3], 0.0f);
      EXPECT_EQ(m[15], 1.0f);
    }
  }
  // Only one of the arrays is enough, and gives the same numbers.
  std::vector<float> models_only(n * HOLOSTEP_MATRIX_FLOATS);
  ASSERT_OK(holostep_agent_evaluate(agent, 0.7f, nullptr, models_only.data(), n));
  ASSERT_OK(holostep_agent_evaluate(agent, 0.7f, locals.data(), models.data(), n));
  EXPECT_EQ(models_only, models);
}

// Feet start on the request's start, end on their last footprints, and the swinging foot is the
// one between its lift and land.
TEST_F(AgentApi, StateFollowsTheFootprints) {
  holostep_plan_info info;
  info.size = sizeof info;
  ASSERT_OK(holostep_plan_info_get(plan, &info));
  holostep_footprint fp[HOLOSTEP_MAX_FOOTPRINTS];
  size_t count = 0;
  ASSERT_OK(holostep_agent_footprints(agent, fp, HOLOSTEP_MAX_FOOTPRINTS, &count));
  ASSERT_GE(count, 2u);

  holostep_ground_pose end_pose[2] = {info.start.left, info.start.right};
  for (size_t i = 0; i < count; ++i) end_pose[fp[i].foot] = fp[i].pose;
  const holostep_ground_pose start_pose[2] = {info.start.left, info.start.right};

  holostep_agent_state s;
  s.size = sizeof s;
  for (int foot = 0; foot < 2; ++foot) {
    ASSERT_OK(holostep_agent_state_get(agent, 0.0f, &s));
    EXPECT_EQ(s.feet[foot].in_stance, 1);
    EXPECT_NEAR(s.feet[foot].pose.x_m, start_pose[foot].x_m, 1e-3f) << foot;
    EXPECT_NEAR(s.feet[foot].pose.y_m, start_pose[foot].y_m, 1e-3f) << foot;
    EXPECT_EQ(s.footprints_landed, 0);
    EXPECT_EQ(s.swinging_footprint, -1);

    ASSERT_OK(holostep_agent_state_get(agent, info.duration_s + 1.0f, &s));
    EXPECT_EQ(s.finished, 1);
    EXPECT_EQ(s.time_s, info.duration_s);
    EXPECT_EQ(s.footprints_landed, static_cast<int32_t>(count));
    EXPECT_EQ(s.feet[foot].in_stance, 1);
    EXPECT_NEAR(s.feet[foot].pose.x_m, end_pose[foot].x_m, 1e-3f) << foot;
    EXPECT_NEAR(s.feet[foot].pose.y_m, end_pose[foot].y_m, 1e-3f) << foot;
    EXPECT_NEAR(std::remainder(s.feet[foot].pose.heading_rad - end_pose[foot].heading_rad, 2 * kPi),
                0.0, 0.01);
    EXPECT_NEAR(s.pelvis.x_m, info.final_pose.pelvis.x_m, 1e-4f);
  }
  // Mid-swing of each footprint: that foot is in the air and has left its stance; the other is
  // planted.
  int total_moves = 0;
  for (size_t i = 0; i < count; ++i) {
    const float t = 0.5f * (fp[i].lift_s + fp[i].land_s);
    ASSERT_OK(holostep_agent_state_get(agent, t, &s));
    EXPECT_EQ(s.swinging_footprint, static_cast<int32_t>(i));
    EXPECT_EQ(s.footprints_landed, static_cast<int32_t>(i));
    EXPECT_EQ(s.feet[fp[i].foot].in_stance, 0) << i;
    EXPECT_EQ(s.feet[1 - fp[i].foot].in_stance, 1) << i;
    EXPECT_FALSE(s.finished);
    total_moves = s.feet[0].moves_done + s.feet[1].moves_done;
    EXPECT_EQ(total_moves, static_cast<int>(i));
    // The state's ankle is the pose's ankle joint.
    holostep_character_info ci;
    ci.size = sizeof ci;
    ASSERT_OK(holostep_character_info_get(character, &ci));
    std::vector<float> models(static_cast<std::size_t>(joints) * HOLOSTEP_MATRIX_FLOATS);
    ASSERT_OK(
        holostep_agent_evaluate(agent, t, nullptr, models.data(), static_cast<size_t>(joints)));
    const int ankle = ci.legs[fp[i].foot][2];
    EXPECT_EQ(s.feet[fp[i].foot].ankle_m[0], models[static_cast<std::size_t>(ankle) * 16 + 12]);
    EXPECT_EQ(s.feet[fp[i].foot].ankle_m[1], models[static_cast<std::size_t>(ankle) * 16 + 13]);
  }
}

// The agent copies its plan and shares its character: both handles may go first.
TEST_F(AgentApi, ObjectsOutliveTheirHandles) {
  size_t live_before = 0;
  ASSERT_OK(holostep_live_handle_count(&live_before));
  holostep_character* c = nullptr;
  holostep_plan* p = nullptr;
  holostep_agent* a = nullptr;
  ASSERT_OK(holostep_character_load_mannequin(&c));
  const holostep_plan_request r = sample_request();
  ASSERT_OK(holostep_plan_create(model, &r, &p));
  ASSERT_OK(holostep_agent_create(c, p, nullptr, &a));
  const auto n = static_cast<std::size_t>(joints);
  std::vector<float> before(n * 16), after(n * 16);
  ASSERT_OK(holostep_agent_evaluate(a, 1.0f, nullptr, before.data(), n));
  ASSERT_OK(holostep_plan_destroy(p));
  ASSERT_OK(holostep_character_destroy(c));
  ASSERT_OK(holostep_agent_evaluate(a, 1.0f, nullptr, after.data(), n));
  EXPECT_EQ(before, after);
  size_t live = 0;
  ASSERT_OK(holostep_live_handle_count(&live));
  EXPECT_EQ(live, live_before + 1);
  ASSERT_OK(holostep_agent_destroy(a));
  ASSERT_OK(holostep_live_handle_count(&live));
  EXPECT_EQ(live, live_before);
}

// Settings reach the motion: a higher swing lifts the swinging ankle higher.
TEST_F(AgentApi, SettingsChangeTheMotion) {
  holostep_motion_settings s;
  ASSERT_OK(holostep_motion_settings_init(&s));
  EXPECT_EQ(s.swing_height_bh, rt::MotionSettings{}.swing_height_bh);
  s.swing_height_bh *= 3.0f;
  holostep_agent* high = nullptr;
  ASSERT_OK(holostep_agent_create(character, plan, &s, &high));
  holostep_footprint fp[HOLOSTEP_MAX_FOOTPRINTS];
  size_t count = 0;
  ASSERT_OK(holostep_plan_footprints(plan, fp, HOLOSTEP_MAX_FOOTPRINTS, &count));
  // The first move that lifts its foot (a pivot turns on the ground).
  size_t lifted = 0;
  while (lifted < count && fp[lifted].pivot != HOLOSTEP_PIVOT_NONE) ++lifted;
  ASSERT_LT(lifted, count);
  const float t = 0.5f * (fp[lifted].lift_s + fp[lifted].land_s);
  holostep_agent_state lo, hi;
  lo.size = hi.size = sizeof lo;
  ASSERT_OK(holostep_agent_state_get(agent, t, &lo));
  ASSERT_OK(holostep_agent_state_get(high, t, &hi));
  const int32_t foot = fp[lifted].foot;
  EXPECT_GT(hi.feet[foot].ankle_m[1], lo.feet[foot].ankle_m[1] + 0.02f);
  holostep_agent_destroy(high);
}

}  // namespace
}  // namespace holostep::test
