// Re-targeting and chaining through the C ABI: the new agent poses as the old one up to the
// switch and as the runtime's RetargetPlanJob plan after it, ends at the new goal, a queued goal
// follows the last touch-down, and bad input is refused naming the argument.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/plugin/plugin_fixture.h"

namespace holostep::test {
namespace {

class RetargetApi : public PluginObjects {
 protected:
  std::vector<float> pose(holostep_agent* a, float t) {
    std::vector<float> m(static_cast<std::size_t>(joints) * HOLOSTEP_MATRIX_FLOATS);
    EXPECT_OK(holostep_agent_evaluate(a, t, nullptr, m.data(), static_cast<std::size_t>(joints)));
    return m;
  }
  // Largest joint position difference of two poses (metres).
  static float apart(const std::vector<float>& a, const std::vector<float>& b) {
    float worst = 0.0f;
    for (std::size_t j = 0; j + HOLOSTEP_MATRIX_FLOATS <= a.size(); j += HOLOSTEP_MATRIX_FLOATS) {
      const float dx = a[j + 12] - b[j + 12], dy = a[j + 13] - b[j + 13],
                  dz = a[j + 14] - b[j + 14];
      worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return worst;
  }
};

TEST_F(RetargetApi, TheNewAgentPosesAsTheOldUpToTheSwitchAndEndsAtTheNewGoal) {
  float duration = 0.0f;
  ASSERT_OK(holostep_agent_duration(agent, &duration));
  const holostep_ground_pose goal{-0.3f, 0.4f, -0.8f};
  const float now = 0.45f * duration;
  holostep_agent* next = nullptr;
  ASSERT_OK(holostep_agent_retarget(agent, model, nullptr, goal, now, &next));
  holostep_agent_state s{};
  s.size = sizeof(s);
  ASSERT_OK(holostep_agent_state_get(agent, now, &s));
  for (float t = 0.0f; t <= now; t += 0.05f) {
    EXPECT_LT(apart(pose(agent, t), pose(next, t)), 5e-3f) << t;
  }
  // At the swap itself the new agent has taken over the old one's motion (hand_over): no joint
  // moves (without it, up to 14 mm: motion_tests RetargetSwap.*).
  EXPECT_LT(apart(pose(agent, now), pose(next, now)), 1e-4f);
  float chained = 0.0f;
  ASSERT_OK(holostep_agent_duration(next, &chained));
  holostep_plan* executed = nullptr;
  ASSERT_OK(holostep_agent_plan(next, &executed));
  holostep_ground_pose end{};
  ASSERT_OK(holostep_plan_pelvis_at(executed, chained, &end));
  EXPECT_NEAR(end.x_m, goal.x_m, 1e-5f);
  EXPECT_NEAR(end.y_m, goal.y_m, 1e-5f);
  EXPECT_NEAR(std::remainder(end.heading_rad - goal.heading_rad, 6.2831853f), 0.0f, 1e-5f);
  // Its JSON says what it was: two segments, the second starting in motion.
  std::vector<char> json(static_cast<std::size_t>(64) * 1024);
  std::size_t written = 0;
  ASSERT_OK(holostep_plan_to_json(executed, json.data(), json.size(), &written));
  const std::string text(json.data(), written);
  EXPECT_NE(text.find("\"segments\""), std::string::npos);
  EXPECT_NE(text.find("\"start_state\":\"moving\""), std::string::npos) << text;
  EXPECT_OK(holostep_plan_destroy(executed));

  // A queued goal after that: the next part lifts right after the last touch-down.
  holostep_agent* queued = nullptr;
  ASSERT_OK(holostep_agent_queue_goal(next, model, nullptr, {0.2f, 0.6f, 0.0f}, &queued));
  std::vector<holostep_footprint> a(HOLOSTEP_MAX_FOOTPRINTS), b(HOLOSTEP_MAX_FOOTPRINTS);
  std::size_t na = 0, nb = 0;
  ASSERT_OK(holostep_agent_footprints(next, a.data(), a.size(), &na));
  ASSERT_OK(holostep_agent_footprints(queued, b.data(), b.size(), &nb));
  ASSERT_GT(nb, na);
  EXPECT_LT(b[na].lift_s - a[na - 1].land_s, 0.5f);
  EXPECT_OK(holostep_agent_destroy(queued));
  EXPECT_OK(holostep_agent_destroy(next));
}

TEST_F(RetargetApi, BadInputIsRefusedNamingTheArgument) {
  holostep_agent* out = nullptr;
  const holostep_ground_pose goal{0.0f, 0.3f, 0.0f};
  EXPECT_STATUS(holostep_agent_retarget(agent, model, nullptr, goal, std::nanf(""), &out),
                HOLOSTEP_ERROR_NON_FINITE, "now_s");
  EXPECT_STATUS(
      holostep_agent_retarget(agent, model, nullptr, {std::nanf(""), 0.0f, 0.0f}, 1.0f, &out),
      HOLOSTEP_ERROR_NON_FINITE, "goal");
  EXPECT_STATUS(holostep_agent_retarget(dead_agent, model, nullptr, goal, 1.0f, &out),
                HOLOSTEP_ERROR_INVALID_HANDLE, "agent");
  EXPECT_STATUS(holostep_agent_queue_goal(agent, model, nullptr, goal, nullptr),
                HOLOSTEP_ERROR_NULL_POINTER, "out");
  EXPECT_STATUS(holostep_agent_retarget(agent, model, nullptr, {0.0f, 40.0f, 0.0f}, 1.0f, &out),
                HOLOSTEP_PLAN_GOAL_TOO_FAR, "goal");
  holostep_plan_request bad = sample_request();
  bad.step_count = 99;
  EXPECT_STATUS(holostep_agent_retarget(agent, model, &bad, goal, 1.0f, &out),
                HOLOSTEP_ERROR_INVALID_ARGUMENT, "request->step_count");
  EXPECT_EQ(out, nullptr);
}

}  // namespace
}  // namespace holostep::test
