#include "runtime/motion/evaluate_pose.h"

#include <gtest/gtest.h>

#include "tests/support/counting_operator_new.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/motion/test_rig.h"
#include "tests/support/plan_fixtures.h"

// Counts heap allocations in this binary, to show that a pose evaluation makes none. (GCC warns
// that the replaced delete frees what the replaced new got from malloc: that is the point.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
HOLOSTEP_COUNT_GLOBAL_NEW(g_allocations)

namespace holostep::runtime {
namespace {

// The rig with arms in a T pose (and its spine and head posed) unless `arms` is false.
Character rig(bool z_up = true, bool arms = true) {
  Character c;
  const std::string err = build_character(test::make_test_rig(z_up, arms ? 90.0f : -1.0f), &c);
  EXPECT_EQ(err, "");
  return c;
}

// The rest ankle carried rigidly from its rest reference pose to `pose`: computed here with
// matrices, independently of the motion's similarity transforms.
glm::mat4 expected_ankle(const Character& c, int side, const GroundPose& pose) {
  const LegRig& leg = c.legs[static_cast<std::size_t>(side)];
  const auto place = [](const GroundPose& g, float y) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(-g.position.x, y, g.position.y));
    return glm::rotate(m, g.heading_rad, glm::vec3(0.0f, 1.0f, 0.0f));
  };
  const ModelTransform& rest = c.rest_models[static_cast<std::size_t>(leg.joints.ankle)];
  glm::mat4 rest_m =
      glm::translate(glm::mat4(1.0f), rest.translation) * glm::mat4_cast(rest.rotation);
  return place(pose, 0.0f) * glm::inverse(place(leg.rest_reference, c.ground_height_m)) * rest_m;
}

glm::mat4 to_mat(const ModelTransform& m) {
  return glm::translate(glm::mat4(1.0f), m.translation) * glm::mat4_cast(m.rotation) *
         glm::scale(glm::mat4(1.0f), glm::vec3(m.scale));
}

struct Pose {
  std::vector<JointTransform> locals;
  std::vector<ModelTransform> models;
  PoseReport report;
};

Pose evaluate(const Character& c, const MotionAgent& a) {
  Pose p;
  p.locals.resize(static_cast<std::size_t>(c.joint_count()));
  p.models.resize(static_cast<std::size_t>(c.joint_count()));
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &a;
  job.locals = p.locals;
  job.models = p.models;
  job.report = &p.report;
  EXPECT_TRUE(job.Run());
  return p;
}

// The stance pose of each foot at time t, from the plan alone.
bool stance_pose(const Plan& p, int side, float t, GroundPose* pose) {
  const Foot foot = side == 0 ? Foot::kLeft : Foot::kRight;
  *pose = side == 0 ? p.start.left : p.start.right;
  float begin = 0.0f;
  for (int i = 0; i < p.footprint_count; ++i) {
    const Footprint& f = p.footprints[static_cast<std::size_t>(i)];
    if (f.foot != foot) continue;
    if (t >= begin && t <= f.lift_s) return true;
    begin = f.land_s;
    *pose = f.pose;
  }
  return t >= begin;
}

TEST(EvaluatePose, StanceFeetArePinnedAtTheirPlannedPoseAndTheModelMatchesTheLocals) {
  const Character c = rig();
  for (const auto& g : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(g, c.rest_height_m);
    MotionAgent agent;
    ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "") << g.name;
    float worst = 0.0f;
    for (float t = 0.0f; t <= plan.duration_s; t += 1.0f / 240.0f) {
      agent.time_s = t;
      const Pose pose = evaluate(c, agent);
      for (int side = 0; side < 2; ++side) {
        GroundPose planned;
        const bool stance = stance_pose(plan, side, t, &planned);
        EXPECT_EQ(pose.report.stance[static_cast<std::size_t>(side)], stance) << g.name << " " << t;
        if (!stance) continue;
        EXPECT_TRUE(pose.report.reached[static_cast<std::size_t>(side)]) << g.name << " " << t;
        const glm::mat4 want = expected_ankle(c, side, planned);
        const glm::mat4 got = to_mat(pose.models[static_cast<std::size_t>(
            c.legs[static_cast<std::size_t>(side)].joints.ankle)]);
        for (int col = 0; col < 4; ++col) {
          worst = std::max(worst, glm::length(glm::vec3(want[col] - got[col])));
        }
      }
      // Forward kinematics of the written locals gives the written models.
      std::vector<glm::mat4> fk(static_cast<std::size_t>(c.joint_count()));
      for (const std::int16_t j : c.eval_order) {
        const auto u = static_cast<std::size_t>(j);
        const JointTransform& l = pose.locals[u];
        const glm::mat4 local = glm::translate(glm::mat4(1.0f), l.translation) *
                                glm::mat4_cast(l.rotation) * glm::scale(glm::mat4(1.0f), l.scale);
        const glm::mat4 offset = to_mat(c.parent_offsets[u]);
        fk[u] = (c.parents[u] < 0 ? offset : fk[static_cast<std::size_t>(c.parents[u])] * offset) *
                local;
        EXPECT_LT(glm::length(glm::vec3(fk[u][3]) - pose.models[u].translation), 2e-5f);
      }
    }
    EXPECT_LT(worst, 2e-6f) << g.name;
  }
}

