// The plan's pelvis curve: at rest at the start and at the goal, continuous, never far from the
// feet, and turning the way the plan turns.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/model/model_loader.h"
#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

TEST(PlanPelvis, RestsAtBothEndsIsContinuousAndStaysOverTheFeet) {
  const auto model = load_default_model();
  ASSERT_TRUE(model.ok());
  for (int g = -180; g <= 180; g += 30) {
    for (int b = 0; b < 360; b += 60) {
      const float a = static_cast<float>(b) * 3.14159265f / 180.0f;
      PlanRequest r = test::request_from_offset_start(-0.5f * std::sin(a), 0.5f * std::cos(a),
                                                      static_cast<float>(g));
      Plan p;
      PlanFootstepsJob job;
      job.model = model.value().get();
      job.request = r;
      job.output = &p;
      ASSERT_TRUE(job.Run().ok());
      const PelvisSample s0 = evaluate_pelvis(p.pelvis, 0.0f);
      EXPECT_NEAR(s0.pose.position.x, r.start.pelvis.position.x, 1e-5f);
      EXPECT_NEAR(s0.pose.heading_rad, r.start.pelvis.heading_rad, 1e-5f);
      EXPECT_FLOAT_EQ(s0.velocity_mps.x, 0.0f);
      const PelvisSample end = evaluate_pelvis(p.pelvis, p.duration_s);
      EXPECT_FLOAT_EQ(end.velocity_mps.y, 0.0f);
      EXPECT_FLOAT_EQ(end.yaw_rate_radps, 0.0f);
      EXPECT_FLOAT_EQ(p.pelvis.keys[p.pelvis.key_count - 1].t_s, p.duration_s);
      PelvisSample prev = s0;
      for (float t = 0.01f; t <= p.duration_s; t += 0.01f) {
        const PelvisSample s = evaluate_pelvis(p.pelvis, t);
        ASSERT_TRUE(std::isfinite(s.pose.position.x) && std::isfinite(s.yaw_rate_radps));
        // Continuous: 10 ms move at most 3 cm and 0.1 rad (under 3 m/s, 10 rad/s).
        EXPECT_LT(std::hypot(s.pose.position.x - prev.pose.position.x,
                             s.pose.position.y - prev.pose.position.y),
                  0.03f)
            << t;
        EXPECT_LT(std::abs(s.pose.heading_rad - prev.pose.heading_rad), 0.1f) << t;
        prev = s;
      }
      // The total turn of the curve is the goal's turn (modulo the way round).
      const float turn = end.pose.heading_rad - s0.pose.heading_rad;
      EXPECT_NEAR(std::remainder(turn - static_cast<float>(g) * 3.14159265f / 180.0f, 6.2831853f),
                  0.0f, 2e-3f);
      EXPECT_LT(std::abs(turn), 3.14159265f * 200.0f / 180.0f) << "at most 200 degrees round";
      // At each landing the pelvis stands within half a body height of both feet.
      for (int j = 0; j < p.footprint_count; ++j) {
        const PelvisSample s = evaluate_pelvis(p.pelvis, p.footprints[j].land_s);
        EXPECT_LT(std::hypot(s.pose.position.x - p.footprints[j].pose.position.x,
                             s.pose.position.y - p.footprints[j].pose.position.y),
                  0.5f * r.body_height_m);
      }
    }
  }
}

}  // namespace
}  // namespace holostep::runtime
