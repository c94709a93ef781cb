// One agent's pose into the caller's arrays: evaluated into this thread's scratch (the runtime
// job writes both locals and models; grown once per thread, never per frame), then copied out in
// the C layout.
#pragma once

#include <cstddef>

#include "holostep/holostep.h"
#include "plugin/src/objects.h"
#include "runtime/motion/evaluate_pose.h"

namespace holostep::plugin {

// Fails (HOLOSTEP_ERROR_NULL_POINTER) when both arrays are NULL, and
// (HOLOSTEP_ERROR_BUFFER_TOO_SMALL) when joint_capacity < needed.
void require_pose_arrays(const holostep_joint_transform* locals, const float* models,
                         std::size_t joint_capacity, std::size_t needed);

// Evaluates `agent` at t_s (finite; clamped to the plan) and writes its joints to locals[0..n)
// and models[0..16 n) where given. `report` may be null.
void evaluate_agent(const AgentObject& agent, float t_s, holostep_joint_transform* locals,
                    float* models, runtime::PoseReport* report);

// The same into this thread's scratch only; returns its model transforms.
const runtime::ModelTransform* evaluate_agent_models(const AgentObject& agent, float t_s,
                                                     runtime::PoseReport* report);

}  // namespace holostep::plugin
