#include "runtime/motion/evaluate_pose.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/foot_motion.h"
#include "runtime/motion/motion_layer.h"
#include "runtime/motion/pelvis_height.h"
#include "runtime/motion/pelvis_motion.h"
#include "runtime/motion/trunk_lead.h"
#include "runtime/motion/two_bone_ik.h"

namespace holostep::runtime {
namespace {

constexpr float kRadToDeg = 180.0f / 3.14159265358979323846f;
constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;

// Smooth minimum never above min(a, b) (polynomial, width k): C1, equal to min(a, b) once the
// two differ by more than k.
float smooth_min(float a, float b, float k) {
  if (!(k > 0.0f)) return std::min(a, b);
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - 0.25f * h * h * k;
}

// A rest local's scale as to_model() reads it.
float rest_scale(const JointTransform& rest) { return to_model(rest).scale; }

glm::quat frame_rotation(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 e1 = glm::normalize(a);
  const glm::vec3 e2 = glm::normalize(b - glm::dot(b, e1) * e1);
  return glm::quat_cast(glm::mat3(e1, e2, glm::cross(e1, e2)));
}

JointTransform to_local(const ModelTransform& frame, const ModelTransform& model,
                        const JointTransform& rest) {
  const ModelTransform l = compose(inverse(frame), model);
  return {l.translation, glm::normalize(l.rotation), rest.scale};
}

glm::quat layer_rotation(const Character& c, int joint, float t_s) {
  const float f = t_s * c.layer_rate_hz;
  const int count = c.layer_frame_count;
  const float base = std::floor(f);
  const float alpha = f - base;
  int f0 = static_cast<int>(std::fmod(base, static_cast<float>(count)));
  if (f0 < 0) f0 += count;
  const int f1 = f0 + 1 == count ? 0 : f0 + 1;
  const std::size_t n = static_cast<std::size_t>(c.joint_count());
  const glm::quat q0 =
      c.layer_rotations[static_cast<std::size_t>(f0) * n + static_cast<std::size_t>(joint)];
  glm::quat q1 =
      c.layer_rotations[static_cast<std::size_t>(f1) * n + static_cast<std::size_t>(joint)];
  if (glm::dot(q0, q1) < 0.0f) q1 = -q1;
  return glm::normalize(q0 * (1.0f - alpha) + q1 * alpha);
}

}  // namespace

std::string start_plan(const Character& character, const Plan& plan, const MotionSettings& settings,
                       MotionAgent* agent) {
  if (agent == nullptr) return "no agent";
  if (character.joint_count() == 0) return "the character is empty";
  PlanTimeline timeline;
  std::string error = build_timeline(plan, settings, character.rest_height_m, &timeline);
  if (!error.empty()) return error;
  agent->plan = &plan;
  agent->settings = settings;
  agent->timeline = timeline;
  build_height_schedule(character, plan, timeline, settings, &agent->height);
  for (std::size_t side = 0; side < 2; ++side) {
    agent->arm_hang[side] = hang_arm(character.arms[side], settings, character.rest_height_m);
  }
  agent->time_s = 0.0f;
  return "";
}

bool EvaluatePoseJob::Validate() const {
  if (character == nullptr || agent == nullptr || agent->plan == nullptr) return false;
  const auto n = static_cast<std::size_t>(character->joint_count());
  return n > 0 && locals.size() >= n && models.size() >= n;
}

bool EvaluatePoseJob::Run() const {
  if (!Validate()) return false;
  const Character& c = *character;
  const MotionAgent& a = *agent;
  const MotionSettings& settings = a.settings;
  const float bh = c.rest_height_m;
  const float t =
      std::isfinite(a.time_s) ? std::clamp(a.time_s, 0.0f, a.timeline.duration_s) : 0.0f;

  FootSample feet[2];
  for (int side = 0; side < 2; ++side) {
    feet[side] = sample_foot(c.legs[static_cast<std::size_t>(side)],
                             a.timeline.feet[static_cast<std::size_t>(side)], t, settings, bh);
  }
  const MotionLayer layer = sample_motion_layer(c, a, t);
  const PelvisMotion& pm = layer.pelvis;
  ModelTransform pelvis = compose(ground_placement(pm.swayed), c.pelvis_in_placement);
  const float rest_height = c.pelvis_in_placement.translation.y;
  const float blend = settings.reach_blend_bh * bh;
  // The nominal height under the plan's smooth schedule (motion_layer.cpp), then the exact limits
  // (which the schedule keeps clear of by one blend width, so they change nothing unless it
  // cannot).
  float height = layer.nominal_height_m;
  // Each hip's offset from the pelvis joint (the pelvis's height does not change it): for the
  // height limit and for the hip itself.
  glm::vec3 hip_offset[2];
  for (int side = 0; side < 2; ++side) {
    const LegRig& rig = c.legs[static_cast<std::size_t>(side)];
    hip_offset[side] = pelvis.scale * (pelvis.rotation * rig.hip_in_pelvis);
    height =
        smooth_min(height,
                   pelvis_height_limit(pelvis, hip_offset[side], rig, feet[side].ankle.translation,
                                       settings.stance_reach_fraction),
                   blend);
  }
  pelvis.translation.y = std::max(height, settings.min_pelvis_height_fraction * rest_height);

  // Both legs first (the arms' thigh clearance needs them wherever the arms come in the joint
  // order): each hip is rigid to the pelvis.
  glm::vec3 hip_at[2];
  glm::vec3 knee_at[2];
  glm::vec3 ankle_at[2];
  glm::vec3 hinge_at[2];
  for (int side = 0; side < 2; ++side) {
    const auto u = static_cast<std::size_t>(side);
    const LegRig& rig = c.legs[u];
    const float yaw = feet[side].yaw_rad;
    hip_at[side] = pelvis.translation + hip_offset[side];  // apply(pelvis, rig.hip_in_pelvis)
    TwoBoneIkJob ik;
    ik.hip = hip_at[side];
    ik.target = feet[side].ankle.translation;
    ik.pole = {std::sin(yaw), 0.0f, std::cos(yaw)};
    ik.fallback_hinge = {-std::cos(yaw), 0.0f, std::sin(yaw)};
    ik.thigh_length_m = rig.thigh_length_m;
    ik.shin_length_m = rig.shin_length_m;
    ik.soften_start_fraction = settings.soften_start_fraction;
    ik.max_reach_fraction = settings.max_reach_fraction;
    float reach = 0.0f;
    bool reached = false;
    ik.knee = &knee_at[side];
    ik.ankle = &ankle_at[side];
    ik.hinge = &hinge_at[side];
    ik.reach_fraction = &reach;
    ik.reached = &reached;
    if (!ik.Run()) return false;
    if (report != nullptr) {
      report->reach_fraction[u] = reach;
      report->reached[u] = reached;
      report->stance[u] = feet[side].stance;
      const glm::vec3 thigh = knee_at[side] - ik.hip;
      const glm::vec3 shin = ankle_at[side] - knee_at[side];
      const float cosine = glm::dot(thigh, shin) / (glm::length(thigh) * glm::length(shin));
      report->knee_flexion_deg[u] = std::acos(std::clamp(cosine, -1.0f, 1.0f)) * kRadToDeg;
    }
  }
  const YawLead& lead = layer.lead;
  const bool layered = c.layer_frame_count > 0;
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  // The arms' counter-swing: the right arm's is the left's negated (arm_swing_rad is odd in the
  // feet's offset, tanh is odd), so one evaluation serves both.
  float swing[2] = {0.0f, 0.0f};
  if (c.arms[0].posed || c.arms[1].posed) {
    swing[0] = arm_swing_rad(0, feet[0].ankle.translation, feet[1].ankle.translation,
                             pm.trajectory.heading_rad, settings, bh);
    swing[1] = swing[0] == 0.0f ? 0.0f : -swing[0];
  }
  // The twist joints share a few yaws (the spine joints the trunk's share, the neck and head the
  // head's): each distinct yaw's rotation is built once.
  float last_yaw = 0.0f;
  glm::quat last_turn(1.0f, 0.0f, 0.0f, 0.0f);

  for (const std::int16_t j16 : c.eval_order) {
    const auto j = static_cast<std::size_t>(j16);
    const int p = c.parents[j];
    const JointTransform& rest = c.rest_locals[j];
    const JointRole role = c.roles[j];
    if (role == JointRole::kRest) {  // most joints: one composition
      locals[j] = rest;
      models[j] = p < 0 ? c.rest_in_parent[j]
                        : compose(models[static_cast<std::size_t>(p)], c.rest_in_parent[j]);
      continue;
    }
    // The frame the joint's local lives in: its parent's model and the fixed offset between.
    const ModelTransform frame =
        p < 0 ? c.parent_offsets[j]
        : c.offset_is_identity[j]
            ? models[static_cast<std::size_t>(p)]
            : compose(models[static_cast<std::size_t>(p)], c.parent_offsets[j]);
    ModelTransform model;
    switch (role) {
      case JointRole::kRest:
        break;
      case JointRole::kLayered:
      case JointRole::kTwist:
      case JointRole::kUpperArm:
      case JointRole::kLowerArm: {
        JointTransform l = rest;
        if (layered) l.rotation = layer_rotation(c, j16, t);
        if (role == JointRole::kTwist) {
          // Turned about the vertical at the joint by its share of the lead: in the joint's
          // frame, conj(F) Y F.
          const float yaw = c.trunk_yaw_share[j] * lead.trunk_rad +
                            c.head_yaw_share[j] * (lead.head_rad - lead.trunk_rad);
          if (yaw != last_yaw) {
            last_yaw = yaw;
            last_turn = glm::angleAxis(yaw, up);
          }
          l.rotation = glm::normalize(glm::conjugate(frame.rotation) * last_turn * frame.rotation *
                                      l.rotation);
        } else if (role == JointRole::kUpperArm || role == JointRole::kLowerArm) {
          const int side = j16 == c.arms[0].joints.upper || j16 == c.arms[0].joints.lower ? 0 : 1;
          const auto u = static_cast<std::size_t>(side);
          const ArmRig& arm = c.arms[u];
          const glm::quat hand_turn =
              layered && arm.joints.hand >= 0
                  ? hand_turn_in_lower(arm, layer_rotation(c, arm.joints.hand, t))
                  : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
          if (role == JointRole::kLowerArm) {
            ForearmFrame g;
            g.frame = frame;
            g.lower_base = layered ? l.rotation : a.arm_hang[u].lower_local;
            g.hip = hip_at[side];
            g.knee = knee_at[side];
            g.clearance_m = (settings.thigh_radius_bh + settings.hand_radius_bh) * bh;
            g.hand_turn = hand_turn;
            l.rotation = pose_lower_arm(arm, g, rest);
          } else {
            ArmFrame f;
            f.frame = frame;
            f.upper_base = layered ? l.rotation : a.arm_hang[u].upper_local;
            f.lower_base =
                layered ? layer_rotation(c, arm.joints.lower, t) : a.arm_hang[u].lower_local;
            f.swing_rad = swing[u];
            f.hip = hip_at[side];
            f.knee = knee_at[side];
            f.clearance_m = (settings.thigh_radius_bh + settings.hand_radius_bh) * bh;
            f.max_from_hanging_rad = settings.arm_max_from_hanging_deg * kDegToRad;
            f.hand_turn = hand_turn;
            l.rotation = pose_upper_arm(arm, f, rest);
          }
        }
        locals[j] = l;
        models[j] = compose(frame, to_model(l));
        continue;
      }
      case JointRole::kRootMotion:
        model = compose(ground_placement(pm.trajectory), c.root_in_placement);
        break;
      case JointRole::kPelvis:
        model = pelvis;
        break;
      case JointRole::kHip: {
        const int side = c.leg_of[j];
        const LegRig& rig = c.legs[static_cast<std::size_t>(side)];
        model = {frame_rotation(knee_at[side] - hip_at[side], hinge_at[side]) *
                     glm::conjugate(rig.thigh_frame),
                 apply(frame, rest.translation), frame.scale * rest_scale(rest)};
        break;
      }
      case JointRole::kKnee: {
        const int side = c.leg_of[j];
        const LegRig& rig = c.legs[static_cast<std::size_t>(side)];
        model = {frame_rotation(ankle_at[side] - knee_at[side], hinge_at[side]) *
                     glm::conjugate(rig.shin_frame),
                 apply(frame, rest.translation), frame.scale * rest_scale(rest)};
        break;
      }
      case JointRole::kAnkle: {
        const int side = c.leg_of[j];
        // Below the shin: where the chain puts it (the target, when reached). Hung elsewhere
        // (IK-style rigs): at the chain's end.
        const bool chained = c.legs[static_cast<std::size_t>(side)].ankle_below_knee;
        model = {feet[side].ankle.rotation,
                 chained ? apply(frame, rest.translation) : ankle_at[side],
                 frame.scale * rest_scale(rest)};
        break;
      }
    }
    models[j] = model;
    locals[j] = to_local(frame, model, rest);
  }
  if (report != nullptr) report->pelvis_height_m = pelvis.translation.y;
  return true;
}

bool EvaluateBatchJob::Validate() const {
  if (character == nullptr) return false;
  const auto n = static_cast<std::size_t>(character->joint_count());
  return n > 0 && locals.size() >= agents.size() * n && models.size() >= agents.size() * n &&
         (reports.empty() || reports.size() >= agents.size());
}

bool EvaluateBatchJob::Run() const {
  if (!Validate()) return false;
  const auto n = static_cast<std::size_t>(character->joint_count());
  bool ok = true;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    EvaluatePoseJob job;
    job.character = character;
    job.agent = &agents[i];
    job.locals = locals.subspan(i * n, n);
    job.models = models.subspan(i * n, n);
    job.report = reports.empty() ? nullptr : &reports[i];
    ok = job.Run() && ok;  // an agent without a plan fails alone; the others still run
  }
  return ok;
}

EvaluateBatchJob EvaluateBatchJob::slice(std::size_t first, std::size_t count) const {
  EvaluateBatchJob part = *this;
  const std::size_t n =
      character == nullptr ? 0 : static_cast<std::size_t>(character->joint_count());
  first = std::min(first, agents.size());
  count = std::min(count, agents.size() - first);
  part.agents = agents.subspan(first, count);
  part.locals = locals.size() >= (first + count) * n ? locals.subspan(first * n, count * n)
                                                     : std::span<JointTransform>();
  part.models = models.size() >= (first + count) * n ? models.subspan(first * n, count * n)
                                                     : std::span<ModelTransform>();
  part.reports = reports.empty() ? reports : reports.subspan(first, count);
  return part;
}

}  // namespace holostep::runtime
