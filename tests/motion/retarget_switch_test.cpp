// Re-targeting a character mid-motion (runtime/planner/retarget_plan.h): the chained plan is the
// executed one up to the switch, and an agent moved onto it at the moment of the new goal keeps
// every joint where it was (what a live engine does: the files of check_retarget.py show the
// whole chained animation, this shows the switch itself).
#include "runtime/planner/retarget_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/motion/motion_layer.h"
#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_service.h"
#include "tests/motion/test_rig.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime {
namespace {

constexpr float kDeg = 3.14159265f / 180.0f;

PlanRequestSpec request_to(float dx, float dy, float turn_deg) {
  PlanRequestSpec spec;
  spec.request.body_height_m = 1.75f;
  spec.request.goal = {{dx, dy}, turn_deg * kDeg};
  return spec;
}

struct Poser {
  Character character;
  std::vector<JointTransform> locals;
  std::vector<ModelTransform> models;
  Poser() {
    EXPECT_EQ(build_character(test::make_test_rig(true, 90.0f), &character), "");
    locals.resize(static_cast<std::size_t>(character.joint_count()));
    models.resize(locals.size());
  }
  std::vector<ModelTransform> at(const Plan& plan, float t) {
    MotionAgent agent;
    EXPECT_EQ(start_plan(character, plan, MotionSettings{}, &agent), "");
    agent.time_s = t;
    EvaluatePoseJob job;
    job.character = &character;
    job.agent = &agent;
    job.locals = locals;
    job.models = models;
    EXPECT_TRUE(job.Run());
    return models;
  }
};

class Retarget : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = load_default_model();
    ASSERT_TRUE(m.ok());
    model_ = std::move(m.value());
    std::string error;
    ASSERT_TRUE(plan_from_spec(request_to(0.3f, 0.6f, 90.0f), model_.get(), {}, first_, error).ok())
        << error;
    ASSERT_GE(first_.footprint_count, 2);
  }
  PlanResult retarget(float now, bool queued, const GroundPose& goal, Plan& out,
                      std::string& error) {
    RetargetPlanJob job;
    job.executed = &first_;
    job.now_s = now;
    job.queued = queued;
    job.goal = goal;
    job.request = request_to(0.0f, 0.0f, 0.0f);
    job.model = model_.get();
    job.output = &out;
    return job.Run(error);
  }
  ModelPtr model_;
  Plan first_;
};

TEST_F(Retarget, TheChainedPlanIsTheExecutedOneUpToTheSwitchAndEndsAtTheNewGoal) {
  const GroundPose goal{{-0.4f, 0.5f}, -45.0f * kDeg};
  for (float now = 0.05f; now < first_.duration_s + 0.5f; now += 0.17f) {
    Plan chained;
    std::string error;
    ASSERT_TRUE(retarget(now, false, goal, chained, error).ok()) << now << ": " << error;
    ASSERT_EQ(chained.segment_count, 2);
    const PlanSegment& seg = chained.segments[1];
    EXPECT_GE(seg.start_s, retarget_switch_time(first_, now)) << now;
    // Every move begun by the switch is kept as it was planned.
    for (int j = 0; j < seg.first_footprint; ++j) {
      EXPECT_EQ(chained.footprints[j].pose.position, first_.footprints[j].pose.position);
      EXPECT_EQ(chained.footprints[j].land_s, first_.footprints[j].land_s);
    }
    EXPECT_TRUE(seg.first_footprint == chained.footprint_count ||
                chained.footprints[seg.first_footprint].lift_s > seg.start_s);
    // The pelvis curve is the executed one up to the switch (the same cubics, cut there).
    for (float t = 0.0f; t <= seg.start_s; t += 0.01f) {
      const PelvisSample a = evaluate_pelvis(first_.pelvis, t);
      const PelvisSample b = evaluate_pelvis(chained.pelvis, t);
      EXPECT_LT(glm::length(a.pose.position - b.pose.position), 1e-5f) << now << " " << t;
      EXPECT_LT(glm::length(a.velocity_mps - b.velocity_mps), 1e-4f) << now << " " << t;
    }
    const PelvisSample end = evaluate_pelvis(chained.pelvis, chained.duration_s);
    EXPECT_LT(glm::length(end.pose.position - goal.position), 1e-5f);
    EXPECT_LT(std::abs(wrap_angle(end.pose.heading_rad - goal.heading_rad)), 1e-5f);
    EXPECT_EQ(seg.at_rest, seg.start_s >= first_.duration_s);
  }
}

