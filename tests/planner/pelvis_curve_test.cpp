#include "runtime/planner/pelvis_curve.h"

#include <gtest/gtest.h>

#include <limits>

namespace holostep::runtime {
namespace {

PelvisCurve three_knots() {
  PelvisCurve c;
  c.key_count = 3;
  c.keys[0] = {0.0f, {{0.0f, 0.0f}, 0.0f}, {0.0f, 0.0f}, 0.0f};
  c.keys[1] = {1.0f, {{0.1f, 0.3f}, 0.8f}, {0.2f, 0.4f}, 1.0f};
  c.keys[2] = {2.5f, {{0.2f, 0.5f}, 2.0f}, {0.0f, 0.0f}, 0.0f};
  return c;
}

TEST(PelvisCurve, PassesThroughEveryKnotAndHoldsOutside) {
  const PelvisCurve c = three_knots();
  for (int i = 0; i < c.key_count; ++i) {
    const PelvisSample s = evaluate_pelvis(c, c.keys[i].t_s);
    EXPECT_NEAR(s.pose.position.x, c.keys[i].pose.position.x, 1e-6f) << i;
    EXPECT_NEAR(s.pose.position.y, c.keys[i].pose.position.y, 1e-6f) << i;
    EXPECT_NEAR(s.pose.heading_rad, c.keys[i].pose.heading_rad, 1e-6f) << i;
  }
  EXPECT_FLOAT_EQ(evaluate_pelvis(c, -1.0f).pose.position.y, 0.0f);
  EXPECT_FLOAT_EQ(evaluate_pelvis(c, 9.0f).pose.heading_rad, 2.0f);
  EXPECT_FLOAT_EQ(evaluate_pelvis(c, 9.0f).velocity_mps.x, 0.0f);
}

TEST(PelvisCurve, VelocityIsContinuousAtAKnotAndMatchesTheKnot) {
  const PelvisCurve c = three_knots();
  const float e = 1e-3f;
  const PelvisSample before = evaluate_pelvis(c, 1.0f - e);
  const PelvisSample after = evaluate_pelvis(c, 1.0f + e);
  EXPECT_NEAR(before.velocity_mps.y, 0.4f, 5e-3f);
  EXPECT_NEAR(after.velocity_mps.y, 0.4f, 5e-3f);
  EXPECT_NEAR(before.yaw_rate_radps, 1.0f, 1e-2f);
  EXPECT_NEAR(after.yaw_rate_radps, 1.0f, 1e-2f);
}

TEST(PelvisCurve, DerivativeMatchesFiniteDifference) {
  const PelvisCurve c = three_knots();
  for (float t = 0.05f; t < 2.45f; t += 0.1f) {
    const float h = 1e-3f;
    const float fd =
        (evaluate_pelvis(c, t + h).pose.position.x - evaluate_pelvis(c, t - h).pose.position.x) /
        (2.0f * h);
    EXPECT_NEAR(evaluate_pelvis(c, t).velocity_mps.x, fd, 2e-3f) << t;
  }
}

TEST(PelvisCurve, EmptyCurveAndNaNTimeGiveAFinitePose) {
  EXPECT_FLOAT_EQ(evaluate_pelvis(PelvisCurve{}, 1.0f).pose.position.x, 0.0f);
  const PelvisSample s = evaluate_pelvis(three_knots(), std::numeric_limits<float>::quiet_NaN());
  EXPECT_FLOAT_EQ(s.pose.position.x, 0.0f);
}

}  // namespace
}  // namespace holostep::runtime