TEST(EvaluatePose, SwingFeetLeaveAndLandSmoothlyAndNeverGoBelowTheirRestHeight) {
  const Character c = rig();
  for (const auto& g : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(g, c.rest_height_m);
    MotionAgent agent;
    ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "");
    const float dt = 1.0f / 1000.0f;
    glm::vec3 previous[2];
    float peak_speed = 0.0f;
    for (int k = 0; k * dt <= plan.duration_s; ++k) {
      agent.time_s = k * dt;
      const Pose pose = evaluate(c, agent);
      for (int side = 0; side < 2; ++side) {
        const LegRig& leg = c.legs[static_cast<std::size_t>(side)];
        const glm::vec3 ankle = pose.models[static_cast<std::size_t>(leg.joints.ankle)].translation;
        const glm::vec3 toe = pose.models[static_cast<std::size_t>(leg.joints.toe)].translation;
        const float rest_ankle =
            c.rest_models[static_cast<std::size_t>(leg.joints.ankle)].translation.y;
        EXPECT_GE(ankle.y, -1e-4f);
        EXPECT_GE(toe.y, -1e-4f) << g.name << " " << agent.time_s;
        if (!g.pivots) {
          EXPECT_GE(ankle.y, rest_ankle - 1e-5f);
        }
        if (k > 0) peak_speed = std::max(peak_speed, glm::length(ankle - previous[side]) / dt);
        previous[side] = ankle;
      }
      // Knees bend forward (toward the foot's front) within a sane range.
      for (int side = 0; side < 2; ++side) {
        const float flex = pose.report.knee_flexion_deg[static_cast<std::size_t>(side)];
        EXPECT_GT(flex, 5.0f);
        EXPECT_LT(flex, 110.0f);
        EXPECT_LE(pose.report.reach_fraction[static_cast<std::size_t>(side)], 0.995f);
      }
    }
    EXPECT_LT(peak_speed, 4.0f) << g.name;
    // Zero velocity at every lift and land: the foot 1 ms after a lift has hardly moved.
    for (int i = 0; i < plan.footprint_count; ++i) {
      const Footprint& f = plan.footprints[static_cast<std::size_t>(i)];
      const int side = static_cast<int>(f.foot);
      const int ankle = c.legs[static_cast<std::size_t>(side)].joints.ankle;
      for (const float at : {f.lift_s, f.land_s}) {
        agent.time_s = at;
        const glm::vec3 a = evaluate(c, agent).models[static_cast<std::size_t>(ankle)].translation;
        agent.time_s = at + (at == f.lift_s ? 1e-3f : -1e-3f);
        const glm::vec3 b = evaluate(c, agent).models[static_cast<std::size_t>(ankle)].translation;
        EXPECT_LT(glm::length(b - a), 2e-5f) << g.name << " footprint " << i;
      }
    }
  }
}

TEST(EvaluatePose, ThePelvisEndsOverTheGoalFacingItsHeading) {
  const Character c = rig();
  for (const auto& g : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(g, c.rest_height_m);
    MotionAgent agent;
    ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "");
    agent.time_s = plan.duration_s + 5.0f;  // clamped to the end
    const Pose pose = evaluate(c, agent);
    const glm::vec3 p = pose.models[static_cast<std::size_t>(c.pelvis)].translation;
    EXPECT_NEAR(-p.x, plan.final_pose.pelvis.position.x, 1e-5f) << g.name;
    EXPECT_NEAR(p.z, plan.final_pose.pelvis.position.y, 1e-5f) << g.name;
    const glm::vec3 right = pose.models[8].translation - pose.models[4].translation;
    const float yaw = std::atan2(right.z, -right.x);  // facing = up x right
    EXPECT_NEAR(wrap_angle(yaw - plan.final_pose.pelvis.heading_rad), 0.0f, 1e-4f) << g.name;
  }
}