// The plan's curves are continuous at the switch (above), but the motion adds a weight shift
// that runs from one swing's peak toward the next swing's stance foot (plan_timeline.h): a goal
// arriving after the peak of the swing in the air, or in the double support after it, changes
// where that shift is heading, and an agent moved onto the chained plan at that moment jumps by
// the difference. A goal arriving before the peak (both shifts then lead to the same stance)
// moves nothing visible. Measured here on the test rig, both bounded (docs/planner.md).
TEST_F(Retarget, AnAgentSwitchedBeforeTheSwingPeakKeepsItsJointsAndAfterItJumpsLittle) {
  Poser poser;
  const GroundPose goal{{-0.4f, 0.5f}, -45.0f * kDeg};
  float worst_before_peak_m = 0.0f;
  float worst_m = 0.0f;
  float worst_lead_in_m = 0.0f;
  int before_peak = 0;
  for (float now = 0.05f; now < first_.duration_s; now += 0.11f) {
    Plan chained;
    std::string error;
    ASSERT_TRUE(retarget(now, false, goal, chained, error).ok()) << error;
    const std::vector<ModelTransform> before = poser.at(first_, now);
    const std::vector<ModelTransform> after = poser.at(chained, now);
    float here = 0.0f;
    for (std::size_t j = 0; j < before.size(); ++j) {
      here = std::max(here, glm::length(before[j].translation - after[j].translation));
    }
    worst_m = std::max(worst_m, here);
    bool in_first_half = false;
    for (int k = 0; k < first_.footprint_count; ++k) {
      const Footprint& f = first_.footprints[k];
      in_first_half |= f.lift_s < now && now < 0.5f * (f.lift_s + f.land_s);
    }
    if (now < first_.footprints[0].lift_s) worst_lead_in_m = std::max(worst_lead_in_m, here);
    if (in_first_half) {
      worst_before_peak_m = std::max(worst_before_peak_m, here);
      ++before_peak;
    }
  }
  ASSERT_GE(before_peak, 3);
  EXPECT_LT(worst_before_peak_m, 1.5e-3f) << worst_before_peak_m * 1e3f << " mm";
  EXPECT_LT(worst_m, 20e-3f) << worst_m * 1e3f << " mm";
  RecordProperty("worst_jump_before_peak_mm", std::to_string(worst_before_peak_m * 1e3f));
  RecordProperty("worst_jump_mm", std::to_string(worst_m * 1e3f));
  std::printf(
      "switch jump: before the swing peak <= %.2f mm (%d goals), in the lead-in <= %.2f mm, any "
      "time <= %.2f mm\n",
      worst_before_peak_m * 1e3f, before_peak, worst_lead_in_m * 1e3f, worst_m * 1e3f);
}

// What an engine does at a re-target: at `now` it moves the character from the old agent onto the
// new one (hand_over, motion_layer.h). Over 23 goal times spread over the whole plan (lead-in,
// each swing before and after its peak, double supports, after the rest), the largest joint jump
// at the swap, and the largest change of joint velocity across it (finite differences at 60 Hz:
// the old agent's last frame step against the new one's first) next to the largest such change
// between any two frames of the unswitched plan. Without the handover the same swaps jump by
// millimetres (the test's sensitivity).
struct SwapFigures {
  float jump_m = 0.0f;        // with the handover
  float plain_jump_m = 0.0f;  // the new agent started bare (no handover)
  float velocity_step_mps = 0.0f;
  float own_velocity_step_mps = 0.0f;  // the plan's own frame-to-frame bound
  // The two agents' velocities at the swap: how far they are apart 1/960 s after it, over that
  // time (the plans part quadratically after it when the velocities agree).
  float velocity_gap_mps = 0.0f;
};

void pose_into(const Character& c, const MotionAgent& agent, float t,
               std::vector<ModelTransform>* out) {
  MotionAgent at = agent;
  at.time_s = t;
  std::vector<JointTransform> locals(out->size());
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &at;
  job.locals = locals;
  job.models = *out;
  ASSERT_TRUE(job.Run());
}

