#include "runtime/motion/two_bone_ik.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

struct Solved {
  glm::vec3 knee{0.0f}, ankle{0.0f}, hinge{0.0f};
  float reach = 0.0f;
  bool reached = false;
  bool ok = false;
};

Solved solve(glm::vec3 hip, glm::vec3 target, glm::vec3 pole, float a = 0.42f, float b = 0.41f) {
  Solved s;
  TwoBoneIkJob job;
  job.hip = hip;
  job.target = target;
  job.pole = pole;
  job.thigh_length_m = a;
  job.shin_length_m = b;
  job.knee = &s.knee;
  job.ankle = &s.ankle;
  job.hinge = &s.hinge;
  job.reach_fraction = &s.reach;
  job.reached = &s.reached;
  s.ok = job.Run();
  return s;
}

TEST(TwoBoneIk, ReachesATargetWithinReachExactlyWithBoneLengthsKept) {
  const glm::vec3 hip(0.1f, 0.9f, 0.0f);
  for (const glm::vec3 target :
       {glm::vec3(0.1f, 0.1f, 0.05f), glm::vec3(0.3f, 0.2f, -0.2f), glm::vec3(-0.1f, 0.4f, 0.3f)}) {
    const Solved s = solve(hip, target, {0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(s.ok);
    EXPECT_TRUE(s.reached);
    EXPECT_LT(glm::length(s.ankle - target), 1e-6f);
    EXPECT_NEAR(glm::length(s.knee - hip), 0.42f, 1e-5f);
    EXPECT_NEAR(glm::length(target - s.knee), 0.41f, 1e-5f);
  }
}

TEST(TwoBoneIk, KneeBendsTowardThePoleInThePlaneOfHipTargetAndPole) {
  const glm::vec3 hip(0.0f, 0.9f, 0.0f);
  const glm::vec3 target(0.0f, 0.15f, 0.0f);
  for (const glm::vec3 pole :
       {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(-0.6f, 0, -0.8f)}) {
    const Solved s = solve(hip, target, pole);
    const glm::vec3 off = s.knee - hip;
    // In the plane: no component along the hinge; on the pole's side.
    EXPECT_NEAR(glm::dot(off, s.hinge), 0.0f, 1e-5f);
    EXPECT_GT(glm::dot(off, pole), 0.05f);
  }
}

TEST(TwoBoneIk, SoftReachNeverPassesTheMaximumAndIsContinuous) {
  const glm::vec3 hip(0.0f, 1.0f, 0.0f);
  float previous = 0.80f / 0.83f;
  for (float d = 0.80f; d < 1.2f; d += 0.001f) {
    const Solved s = solve(hip, hip + glm::vec3(0.0f, -d, 0.0f), {0, 0, 1});
    ASSERT_TRUE(s.ok);
    EXPECT_LE(s.reach, 0.995f);
    EXPECT_GE(s.reach, previous - 1e-6f);            // monotonic
    EXPECT_LT(s.reach - previous, 0.0013f + 1e-4f);  // no jump (step 0.001 / 0.83)
    EXPECT_EQ(s.reached, d <= 0.992f * 0.83f + 1e-6f) << d;
    EXPECT_NEAR(glm::length(s.knee - hip), 0.42f, 1e-5f);
    previous = s.reach;
  }
}

TEST(TwoBoneIk, TooCloseATargetFoldsTheLegWithoutNaN) {
  const glm::vec3 hip(0.0f, 1.0f, 0.0f);
  const Solved s = solve(hip, hip, {0, 0, 1});
  ASSERT_TRUE(s.ok);
  EXPECT_FALSE(s.reached);
  EXPECT_TRUE(std::isfinite(s.knee.x) && std::isfinite(s.ankle.y));
  EXPECT_NEAR(glm::length(s.knee - hip), 0.42f, 1e-4f);
}

TEST(TwoBoneIk, PoleAlongTheLegUsesTheFallbackHinge) {
  TwoBoneIkJob job;
  glm::vec3 knee(0.0f), ankle(0.0f), hinge(0.0f);
  job.hip = {0.0f, 1.0f, 0.0f};
  job.target = {0.0f, 0.2f, 0.0f};
  job.pole = {0.0f, -1.0f, 0.0f};
  job.fallback_hinge = {1.0f, 0.0f, 0.0f};
  job.thigh_length_m = 0.42f;
  job.shin_length_m = 0.41f;
  job.knee = &knee;
  job.ankle = &ankle;
  job.hinge = &hinge;
  ASSERT_TRUE(job.Run());
  EXPECT_FLOAT_EQ(hinge.x, 1.0f);
  EXPECT_NEAR(glm::length(ankle - job.target), 0.0f, 1e-6f);
}

TEST(TwoBoneIk, ValidateRefusesMissingOutputsAndBadLengths) {
  glm::vec3 k, a;
  TwoBoneIkJob job;
  job.thigh_length_m = 0.4f;
  job.shin_length_m = 0.4f;
  EXPECT_FALSE(job.Validate());  // no outputs
  job.knee = &k;
  job.ankle = &a;
  EXPECT_TRUE(job.Validate());
  job.shin_length_m = 0.0f;
  EXPECT_FALSE(job.Validate());
  job.shin_length_m = 0.4f;
  job.soften_start_fraction = 0.999f;  // not below the maximum
  EXPECT_FALSE(job.Validate());
  job.soften_start_fraction = 0.99f;
  job.target.x = std::nanf("");
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
}

}  // namespace
}  // namespace holostep::runtime
