// The pose of one character at its agent's time (ozz job style): joint locals and model-space
// transforms into caller-owned spans, in the Character's joint order. No allocation, no hidden
// state: the same inputs give the same bits on any thread.
//
// Per frame: the feet from the timeline (pinned, swinging or pivoting), the pelvis from the plan
// curve plus sway and bob and lowered so no leg overreaches, the root-motion joint along the
// plan's trajectory, each leg by two-bone IK toward its ankle target with the knee toward the
// foot's heading, the foot at its planned yaw with a flat sole, the rest of the body from the
// rest pose or the layered clip, then local-to-model.
#pragma once

#include <array>
#include <span>

#include "runtime/motion/character.h"
#include "runtime/motion/motion_agent.h"

namespace holostep::runtime {

// What one evaluation did to the legs (optional output).
struct PoseReport {
  std::array<float, 2> reach_fraction{};    // |hip -> ankle| / leg length, per Foot
  std::array<float, 2> knee_flexion_deg{};  // 0 = straight
  std::array<bool, 2> stance{};             // the foot is pinned at a planned pose
  std::array<bool, 2> reached{};            // the IK put the ankle exactly at its target
  float pelvis_height_m = 0.0f;             // above the ground
};

struct EvaluatePoseJob {
  const Character* character = nullptr;
  const MotionAgent* agent = nullptr;
  std::span<JointTransform> locals;  // out: joint_count local TRS
  std::span<ModelTransform> models;  // out: joint_count model-space transforms
  PoseReport* report = nullptr;      // out, optional

  bool Validate() const;
  bool Run() const;
};

// Many agents of one Character in one call: agent i writes locals and models
// [i * joint_count, (i + 1) * joint_count). Distinct jobs over disjoint agent ranges and output
// ranges may run on different threads at once (nothing is shared but the read-only Character).
struct EvaluateBatchJob {
  const Character* character = nullptr;
  std::span<const MotionAgent> agents;
  std::span<JointTransform> locals;  // agents.size() * joint_count
  std::span<ModelTransform> models;  // agents.size() * joint_count
  std::span<PoseReport> reports;     // empty, or agents.size()

  bool Validate() const;
  bool Run() const;
  // The same job restricted to agents [first, first + count): how a caller splits a batch
  // across threads.
  EvaluateBatchJob slice(std::size_t first, std::size_t count) const;
};

}  // namespace holostep::runtime