float largest_gap(const std::vector<ModelTransform>& a, const std::vector<ModelTransform>& b) {
  float m = 0.0f;
  for (std::size_t j = 0; j < a.size(); ++j) {
    m = std::max(m, glm::length(a[j].translation - b[j].translation));
  }
  return m;
}

// Largest |v_after - v_before| over joints, each v a 60 Hz finite difference (m/s).
float largest_velocity_step(const std::vector<ModelTransform>& p0,
                            const std::vector<ModelTransform>& p1,
                            const std::vector<ModelTransform>& q1,
                            const std::vector<ModelTransform>& q2, float dt) {
  float m = 0.0f;
  for (std::size_t j = 0; j < p0.size(); ++j) {
    const glm::vec3 before = (p1[j].translation - p0[j].translation) / dt;
    const glm::vec3 after = (q2[j].translation - q1[j].translation) / dt;
    m = std::max(m, glm::length(after - before));
  }
  return m;
}

class RetargetSwap : public Retarget {
 protected:
  SwapFigures measure(const Character& c) {
    constexpr float kFrameS = 1.0f / 60.0f;
    constexpr int kGoalTimes = 23;
    const std::size_t n = static_cast<std::size_t>(c.joint_count());
    std::vector<ModelTransform> p0(n), p1(n), p2(n), q1(n), q2(n), bare(n);
    constexpr float kShortS = kFrameS / 16.0f;
    MotionAgent old_agent;
    EXPECT_EQ(start_plan(c, first_, MotionSettings{}, &old_agent), "");
    SwapFigures f;
    for (float t = kFrameS; t + kFrameS <= first_.duration_s; t += kFrameS) {
      pose_into(c, old_agent, t - kFrameS, &p0);
      pose_into(c, old_agent, t, &p1);
      pose_into(c, old_agent, t + kFrameS, &q2);
      f.own_velocity_step_mps =
          std::max(f.own_velocity_step_mps, largest_velocity_step(p0, p1, p1, q2, kFrameS));
    }
    const GroundPose goal{{-0.4f, 0.5f}, -45.0f * kDeg};
    const float span = first_.duration_s + 0.3f;
    for (int i = 0; i < kGoalTimes; ++i) {
      const float now = 0.05f + span * static_cast<float>(i) / static_cast<float>(kGoalTimes);
      Plan chained;
      std::string error;
      EXPECT_TRUE(retarget(now, false, goal, chained, error).ok()) << now << ": " << error;
      MotionAgent fresh;
      EXPECT_EQ(start_plan(c, chained, MotionSettings{}, &fresh), "");
      MotionAgent taken = fresh;
      EXPECT_EQ(hand_over(c, old_agent, now, &taken), "");
      EXPECT_FLOAT_EQ(taken.time_s, now);
      pose_into(c, old_agent, now - kFrameS, &p0);
      pose_into(c, old_agent, now, &p1);
      pose_into(c, old_agent, now + kShortS, &p2);
      pose_into(c, taken, now + kShortS, &q2);
      f.velocity_gap_mps = std::max(f.velocity_gap_mps, largest_gap(p2, q2) / kShortS);
      pose_into(c, taken, now, &q1);
      pose_into(c, taken, now + kFrameS, &q2);
      pose_into(c, fresh, now, &bare);
      const float jump = largest_gap(p1, q1);
      const float step = largest_velocity_step(p0, p1, q1, q2, kFrameS);
      EXPECT_LE(jump, 1e-4f) << "goal at " << now << " s: " << jump * 1e3f << " mm";
      f.jump_m = std::max(f.jump_m, jump);
      f.plain_jump_m = std::max(f.plain_jump_m, largest_gap(p1, bare));
      f.velocity_step_mps = std::max(f.velocity_step_mps, step);
      // After the blend the new agent is the new plan's own motion.
      const float settled = now + MotionSettings{}.handover_blend_s;
      if (settled < chained.duration_s) {
        pose_into(c, taken, settled, &q1);
        pose_into(c, fresh, settled, &bare);
        EXPECT_LT(largest_gap(q1, bare), 1e-5f) << now;
      }
    }
    EXPECT_LE(f.jump_m, 1e-4f);
    EXPECT_LE(f.velocity_step_mps, f.own_velocity_step_mps);
    EXPECT_LE(f.velocity_gap_mps, 0.01f);
    EXPECT_GT(f.plain_jump_m, 1e-3f) << "without the handover the swaps should jump (sensitivity)";
    return f;
  }
  void report(const char* rig, const SwapFigures& f) {
    RecordProperty(std::string(rig) + "_jump_mm", std::to_string(f.jump_m * 1e3f));
    std::printf(
        "%s: swap jump <= %.4f mm (without the handover %.2f mm); velocity change across the swap "
        "<= %.4f m/s, the plan's own frame-to-frame <= %.4f m/s; velocities apart at the swap "
        "<= %.4f m/s\n",
        rig, f.jump_m * 1e3f, f.plain_jump_m * 1e3f, f.velocity_step_mps, f.own_velocity_step_mps,
        f.velocity_gap_mps);
  }
};

