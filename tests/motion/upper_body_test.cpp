// The upper body while the legs step (docs/motion.md, "Upper body"): arms brought down from a T or
// an A pose, counter-swinging, clear of the thighs; trunk and head turning ahead of the pelvis;
// no joint turning faster than 1000 deg/s. Measured from the evaluated model transforms of a rig
// whose joint frames are deliberately scrambled (test_rig.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/motion/trunk_lead.h"
#include "runtime/planner/pelvis_curve.h"
#include "tests/motion/test_rig.h"
#include "tests/support/plan_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr float kRadToDeg = 57.2957795f;
// Joint indices of test_rig.h with arms.
constexpr int kPelvis = 0, kChest = 2, kHead = 3, kThighL = 4, kKneeL = 5, kThighR = 8, kKneeR = 9;
constexpr int kUpper[2] = {13, 18}, kLower[2] = {14, 19}, kHand[2] = {15, 20}, kTip[2] = {16, 21};

Character armed_rig(float arm_rest_deg) {
  Character c;
  EXPECT_EQ(build_character(test::make_test_rig(true, arm_rest_deg), &c), "");
  return c;
}

Plan fixture(const Character& c, const std::string& name) {
  for (const auto& g : test::fixture_goals()) {
    if (g.name == name) return test::make_fixture_plan(g, c.rest_height_m);
  }
  ADD_FAILURE() << name;
  return {};
}

std::vector<ModelTransform> models_at(const Character& c, const MotionAgent& a) {
  std::vector<JointTransform> l(static_cast<std::size_t>(c.joint_count()));
  std::vector<ModelTransform> m(l.size());
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &a;
  job.locals = l;
  job.models = m;
  EXPECT_TRUE(job.Run());
  return m;
}

glm::vec3 at(const std::vector<ModelTransform>& m, int j) {
  return m[static_cast<std::size_t>(j)].translation;
}

float from_hanging_deg(const std::vector<ModelTransform>& m, int side) {
  const glm::vec3 d = glm::normalize(at(m, kLower[side]) - at(m, kUpper[side]));
  return std::acos(std::clamp(-d.y, -1.0f, 1.0f)) * kRadToDeg;
}

// Distance between segments, sampled finely (independent of the motion's closed form).
float segment_distance(glm::vec3 a0, glm::vec3 a1, glm::vec3 b0, glm::vec3 b1) {
  float best = 1e9f;
  for (int i = 0; i <= 40; ++i) {
    for (int k = 0; k <= 40; ++k) {
      const glm::vec3 p = a0 + (a1 - a0) * (static_cast<float>(i) / 40.0f);
      const glm::vec3 q = b0 + (b1 - b0) * (static_cast<float>(k) / 40.0f);
      best = std::min(best, glm::length(p - q));
    }
  }
  return best;
}

// Yaw (plan convention, radians) of how a joint's rotation carries the rest facing +Z.
float yaw_of(const Character& c, const std::vector<ModelTransform>& m, int j) {
  const glm::quat turn = m[static_cast<std::size_t>(j)].rotation *
                         glm::conjugate(c.rest_models[static_cast<std::size_t>(j)].rotation);
  const glm::vec3 f = turn * glm::vec3(0.0f, 0.0f, 1.0f);
  return std::atan2(f.x, f.z);
}

TEST(UpperBody, ArmsHangFromATAndAnAPoseAndStayWithin25DegreesOfHanging) {
  const MotionSettings s;
  for (const float rest_deg : {90.0f, 45.0f}) {
    const Character c = armed_rig(rest_deg);
    ASSERT_TRUE(c.arms[0].posed && c.arms[1].posed);
    EXPECT_EQ(c.roles[kUpper[0]], JointRole::kUpperArm);
    EXPECT_EQ(c.roles[kLower[1]], JointRole::kLowerArm);
    float worst = 0.0f;
    for (const auto& g : test::fixture_goals()) {
      const Plan plan = test::make_fixture_plan(g, c.rest_height_m);
      MotionAgent a;
      ASSERT_EQ(start_plan(c, plan, s, &a), "");
      // Standing (t = 0, feet side by side): the hang itself, about 10 degrees from straight
      // down (8 forward, 6 out), the hand ahead of the shoulder and outside it, the elbow bent.
      const std::vector<ModelTransform> m0 = models_at(c, a);
      for (int side = 0; side < 2; ++side) {
        const float expected = std::acos(std::cos(s.arm_forward_deg / kRadToDeg) *
                                         std::cos(s.arm_abduction_deg / kRadToDeg)) *
                               kRadToDeg;
        EXPECT_NEAR(from_hanging_deg(m0, side), expected, 0.5f) << g.name;
        const glm::vec3 upper = at(m0, kLower[side]) - at(m0, kUpper[side]);
        const glm::vec3 lower = at(m0, kHand[side]) - at(m0, kLower[side]);
        const float elbow = std::acos(glm::dot(glm::normalize(upper), glm::normalize(lower)));
        EXPECT_NEAR(elbow * kRadToDeg, s.elbow_flexion_deg, 0.5f) << g.name;
        EXPECT_GT(lower.z, upper.z) << "the forearm bends forward";
        const float out = (at(m0, kHand[side]).x - at(m0, kUpper[side]).x) * (side == 0 ? 1 : -1);
        EXPECT_GT(out, 0.0f) << "the hand hangs outside the shoulder";
      }
      for (float t = 0.0f; t <= plan.duration_s; t += 0.02f) {
        a.time_s = t;
        const std::vector<ModelTransform> m = models_at(c, a);
        for (int side = 0; side < 2; ++side) worst = std::max(worst, from_hanging_deg(m, side));
      }
    }
    EXPECT_LT(worst, 25.0f) << rest_deg;
    EXPECT_GT(worst, 12.0f) << "the swing adds to the hang";
  }
}

