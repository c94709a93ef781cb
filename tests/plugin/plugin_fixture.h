// Shared set-up of the plugin tests: live objects of every kind made through the C ABI, handles
// that were destroyed, and values that are no handle at all; and the status assertion.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "holostep/holostep.h"

namespace holostep::test {

// The call returned `status` and holostep_last_error() mentions `needle`.
#define EXPECT_STATUS(call, status, needle)                                                 \
  do {                                                                                      \
    const int holostep_got_ = (call);                                                       \
    const std::string holostep_msg_ = holostep_last_error();                                \
    EXPECT_EQ(holostep_got_, (status))                                                      \
        << #call << " -> " << holostep_status_name(holostep_got_) << ": " << holostep_msg_; \
    EXPECT_NE(holostep_msg_.find(needle), std::string::npos)                                \
        << #call << ": message '" << holostep_msg_ << "' lacks '" << (needle) << "'";       \
  } while (0)

#define EXPECT_OK(call)                                                              \
  do {                                                                               \
    const int holostep_got_ = (call);                                                \
    EXPECT_EQ(holostep_got_, HOLOSTEP_OK) << #call << ": " << holostep_last_error(); \
    EXPECT_STREQ(holostep_last_error(), "") << #call;                                \
  } while (0)

#define ASSERT_OK(call)                                                              \
  do {                                                                               \
    const int holostep_got_ = (call);                                                \
    ASSERT_EQ(holostep_got_, HOLOSTEP_OK) << #call << ": " << holostep_last_error(); \
  } while (0)

// A request 0.3 m to the right and 0.2 m forward, turned 90 degrees left.
inline holostep_plan_request sample_request() {
  holostep_plan_request r;
  holostep_plan_request_init(&r);
  r.goal = {0.3f, 0.2f, 1.5707964f};
  return r;
}

class PluginObjects : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_OK(holostep_model_load_default(&model));
    ASSERT_OK(holostep_character_load_mannequin(&character));
    const holostep_plan_request r = sample_request();
    ASSERT_OK(holostep_plan_create(model, &r, &plan));
    ASSERT_OK(holostep_agent_create(character, plan, nullptr, &agent));
    ASSERT_OK(holostep_character_joint_count(character, &joints));

    ASSERT_OK(holostep_model_load_default(&dead_model));
    ASSERT_OK(holostep_character_load_mannequin(&dead_character));
    ASSERT_OK(holostep_plan_create(model, &r, &dead_plan));
    ASSERT_OK(holostep_agent_create(character, plan, nullptr, &dead_agent));
    ASSERT_OK(holostep_model_destroy(dead_model));
    ASSERT_OK(holostep_character_destroy(dead_character));
    ASSERT_OK(holostep_plan_destroy(dead_plan));
    ASSERT_OK(holostep_agent_destroy(dead_agent));
  }
  void TearDown() override {
    EXPECT_OK(holostep_agent_destroy(agent));
    EXPECT_OK(holostep_plan_destroy(plan));
    EXPECT_OK(holostep_character_destroy(character));
    EXPECT_OK(holostep_model_destroy(model));
  }

  holostep_model* model = nullptr;
  holostep_character* character = nullptr;
  holostep_plan* plan = nullptr;
  holostep_agent* agent = nullptr;
  int32_t joints = 0;

  holostep_model* dead_model = nullptr;
  holostep_character* dead_character = nullptr;
  holostep_plan* dead_plan = nullptr;
  holostep_agent* dead_agent = nullptr;

  // A pointer the library never issued (the address of a real object of the test).
  int not_a_handle_ = 0;
  template <class H>
  H* foreign() {
    return reinterpret_cast<H*>(&not_a_handle_);
  }
  // A live handle of another kind.
  holostep_model* plan_as_model() { return reinterpret_cast<holostep_model*>(plan); }
  holostep_character* model_as_character() { return reinterpret_cast<holostep_character*>(model); }
  holostep_plan* agent_as_plan() { return reinterpret_cast<holostep_plan*>(agent); }
  holostep_agent* character_as_agent() { return reinterpret_cast<holostep_agent*>(character); }
};

}  // namespace holostep::test