TEST_F(RetargetSwap, TheMannequinTakesOverWithoutAJointJumpOrAVelocityStep) {
  gltf::LoadResult r = gltf::load_character_model(gltf::make_mannequin(), "mannequin", {});
  ASSERT_TRUE(r.file != nullptr) << r.error;
  report("mannequin", measure(r.file->character));
}

TEST_F(RetargetSwap, RiggedFigureTakesOverWithoutAJointJumpOrAVelocityStep) {
  HOLOSTEP_SHARED_FILE(path, "gltf-rigged-figure/RiggedFigure.glb");
  gltf::LoadResult r = gltf::load_character_file(path, {});
  ASSERT_TRUE(r.file != nullptr) << r.error;
  report("RiggedFigure", measure(r.file->character));
}

TEST_F(Retarget, AQueuedGoalLiftsRightAfterTheLastTouchDown) {
  const GroundPose goal{{0.0f, 0.9f}, 0.0f};
  Plan chained;
  std::string error;
  ASSERT_TRUE(retarget(0.0f, true, goal, chained, error).ok()) << error;
  const int k = chained.segments[1].first_footprint;
  ASSERT_EQ(k, first_.footprint_count);
  ASSERT_GT(chained.footprint_count, k);
  EXPECT_FLOAT_EQ(chained.segments[1].start_s, first_.footprints[k - 1].land_s);
  EXPECT_NEAR(chained.footprints[k].lift_s - first_.footprints[k - 1].land_s,
              PlannerSettings{}.prior_double_support_s, 1e-5f);
  // The foot that just landed is not the one that steps next.
  EXPECT_NE(chained.footprints[k].foot, chained.footprints[k - 1].foot);
}

TEST_F(Retarget, BadJobsAreRefusedAndLeaveTheOutputAlone) {
  Plan out;
  out.duration_s = 123.0f;
  std::string error;
  EXPECT_EQ(retarget(std::nanf(""), false, {}, out, error).status, PlanStatus::kNonFiniteInput);
  EXPECT_NE(error.find("now_s"), std::string::npos) << error;
  // A goal beyond stepping range: the planner's own refusal, naming the goal.
  EXPECT_EQ(retarget(1.0f, false, {{0.0f, 50.0f}, 0.0f}, out, error).status,
            PlanStatus::kGoalTooFar);
  EXPECT_EQ(out.duration_s, 123.0f);
  RetargetPlanJob job;
  EXPECT_NE(job.Validate(), "");
  // A chain longer than a plan holds: refused, naming the goal queue.
  Plan a = first_;
  Plan b;
  PlanResult r;
  for (int i = 0; i < 12; ++i) {
    RetargetPlanJob q;
    q.executed = &a;
    q.queued = true;
    q.goal = {{0.0f, (i % 2 ? 0.0f : 0.5f)}, 0.0f};
    q.request = request_to(0.0f, 0.0f, 0.0f);
    q.model = model_.get();
    q.output = &b;
    r = q.Run(error);
    if (!r.ok()) break;
    a = b;
  }
  EXPECT_FALSE(r.ok());
  EXPECT_STREQ(r.field, "goal_queue") << error;
}

}  // namespace
}  // namespace holostep::runtime