TEST(UpperBody, TheArmSwingsAgainstTheSteppingLeg) {
  const Character c = armed_rig(90.0f);
  const Plan plan = fixture(c, "forward");
  MotionAgent a;
  ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &a), "");
  // While the first foot is ahead of the other (landed, before the other lifts), the opposite
  // arm's hand is ahead of the same-side hand, relative to the shoulders.
  const Footprint& first = plan.footprints[0];
  a.time_s = first.land_s + 0.05f;
  const std::vector<ModelTransform> m = models_at(c, a);
  const int lead = first.foot == Foot::kLeft ? 0 : 1;
  const auto hand_ahead = [&m](int side) {
    return at(m, kHand[side]).z - at(m, kUpper[side]).z;  // the plan walks along +Z
  };
  EXPECT_GT(hand_ahead(1 - lead) - hand_ahead(lead), 0.05f);
  // The pure function: sign, size and the smooth limit.
  MotionSettings s;
  const glm::vec3 left(0.1f, 0.09f, 0.3f);
  const glm::vec3 right(-0.1f, 0.09f, 0.0f);
  EXPECT_LT(arm_swing_rad(0, left, right, 0.0f, s, 1.75f), 0.0f) << "own foot ahead: back";
  EXPECT_GT(arm_swing_rad(1, left, right, 0.0f, s, 1.75f), 0.0f) << "other foot ahead: forward";
  EXPECT_NEAR(arm_swing_rad(1, left, right, 0.0f, s, 1.75f),
              -arm_swing_rad(0, left, right, 0.0f, s, 1.75f), 1e-6f);
  const glm::vec3 far(0.1f, 0.09f, 5.0f);
  EXPECT_LE(arm_swing_rad(1, far, right, 0.0f, s, 1.75f), s.arm_swing_max_deg / kRadToDeg);
  // Slope arm_swing_deg_per_bh at zero (no dead band, no corner).
  const glm::vec3 even(0.1f, 0.09f, 0.0f);
  const glm::vec3 nudge(0.1f, 0.09f, 0.001f);
  EXPECT_NEAR(arm_swing_rad(1, nudge, right, 0.0f, s, 1.75f) * kRadToDeg,
              s.arm_swing_deg_per_bh * 0.001f / 1.75f, 1e-4f);
  EXPECT_FLOAT_EQ(arm_swing_rad(1, even, right, 0.0f, s, 1.75f), 0.0f);
}

TEST(UpperBody, NoHandComesIntoTheThigh) {
  const Character c = armed_rig(90.0f);
  // A thigh as wide as a hand hanging at the side: the arm must turn out to clear it.
  MotionSettings s;
  s.thigh_radius_bh = 0.09f;
  s.arm_abduction_deg = 0.0f;
  const float clearance = (s.thigh_radius_bh + s.hand_radius_bh) * c.rest_height_m;
  float closest_default = 1e9f;
  float closest_wide = 1e9f;
  for (const std::string name : {"side_right", "side_left", "forward", "turn_180"}) {
    const Plan plan = fixture(c, name);
    MotionAgent wide;
    MotionAgent normal;
    ASSERT_EQ(start_plan(c, plan, s, &wide), "");
    ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &normal), "");
    for (float t = 0.0f; t <= plan.duration_s; t += 0.05f) {
      wide.time_s = normal.time_s = t;
      const std::vector<ModelTransform> mw = models_at(c, wide);
      const std::vector<ModelTransform> mn = models_at(c, normal);
      for (int side = 0; side < 2; ++side) {
        const int hip = side == 0 ? kThighL : kThighR;
        const int knee = side == 0 ? kKneeL : kKneeR;
        closest_wide = std::min(
            closest_wide,
            segment_distance(at(mw, kHand[side]), at(mw, kTip[side]), at(mw, hip), at(mw, knee)));
        closest_default = std::min(
            closest_default,
            segment_distance(at(mn, kHand[side]), at(mn, kTip[side]), at(mn, hip), at(mn, knee)));
      }
    }
  }
  const MotionSettings d;
  EXPECT_GT(closest_default, (d.thigh_radius_bh + d.hand_radius_bh) * c.rest_height_m);
  // The linearised push-out leaves a few millimetres at most.
  EXPECT_GT(closest_wide, clearance - 0.005f);
}

