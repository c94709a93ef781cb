// The batch call gives each agent the pose holostep_agent_evaluate gives it, on 1, 2, 3 or all
// hardware threads; calls from many threads at once, with a handle destroyed meanwhile, each
// return a status (never a crash); the last error is per thread.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "tests/plugin/plugin_fixture.h"

namespace holostep::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

class BatchApi : public PluginObjects {
 protected:
  void SetUp() override {
    PluginObjects::SetUp();
    for (int i = 0; i < 7; ++i) {
      holostep_plan_request r;
      holostep_plan_request_init(&r);
      r.goal = {0.05f * static_cast<float>(i - 3), 0.06f * static_cast<float>(i % 4),
                static_cast<float>((30.0 * i - 90.0) * kPi / 180.0)};
      r.starting_foot = i % 3;
      holostep_plan* p = nullptr;
      ASSERT_OK(holostep_plan_create(model, &r, &p));
      holostep_agent* a = nullptr;
      ASSERT_OK(holostep_agent_create(character, p, nullptr, &a));
      ASSERT_OK(holostep_plan_destroy(p));
      many.push_back(a);
      times.push_back(0.37f * static_cast<float>(i));
    }
  }
  void TearDown() override {
    for (holostep_agent* a : many) EXPECT_OK(holostep_agent_destroy(a));
    PluginObjects::TearDown();
  }
  std::vector<holostep_agent*> many;
  std::vector<float> times;
};

TEST_F(BatchApi, SameAsOneByOneOnAnyThreadCount) {
  const auto n = static_cast<std::size_t>(joints);
  const std::size_t count = many.size();
  std::vector<holostep_joint_transform> one_locals(count * n);
  std::vector<float> one_models(count * n * HOLOSTEP_MATRIX_FLOATS);
  for (std::size_t i = 0; i < count; ++i) {
    ASSERT_OK(holostep_agent_evaluate(many[i], times[i], &one_locals[i * n],
                                      &one_models[i * n * HOLOSTEP_MATRIX_FLOATS], n));
  }
  std::vector<const holostep_agent*> agents(many.begin(), many.end());
  for (const int32_t threads : {1, 2, 3, 0, 64}) {
    std::vector<holostep_joint_transform> locals(count * n);
    std::vector<float> models(count * n * HOLOSTEP_MATRIX_FLOATS);
    ASSERT_OK(holostep_agents_evaluate(agents.data(), count, times.data(), locals.data(),
                                       models.data(), count * n, threads));
    EXPECT_EQ(models, one_models) << threads << " threads";
    for (std::size_t k = 0; k < locals.size(); ++k) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(locals[k].rotation[c], one_locals[k].rotation[c]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(locals[k].translation[c], one_locals[k].translation[c]);
      }
    }
    // Models alone.
    std::vector<float> only(count * n * HOLOSTEP_MATRIX_FLOATS);
    ASSERT_OK(holostep_agents_evaluate(agents.data(), count, times.data(), nullptr, only.data(),
                                       count * n, threads));
    EXPECT_EQ(only, one_models);
  }
  // An empty batch is nothing to do.
  EXPECT_OK(
      holostep_agents_evaluate(agents.data(), 0, times.data(), nullptr, one_models.data(), 0, 2));
}

// Four threads evaluate one agent while the main thread destroys it: every call either finishes
// with the right pose or reports the destroyed handle.
TEST_F(BatchApi, ConcurrentCallsAndADestroyMeanwhile) {
  const auto n = static_cast<std::size_t>(joints);
  holostep_agent* victim = nullptr;
  ASSERT_OK(holostep_agent_create(character, plan, nullptr, &victim));
  std::vector<float> expected(n * HOLOSTEP_MATRIX_FLOATS);
  ASSERT_OK(holostep_agent_evaluate(victim, 0.8f, nullptr, expected.data(), n));

  std::atomic<int> ok{0}, refused{0}, wrong{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&] {
      std::vector<float> m(n * HOLOSTEP_MATRIX_FLOATS);
      while (!go.load()) std::this_thread::yield();
      for (int i = 0; i < 300; ++i) {
        const int s = holostep_agent_evaluate(victim, 0.8f, nullptr, m.data(), n);
        if (s == HOLOSTEP_OK) {
          ++ok;
          if (m != expected) ++wrong;
        } else if (s == HOLOSTEP_ERROR_INVALID_HANDLE &&
                   std::string(holostep_last_error()).find("destroyed") != std::string::npos) {
          ++refused;
        } else {
          ++wrong;
        }
      }
    });
  }
  go = true;
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_OK(holostep_agent_destroy(victim));
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(ok.load() + refused.load(), 1200);
  EXPECT_EQ(holostep_agent_destroy(victim), HOLOSTEP_ERROR_INVALID_HANDLE);
}

TEST(LastError, IsPerThread) {
  EXPECT_EQ(holostep_model_destroy(nullptr), HOLOSTEP_ERROR_NULL_POINTER);
  std::string other;
  std::thread([&] {
    other = holostep_last_error();  // nothing failed on this thread
    uint32_t a, b, c, d;
    EXPECT_EQ(holostep_version(&a, &b, &c, &d), HOLOSTEP_OK);
  }).join();
  EXPECT_EQ(other, "");
  EXPECT_EQ(std::string(holostep_last_error()), "holostep_model_destroy: model: NULL");
}

}  // namespace
}  // namespace holostep::test
