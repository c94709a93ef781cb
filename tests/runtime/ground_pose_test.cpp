#include "runtime/core/ground_pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace holostep::runtime {
namespace {

TEST(GroundPose, WrapAngleIsHalfOpenAtMinusPi) {
  EXPECT_FLOAT_EQ(wrap_angle(3.14159265f), 3.14159265f);
  EXPECT_NEAR(wrap_angle(-3.14159265f), 3.14159265f, 1e-5f);
  EXPECT_NEAR(wrap_angle(7.0f), 7.0f - 2.0f * 3.14159265f, 1e-5f);
  EXPECT_NEAR(wrap_angle(-0.5f), -0.5f, 1e-6f);
}

TEST(GroundPose, ComposeThenRelativeRoundTrips) {
  const GroundPose frame{{1.0f, 2.0f}, 0.7f};
  const GroundPose local{{-0.3f, 0.5f}, 2.9f};
  const GroundPose back = relative(frame, compose(frame, local));
  EXPECT_NEAR(back.position.x, local.position.x, 1e-5f);
  EXPECT_NEAR(back.position.y, local.position.y, 1e-5f);
  EXPECT_NEAR(back.heading_rad, local.heading_rad, 1e-5f);
}

TEST(GroundPose, QuarterTurnMapsForwardToLeft) {
  // Heading +90 deg (counter-clockwise): the frame's forward (+y) points to world -x.
  const GroundPose frame{{0.0f, 0.0f}, 1.5707963f};
  const GroundPose p = compose(frame, {{0.0f, 1.0f}, 0.0f});
  EXPECT_NEAR(p.position.x, -1.0f, 1e-6f);
  EXPECT_NEAR(p.position.y, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace holostep::runtime
