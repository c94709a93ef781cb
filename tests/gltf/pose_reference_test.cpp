// The optimised pose job (runtime/motion/evaluate_pose.cpp) against the straightforward
// evaluation it replaced (tests/support/reference_pose.h: every joint's frame, local and model in
// full): on the mannequin and on real rigs of ../shared/data, over the grid of fixture plans at
// many times, every local and model within 1e-6 (unit quaternions and metres), and the report the
// same. A speed-up that changes the motion fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/motion/evaluate_pose.h"
#include "tests/support/plan_fixtures.h"
#include "tests/support/reference_pose.h"
#include "tests/support/shared_data.h"

namespace holostep::runtime {
namespace {

constexpr float kTolerance = 1e-6f;

float quat_gap(const glm::quat& a, const glm::quat& b) {
  // q and -q are the same rotation, but the job must give the same sign as the reference.
  return std::max(
      {std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
float vec_gap(const glm::vec3& a, const glm::vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

struct Worst {
  float gap = 0.0f;
  std::string where;
  void add(float g, const std::string& what) {
    if (!(g <= gap)) {  // NaN counts as worst
      gap = std::isnan(g) ? 1e30f : g;
      where = what;
    }
  }
};

// Both evaluations on every fixture plan, every 1/50 s and at both ends; returns the frames
// compared.
int compare_on_grid(const Character& c, const MotionSettings& settings, Worst* worst) {
  const auto n = static_cast<std::size_t>(c.joint_count());
  std::vector<JointTransform> locals(n), ref_locals(n);
  std::vector<ModelTransform> models(n), ref_models(n);
  int frames = 0;
  for (const auto& goal : test::fixture_goals()) {
    const Plan plan = test::make_fixture_plan(goal, c.rest_height_m);
    MotionAgent agent;
    EXPECT_EQ(start_plan(c, plan, settings, &agent), "") << goal.name;
    const float duration = agent.timeline.duration_s;
    for (int k = -1;; ++k) {
      const float t = k < 0 ? -0.1f : std::min(0.02f * static_cast<float>(k), duration + 0.1f);
      agent.time_s = t;
      PoseReport report;
      PoseReport ref_report;
      EvaluatePoseJob job;
      job.character = &c;
      job.agent = &agent;
      job.locals = locals;
      job.models = models;
      job.report = &report;
      EXPECT_TRUE(job.Run());
      EXPECT_TRUE(test::reference::reference_pose(c, agent, ref_locals, ref_models, &ref_report));
      ++frames;
      const std::string at = goal.name + " t=" + std::to_string(t) + " joint ";
      for (std::size_t j = 0; j < n; ++j) {
        const std::string name = at + c.names[j];
        worst->add(quat_gap(locals[j].rotation, ref_locals[j].rotation), name + " local rotation");
        worst->add(vec_gap(locals[j].translation, ref_locals[j].translation),
                   name + " local translation");
        worst->add(vec_gap(locals[j].scale, ref_locals[j].scale), name + " local scale");
        worst->add(quat_gap(models[j].rotation, ref_models[j].rotation), name + " model rotation");
        worst->add(vec_gap(models[j].translation, ref_models[j].translation),
                   name + " model translation");
        worst->add(std::abs(models[j].scale - ref_models[j].scale), name + " model scale");
      }
      for (std::size_t side = 0; side < 2; ++side) {
        worst->add(std::abs(report.reach_fraction[side] - ref_report.reach_fraction[side]),
                   at + "report reach");
        worst->add(std::abs(report.knee_flexion_deg[side] - ref_report.knee_flexion_deg[side]) *
                       1e-3f,  // degrees: 1e-3 deg counts as 1e-6
                   at + "report knee flexion");
        EXPECT_EQ(report.stance[side], ref_report.stance[side]) << at;
        EXPECT_EQ(report.reached[side], ref_report.reached[side]) << at;
      }
      worst->add(std::abs(report.pelvis_height_m - ref_report.pelvis_height_m),
                 at + "report pelvis height");
      if (t >= duration + 0.1f) break;
    }
  }
  return frames;
}

void expect_matches_reference(const Character& c, const std::string& label) {
  // The default settings, and settings where the arms' thigh clearance and swing limit act hard
  // (a wider thigh and hand, a tight limit from hanging), so that every branch of the arm pose
  // is compared too.
  MotionSettings tight;
  tight.thigh_radius_bh *= 2.0f;
  tight.hand_radius_bh *= 2.0f;
  tight.arm_max_from_hanging_deg = 12.0f;
  for (const MotionSettings& s : {MotionSettings{}, tight}) {
    Worst worst;
    const int frames = compare_on_grid(c, s, &worst);
    EXPECT_GT(frames, 500) << label;
    EXPECT_LE(worst.gap, kTolerance) << label << ": worst at " << worst.where;
    std::cout << label << ": " << frames << " frames, largest difference " << worst.gap << "\n";
  }
}

TEST(PoseReference, OptimisedPoseJobMatchesTheFullEvaluationOnTheMannequin) {
  const auto loaded = gltf::load_character_model(gltf::make_mannequin(), "mannequin", {});
  ASSERT_TRUE(loaded.file) << loaded.error;
  expect_matches_reference(loaded.file->character, "mannequin");
}

TEST(PoseReference, OptimisedPoseJobMatchesTheFullEvaluationOnCorpusRigs) {
  struct Rig {
    const char* file;
    const char* layer;  // "" or gltf::kLayerIdleClip: the layered upper body path
  };
  for (const Rig& rig : {Rig{"gltf-rig-corpus/Xbot.glb", ""},
                         Rig{"gltf-rig-corpus/RobotExpressive.glb", gltf::kLayerIdleClip},
                         Rig{"gltf-rigged-figure/RiggedFigure.glb", ""}}) {
    HOLOSTEP_SHARED_FILE(path, rig.file);
    gltf::LoadOptions options;
    options.layer_clip = rig.layer;
    const auto loaded = gltf::load_character_file(path, options);
    ASSERT_TRUE(loaded.file) << loaded.error;
    const Character& c = loaded.file->character;
    if (rig.layer[0] != '\0') {
      EXPECT_GT(c.layer_frame_count, 0) << rig.file << ": the layered path is not compared";
    }
    expect_matches_reference(c, rig.file);
  }
}

}  // namespace
}  // namespace holostep::runtime