TEST(EvaluatePose, BatchEqualsSinglesBitForBitOnTwoThreadsWithoutAllocating) {
  const Character c = rig();
  const auto goals = test::fixture_goals();
  std::vector<Plan> plans;
  plans.reserve(goals.size());
  for (const auto& g : goals) plans.push_back(test::make_fixture_plan(g, c.rest_height_m));
  const std::size_t agents = 64;
  std::vector<MotionAgent> a(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    ASSERT_EQ(start_plan(c, plans[i % plans.size()], MotionSettings{}, &a[i]), "");
    a[i].time_s = 0.037f * static_cast<float>(i);
  }
  const auto n = static_cast<std::size_t>(c.joint_count());
  std::vector<JointTransform> locals(agents * n);
  std::vector<ModelTransform> models(agents * n);
  EvaluateBatchJob batch;
  batch.character = &c;
  batch.agents = a;
  batch.locals = locals;
  batch.models = models;
  const long before = g_allocations.load();
  std::thread other([&batch, agents] { EXPECT_TRUE(batch.slice(agents / 2, agents).Run()); });
  EXPECT_TRUE(batch.slice(0, agents / 2).Run());
  other.join();
  // std::thread's own start-up allocates once; the evaluations themselves never do.
  const long during = g_allocations.load() - before;
  EXPECT_LE(during, 1);
  for (std::size_t i = 0; i < agents; ++i) {
    const Pose single = evaluate(c, a[i]);
    EXPECT_EQ(std::memcmp(single.locals.data(), locals.data() + i * n, n * sizeof(JointTransform)),
              0)
        << i;
    EXPECT_EQ(std::memcmp(single.models.data(), models.data() + i * n, n * sizeof(ModelTransform)),
              0)
        << i;
  }
  // One evaluation alone: no allocation at all.
  std::vector<JointTransform> l1(n);
  std::vector<ModelTransform> m1(n);
  EvaluatePoseJob job;
  job.character = &c;
  job.agent = &a[3];
  job.locals = l1;
  job.models = m1;
  const long start = g_allocations.load();
  EXPECT_TRUE(job.Run());
  EXPECT_EQ(g_allocations.load() - start, 0);
}

TEST(EvaluatePose, ValidateRefusesMissingInputsAndShortSpans) {
  const Character c = rig();
  const Plan plan = test::make_fixture_plan(test::fixture_goals()[1], c.rest_height_m);
  MotionAgent agent;
  ASSERT_EQ(start_plan(c, plan, MotionSettings{}, &agent), "");
  std::vector<JointTransform> l(static_cast<std::size_t>(c.joint_count()));
  std::vector<ModelTransform> m(static_cast<std::size_t>(c.joint_count()) - 1);
  EvaluatePoseJob job;
  EXPECT_FALSE(job.Validate());
  job.character = &c;
  job.agent = &agent;
  job.locals = l;
  job.models = m;
  EXPECT_FALSE(job.Run());  // models too short
  MotionAgent idle;         // no plan
  job.agent = &idle;
  EXPECT_FALSE(job.Validate());
  // A bad plan is refused by start_plan and leaves the agent as it was.
  Plan bad = plan;
  bad.footprints[0].land_s = bad.footprints[0].lift_s - 1.0f;
  EXPECT_NE(start_plan(c, bad, MotionSettings{}, &agent), "");
  EXPECT_EQ(agent.plan, &plan);
}

TEST(EvaluatePose, AZUpRootAndAnAxisAlignedRootGiveTheSameWorldMotion) {
  const Character a = rig(true);
  const Character b = rig(false);
  const Plan plan = test::make_fixture_plan(test::fixture_goals()[9], a.rest_height_m);
  MotionAgent ga;
  MotionAgent gb;
  ASSERT_EQ(start_plan(a, plan, MotionSettings{}, &ga), "");
  ASSERT_EQ(start_plan(b, plan, MotionSettings{}, &gb), "");
  for (float t = 0.0f; t < plan.duration_s; t += 0.1f) {
    ga.time_s = gb.time_s = t;
    const Pose pa = evaluate(a, ga);
    const Pose pb = evaluate(b, gb);
    for (std::size_t j = 0; j < pa.models.size(); ++j) {
      EXPECT_LT(glm::length(pa.models[j].translation - pb.models[j].translation), 1e-5f);
    }
  }
}

}  // namespace
}  // namespace holostep::runtime
