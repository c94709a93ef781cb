#include "runtime/motion/plan_timeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/motion/pelvis_motion.h"
#include "tests/support/plan_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr float kBh = 1.75f;

Plan fixture(const std::string& name) {
  for (const auto& g : test::fixture_goals()) {
    if (g.name == name) return test::make_fixture_plan(g, kBh);
  }
  ADD_FAILURE() << "no fixture " << name;
  return {};
}

TEST(PlanTimeline, StancesFollowTheFootprintsOfEachFoot) {
  const Plan p = fixture("turn_180");
  PlanTimeline t;
  ASSERT_EQ(build_timeline(p, MotionSettings{}, kBh, &t), "");
  EXPECT_EQ(t.feet[0].stance_count + t.feet[1].stance_count, 2 + p.footprint_count);
  for (int side = 0; side < 2; ++side) {
    const FootTimeline& f = t.feet[static_cast<std::size_t>(side)];
    EXPECT_TRUE(std::isinf(f.stances[0].begin_s));
    EXPECT_TRUE(std::isinf(f.stances[static_cast<std::size_t>(f.stance_count - 1)].end_s));
    for (int k = 1; k < f.stance_count; ++k) {
      EXPECT_GT(f.stances[static_cast<std::size_t>(k)].begin_s,
                f.stances[static_cast<std::size_t>(k - 1)].end_s);
    }
  }
  EXPECT_FLOAT_EQ(t.duration_s, p.duration_s);
}

TEST(PlanTimeline, RefusesPlansThatCannotBeWalked) {
  const auto error = [](const Plan& p) {
    PlanTimeline t;
    return build_timeline(p, MotionSettings{}, kBh, &t);
  };
  Plan p = fixture("side_right");
  ASSERT_EQ(error(p), "");
  Plan q = p;
  q.footprints[1].lift_s = q.footprints[0].lift_s + 0.1f;  // lifts while the first is in the air
  EXPECT_NE(error(q).find("both feet"), std::string::npos) << error(q);
  q = p;
  q.footprints[0].land_s = q.footprints[0].lift_s;
  EXPECT_NE(error(q).find("do not make a swing"), std::string::npos);
  q = p;
  q.footprints[2].pose.position.x = std::nanf("");
  EXPECT_NE(error(q).find("not finite"), std::string::npos);
  q = p;
  q.footprint_count = kMaxFootprints + 1;
  EXPECT_NE(error(q).find("footprints"), std::string::npos);
  q = p;
  q.pelvis.key_count = 0;
  EXPECT_NE(error(q).find("pelvis"), std::string::npos);
  q = p;
  q.pelvis.keys[1].t_s = q.pelvis.keys[0].t_s;
  EXPECT_NE(error(q).find("not later"), std::string::npos);
}

TEST(PlanTimeline, WeightShiftIsCompleteAtLiftTowardTheStanceFootAndNeverDoubles) {
  for (const auto& g : test::fixture_goals()) {
    const Plan p = test::make_fixture_plan(g, kBh);
    PlanTimeline t;
    const MotionSettings s;
    ASSERT_EQ(build_timeline(p, s, kBh, &t), "");
    for (int k = 0; k < t.window_count; ++k) {
      const SwayWindow& w = t.windows[static_cast<std::size_t>(k)];
      EXPECT_LE(w.rise_end_s, w.lift_s + 1e-6f) << g.name;  // shifted by foot-off
      EXPECT_GE(w.fall_begin_s, w.land_s - 1e-6f) << g.name;
      EXPECT_LE(glm::length(w.sway_m), s.sway_max_bh * kBh + 1e-6f);
      // Toward the foot that stays: the other foot of the swinging footprint.
      const Footprint& f = p.footprints[static_cast<std::size_t>(k)];
      const PelvisMotion m = sample_pelvis(p, t, 0.5f * (f.lift_s + f.land_s), s, kBh);
      const glm::vec2 away = m.swayed.position - m.trajectory.position;
      glm::vec2 stance = (f.foot == Foot::kLeft ? p.start.right : p.start.left).position;
      for (int i = 0; i < k; ++i) {
        if (p.footprints[static_cast<std::size_t>(i)].foot != f.foot) {
          stance = p.footprints[static_cast<std::size_t>(i)].pose.position;
        }
      }
      // Never away from it; strictly toward it where the curve itself stays between the feet
      // (turns in place; a curve travelling past the target already carries the weight).
      const float toward = glm::dot(away, stance - m.trajectory.position);
      EXPECT_GE(toward, 0.0f) << g.name << " step " << k;
      if (g.dx_bh == 0.0f && g.dy_bh == 0.0f) {
        EXPECT_GT(toward, 0.0f) << g.name << " step " << k;
      }
    }
    // The sway sums to at most one full shift at any time, and is gone at the end.
    float previous = 0.0f;
    for (float time = 0.0f; time <= t.duration_s; time += 0.005f) {
      const PelvisMotion m = sample_pelvis(p, t, time, s, kBh);
      const float len = glm::length(m.swayed.position - m.trajectory.position);
      EXPECT_LE(len, s.sway_max_bh * kBh + 1e-5f);
      EXPECT_LT(std::abs(len - previous), 0.0035f) << g.name << " at " << time;  // no jump
      previous = len;
    }
    const PelvisMotion end = sample_pelvis(p, t, t.duration_s, s, kBh);
    EXPECT_LT(glm::length(end.swayed.position - end.trajectory.position), 1e-6f) << g.name;
    EXPECT_NEAR(end.height_offset_m, 0.0f, 1e-6f);
  }
}

TEST(PlanTimeline, BackToBackSwingsCrossFadeInsteadOfJumping) {
  Plan p = fixture("side_right");
  // Remove the double support: each lift at the previous land.
  for (int i = 1; i < p.footprint_count; ++i) {
    const float shift = p.footprints[static_cast<std::size_t>(i)].lift_s -
                        p.footprints[static_cast<std::size_t>(i - 1)].land_s;
    for (int k = i; k < p.footprint_count; ++k) {
      p.footprints[static_cast<std::size_t>(k)].lift_s -= shift;
      p.footprints[static_cast<std::size_t>(k)].land_s -= shift;
    }
  }
  PlanTimeline t;
  const MotionSettings s;
  ASSERT_EQ(build_timeline(p, s, kBh, &t), "");
  glm::vec2 previous = sample_pelvis(p, t, 0.0f, s, kBh).swayed.position;
  for (float time = 0.001f; time <= t.duration_s; time += 0.001f) {
    const glm::vec2 now = sample_pelvis(p, t, time, s, kBh).swayed.position;
    EXPECT_LT(glm::length(now - previous), 0.002f) << time;
    previous = now;
  }
}

}  // namespace
}  // namespace holostep::runtime