TEST(UpperBody, TrunkAndHeadTurnAheadOfThePelvisByTheirShares) {
  const Character c = armed_rig(90.0f);
  EXPECT_EQ(c.roles[1], JointRole::kTwist);
  EXPECT_EQ(c.roles[kHead], JointRole::kTwist);
  EXPECT_FLOAT_EQ(c.trunk_yaw_share[1] + c.trunk_yaw_share[kChest], 1.0f);
  EXPECT_FLOAT_EQ(c.head_yaw_share[kHead], 1.0f);  // no neck: the head takes it all
  const MotionSettings s;
  const Plan plan = fixture(c, "turn_180");
  MotionAgent a;
  ASSERT_EQ(start_plan(c, plan, s, &a), "");
  float most = 0.0f;
  for (float t = 0.0f; t <= plan.duration_s; t += 0.05f) {
    a.time_s = t;
    const std::vector<ModelTransform> m = models_at(c, a);
    const float pelvis = yaw_of(c, m, kPelvis);
    const float head = wrap_angle(yaw_of(c, m, kHead) - pelvis);
    const float chest = wrap_angle(yaw_of(c, m, kChest) - pelvis);
    const YawLead lead = sample_yaw_lead(plan, t, s);
    EXPECT_NEAR(head, lead.head_rad, 2e-3f) << t;
    EXPECT_NEAR(chest, lead.trunk_rad, 2e-3f) << t;
    EXPECT_GE(head * 1.0f, -1e-4f) << "a left turn: the head leads to the left";
    most = std::max(most, head);
  }
  EXPECT_GT(most * kRadToDeg, 20.0f);
  EXPECT_LT(most * kRadToDeg, s.max_head_yaw_lead_deg);
  // The pure function: nothing turned at the start (the plan starts at rest) or at the end;
  // once the advance is complete, the curve's heading that much later.
  EXPECT_FLOAT_EQ(sample_yaw_lead(plan, 0.0f, s).head_rad, 0.0f);
  EXPECT_NEAR(sample_yaw_lead(plan, plan.duration_s, s).head_rad, 0.0f, 1e-6f);
  MotionSettings unlimited = s;
  unlimited.max_head_yaw_lead_deg = 0.0f;
  const float t = 1.3f;
  EXPECT_NEAR(sample_yaw_lead(plan, t, unlimited).head_rad,
              evaluate_pelvis(plan.pelvis, t + s.head_yaw_lead_s).pose.heading_rad -
                  evaluate_pelvis(plan.pelvis, t).pose.heading_rad,
              1e-5f);
  MotionSettings tight = unlimited;
  tight.max_head_yaw_lead_deg = 20.0f;
  EXPECT_LT(sample_yaw_lead(plan, t, tight).head_rad, 20.0f / kRadToDeg);
}

TEST(UpperBody, NoJointTurnsFasterThan1000DegreesPerSecond) {
  const Character c = armed_rig(90.0f);
  const float dt = 1.0f / 240.0f;
  float fastest = 0.0f;
  for (const auto& g : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(g, c.rest_height_m);
    MotionAgent a;
    ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &a), "");
    std::vector<ModelTransform> prev = models_at(c, a);
    for (float t = dt; t <= plan.duration_s; t += dt) {
      a.time_s = t;
      const std::vector<ModelTransform> m = models_at(c, a);
      for (std::size_t j = 0; j < m.size(); ++j) {
        const float d = std::abs(glm::dot(m[j].rotation, prev[j].rotation));
        const float angle = 2.0f * std::acos(std::min(d, 1.0f));
        fastest = std::max(fastest, angle / dt * kRadToDeg);
      }
      prev = m;
    }
  }
  EXPECT_LT(fastest, 1000.0f);
  EXPECT_GT(fastest, 100.0f) << "something turns";
}

TEST(UpperBody, LeadSharesSplitTheSpineNeckAndHead) {
  BodyJoints b;
  b.spine = {1, 2, 3};
  b.neck = 4;
  b.head = 5;
  std::vector<float> trunk;
  std::vector<float> head;
  yaw_lead_shares(b, 7, &trunk, &head);
  EXPECT_FLOAT_EQ(trunk[1] + trunk[2] + trunk[3], 1.0f);
  EXPECT_FLOAT_EQ(head[4] + head[5], 1.0f);
  EXPECT_FLOAT_EQ(trunk[4] + trunk[5] + head[1] + trunk[0] + head[0] + trunk[6], 0.0f);
  b.spine.clear();
  yaw_lead_shares(b, 7, &trunk, &head);
  EXPECT_FLOAT_EQ(trunk[4] + trunk[5], 1.0f) << "no spine: the neck and head carry the trunk's";
}

}  // namespace
}  // namespace holostep::runtime
