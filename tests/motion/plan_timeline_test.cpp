#include "runtime/motion/plan_timeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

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

// Second differences of the sway and height offset over `h` seconds: the acceleration the
// motion adds to the plan's curve.
struct Added {
  float sway_mps2 = 0.0f;
  float height_mps2 = 0.0f;
};
Added added_acceleration(const Plan& p, const PlanTimeline& t, const MotionSettings& s, float h) {
  Added a;
  const auto at = [&](float time) {
    const PelvisMotion m = sample_pelvis(p, t, time, s, kBh);
    return glm::vec3(m.swayed.position - m.trajectory.position, m.height_offset_m);
  };
  for (float time = h; time + h <= t.duration_s; time += h) {
    const glm::vec3 d2 = (at(time + h) - 2.0f * at(time) + at(time - h)) / (h * h);
    a.sway_mps2 = std::max(a.sway_mps2, glm::length(glm::vec2(d2)));
    a.height_mps2 = std::max(a.height_mps2, std::abs(d2.z));
  }
  return a;
}

TEST(PlanTimeline, WeightShiftPeaksMidSwingTowardTheStanceFootAndMovesSmoothly) {
  for (const auto& g : test::fixture_goals()) {
    const Plan p = test::make_fixture_plan(g, kBh);
    PlanTimeline t;
    const MotionSettings s;
    ASSERT_EQ(build_timeline(p, s, kBh, &t), "");
    ASSERT_EQ(t.swing_count, p.footprint_count);
    EXPECT_NEAR(t.sway_begin_s, std::max(0.0f, p.footprints[0].lift_s - s.weight_shift_s), 1e-6f);
    for (int k = 0; k < t.swing_count; ++k) {
      const SwingSway& w = t.swings[static_cast<std::size_t>(k)];
      EXPECT_FLOAT_EQ(w.peak_s, 0.5f * (w.lift_s + w.land_s));
      EXPECT_LE(glm::length(w.sway_m), s.sway_max_bh * kBh + 1e-6f);
      // At the peak the pelvis is offset by exactly sway_m, at rest sideways.
      const Footprint& f = p.footprints[static_cast<std::size_t>(k)];
      const PelvisMotion m = sample_pelvis(p, t, w.peak_s, s, kBh);
      const glm::vec2 away = m.swayed.position - m.trajectory.position;
      EXPECT_LT(glm::length(away - w.sway_m), 1e-6f) << g.name << " step " << k;
      const PelvisMotion before = sample_pelvis(p, t, w.peak_s - 1e-3f, s, kBh);
      const PelvisMotion after = sample_pelvis(p, t, w.peak_s + 1e-3f, s, kBh);
      const glm::vec2 da = before.swayed.position - before.trajectory.position - away;
      const glm::vec2 db = after.swayed.position - after.trajectory.position - away;
      EXPECT_LT(glm::length(da) + glm::length(db), 2e-6f) << "at rest at the peak";
      // Toward the foot that stays: the other foot of the swinging footprint.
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
    // Bounded, gone at the end, and smooth: the added acceleration stays far below the 4.5 m/s2
    // of the whole pelvis (smoothstep between rest points a swing apart; the former hold with
    // ramps inside the double support added up to 10 m/s2 here).
    for (float time = 0.0f; time <= t.duration_s; time += 0.005f) {
      const PelvisMotion m = sample_pelvis(p, t, time, s, kBh);
      EXPECT_LE(glm::length(m.swayed.position - m.trajectory.position),
                s.sway_max_bh * kBh + 1e-5f);
    }
    const PelvisMotion end = sample_pelvis(p, t, t.duration_s, s, kBh);
    EXPECT_LT(glm::length(end.swayed.position - end.trajectory.position), 1e-6f) << g.name;
    EXPECT_NEAR(end.height_offset_m, 0.0f, 1e-6f);
    const Added a = added_acceleration(p, t, s, 1.0f / 240.0f);
    EXPECT_LT(a.sway_mps2, 1.5f) << g.name;
    EXPECT_LT(a.height_mps2, 2.0f) << g.name;
  }
}

TEST(PlanTimeline, BackToBackSwingsStaySmooth) {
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
  // Peaks a swing apart (0.55 s) instead of a swing and a double support: a faster shift, still
  // without a step in velocity (unfiltered 2.4 m/s2).
  const Added a = added_acceleration(p, t, s, 1.0f / 240.0f);
  EXPECT_LT(a.sway_mps2, 3.0f);
  EXPECT_LT(a.height_mps2, 2.0f);
}

}  // namespace
}  // namespace holostep::runtime
