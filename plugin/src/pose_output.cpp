#include "plugin/src/pose_output.h"

#include <algorithm>
#include <string>
#include <vector>

#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"

namespace holostep::plugin {
namespace {

struct Scratch {
  std::vector<runtime::JointTransform> locals;
  std::vector<runtime::ModelTransform> models;
};

Scratch& scratch(std::size_t joints) {
  thread_local Scratch s;
  if (s.locals.size() < joints) {
    s.locals.resize(joints);
    s.models.resize(joints);
  }
  return s;
}

Scratch& evaluate(const AgentObject& agent, float t_s, runtime::PoseReport* report) {
  const runtime::Character& c = agent.character->character;
  const auto n = static_cast<std::size_t>(c.joint_count());
  Scratch& s = scratch(n);
  runtime::MotionAgent at = agent.agent;
  at.time_s = std::clamp(t_s, 0.0f, at.timeline.duration_s);
  runtime::EvaluatePoseJob job;
  job.character = &c;
  job.agent = &at;
  job.locals = std::span<runtime::JointTransform>(s.locals.data(), n);
  job.models = std::span<runtime::ModelTransform>(s.models.data(), n);
  job.report = report;
  if (!job.Run()) fail(HOLOSTEP_ERROR_INTERNAL, "the pose evaluation failed");
  return s;
}

}  // namespace

void require_pose_arrays(const holostep_joint_transform* locals, const float* models,
                         std::size_t joint_capacity, std::size_t needed) {
  if (locals == nullptr && models == nullptr) {
    fail(HOLOSTEP_ERROR_NULL_POINTER, "locals and models: both NULL (give at least one)");
  }
  if (joint_capacity < needed) {
    fail(HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "joint_capacity: " + std::to_string(joint_capacity) +
                                              ", " + std::to_string(needed) +
                                              " joint transforms needed");
  }
}

void evaluate_agent(const AgentObject& agent, float t_s, holostep_joint_transform* locals,
                    float* models, runtime::PoseReport* report) {
  const Scratch& s = evaluate(agent, t_s, report);
  const auto n = static_cast<std::size_t>(agent.character->character.joint_count());
  for (std::size_t j = 0; j < n; ++j) {
    if (locals != nullptr) locals[j] = to_c(s.locals[j]);
    if (models != nullptr) to_c_matrix(s.models[j], models + j * HOLOSTEP_MATRIX_FLOATS);
  }
}

const runtime::ModelTransform* evaluate_agent_models(const AgentObject& agent, float t_s,
                                                     runtime::PoseReport* report) {
  return evaluate(agent, t_s, report).models.data();
}

}  // namespace holostep::plugin
