// The pose evaluation as it was before the pose job was optimised (issue 20, 2026-12-25): every
// joint's frame, local and model computed in full, joint by joint in eval order. Kept verbatim as
// the independent reference the optimised EvaluatePoseJob must match (pose_reference_test.cpp),
// so that a speed-up cannot silently change the motion; the arms' per-frame pose
// (runtime/motion/arm_pose.cpp as it was) is copied too. Test code only. Changed on purpose
// with the arm algorithm (issue 17, the Soldier's layered Idle): the forearm's thigh clearance
// (ref_pose_lower_arm, also for a layered forearm), the layered wrist's turn of the hand model,
// the Newton gain, and no turn about the vertical, as in arm_pose.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/motion/foot_motion.h"
#include "runtime/motion/pelvis_height.h"
#include "runtime/motion/pelvis_motion.h"
#include "runtime/motion/trunk_lead.h"
#include "runtime/motion/two_bone_ik.h"

namespace holostep::test::reference {

using namespace holostep::runtime;

inline constexpr float kRadToDeg = 180.0f / 3.14159265358979323846f;

// Smooth minimum never above min(a, b) (polynomial, width k): C1, equal to min(a, b) once the
// two differ by more than k.
inline constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
// Most a thigh may push the arm aside: a hand that would need more is left where it is (a plan
// whose thigh reaches that far is not one a person stands in).
inline constexpr float kMaxAbductionRad = 35.0f * kDegToRad;
// Most the forearm turns about the elbow to take the hand off the thigh (the same reasoning).
inline constexpr float kMaxForearmTurnRad = 35.0f * kDegToRad;

// Closest points of segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection 5.1.9).
inline void closest_points(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& q0,
                           const glm::vec3& q1, glm::vec3* on_p, glm::vec3* on_q) {
  const glm::vec3 d1 = p1 - p0;
  const glm::vec3 d2 = q1 - q0;
  const glm::vec3 r = p0 - q0;
  const float a = glm::dot(d1, d1);
  const float e = glm::dot(d2, d2);
  const float f = glm::dot(d2, r);
  float s = 0.0f;
  float t = 0.0f;
  if (a <= 1e-12f && e <= 1e-12f) {
  } else if (a <= 1e-12f) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = glm::dot(d1, r);
    if (e <= 1e-12f) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = glm::dot(d1, d2);
      const float denom = a * e - b * b;
      s = denom > 1e-12f ? std::clamp((b * f - c * e) / denom, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0.0f) {
        t = 0.0f;
        s = std::clamp(-c / a, 0.0f, 1.0f);
      } else if (t > 1.0f) {
        t = 1.0f;
        s = std::clamp((b - c) / a, 0.0f, 1.0f);
      }
    }
  }
  *on_p = p0 + s * d1;
  *on_q = q0 + t * d2;
}

// max(0, x) with its corner rounded over [-w, w] (C1).
inline float soft_positive(float x, float w) {
  if (x <= -w) return 0.0f;
  if (x >= w) return x;
  return (x + w) * (x + w) / (4.0f * w);
}

// The hand's nearest point to the thigh's axis hip -> knee (on its three segments from the
// wrist) with the forearm's model `lower`, the gap between them, and their distance. Far from
// the thigh (most frames) the hand's bounding sphere about the wrist settles it without the
// three segment tests (every hand point is within the reach of the wrist): the bound is
// returned, on_hand and gap untouched.
inline float hand_nearest(const ArmRig& r, const ModelTransform& lower, const glm::quat& hand_turn,
                          const glm::vec3& hip, const glm::vec3& knee, float clearance_m,
                          glm::vec3* on_hand, glm::vec3* gap) {
  const glm::vec3 wrist = apply(lower, r.wrist_in_lower);
  const glm::vec3 thigh = knee - hip;
  const float thigh2 = glm::dot(thigh, thigh);
  const float u =
      thigh2 > 0.0f ? std::clamp(glm::dot(wrist - hip, thigh) / thigh2, 0.0f, 1.0f) : 0.0f;
  const float bound =
      glm::length(wrist - (hip + u * thigh)) - r.hand_reach_in_lower * r.lower_scale;
  if (bound > 1.25f * clearance_m) return bound;
  float best = 1e30f;
  for (const glm::vec3& end : {r.tip_in_lower, r.thumb_in_lower, r.edge_in_lower}) {
    glm::vec3 p;
    glm::vec3 q;
    const glm::vec3 point = r.wrist_in_lower + hand_turn * (end - r.wrist_in_lower);
    closest_points(wrist, apply(lower, point), hip, knee, &p, &q);
    const float d = glm::length(p - q);
    if (d < best) {
      best = d;
      *on_hand = p;
      *gap = p - q;
    }
  }
  return best;
}

// The hand of one arm against the same side's thigh, for one frame.
struct HandAgainstThigh {
  const ArmRig& r;
  const ArmFrame& f;
  glm::vec3 shoulder;

  // hand_nearest with the upper arm's local `upper_local` (the forearm's local f.lower_base).
  float nearest(const glm::quat& upper_local, glm::vec3* on_hand, glm::vec3* gap) const {
    const ModelTransform upper{f.frame.rotation * upper_local, shoulder, r.upper_scale};
    const glm::vec3 elbow = apply(upper, r.elbow_in_upper);
    const ModelTransform lower{upper.rotation * r.lower_frame_in_upper * f.lower_base, elbow,
                               r.lower_scale};
    return hand_nearest(r, lower, f.hand_turn, f.hip, f.knee, f.clearance_m, on_hand, gap);
  }

  // `upper_local` turned about the shoulder by the least angle that keeps the hand the
  // clearance from the thigh: about lever x away (the hand's nearest point moving straight away
  // from the thigh). Continuous in the pose: no axis or sign is switched, the angle is
  // regularised where the axis cannot move the hand away.
  glm::quat clear(const glm::quat& upper_local) const {
    glm::vec3 on_hand(0.0f);
    glm::vec3 gap(0.0f);
    const float distance = nearest(upper_local, &on_hand, &gap);
    // Rounded over a quarter of the clearance, so the arm starts to move before contact and
    // with no corner in its angle.
    const float deficit = soft_positive(f.clearance_m - distance, 0.25f * f.clearance_m);
    if (!(deficit > 0.0f)) return upper_local;
    const glm::vec3 lever = on_hand - shoulder;
    const glm::vec3 out_axis = f.frame.rotation * r.abduction_axis_local;
    // Away from the thigh: the gap's direction, leaning outward (where abduction takes the
    // hand, made perpendicular to the thigh) by half the clearance, so that the direction stays
    // defined and continuous when the hand's nearest point comes to the thigh's axis itself.
    const glm::vec3 thigh = f.knee - f.hip;
    const float thigh2 = glm::dot(thigh, thigh);
    glm::vec3 outward = glm::cross(out_axis, lever);
    if (thigh2 > 1e-12f) outward -= (glm::dot(outward, thigh) / thigh2) * thigh;
    const float outward_length = glm::length(outward);
    const glm::vec3 away =
        gap + (outward_length > 1e-9f ? 0.5f * f.clearance_m / outward_length : 0.0f) * outward;
    const float away_length = glm::length(away);
    const float lever_length = glm::length(lever);
    if (!(away_length > 1e-9f) || !(lever_length > 1e-9f)) return upper_local;
    const glm::vec3 dir = away / away_length;
    // lever x away, tilted toward plain abduction by a fifth of the lever (so it stays defined
    // when the gap runs along the arm); below `floor` the axis is no help: the angle fades out.
    glm::vec3 axis = glm::cross(lever, dir) + 0.2f * lever_length * out_axis;
    const float length = glm::length(axis);
    if (!(length > 1e-9f)) return upper_local;
    axis /= length;
    const float floor = 0.05f * lever_length;
    // The hand's nearest point moves at `rate` (m per radian, signed) along `dir`; the angle
    // that closes the deficit is deficit / rate, regularised by the floor.
    const float rate = glm::dot(glm::cross(axis, lever), dir);
    const float inverse_rate = rate / (rate * rate + floor * floor);
    const glm::vec3 axis_local = glm::conjugate(f.frame.rotation) * axis;
    float angle = deficit * inverse_rate;
    // Two Newton steps on what the linearisation left (the hand moves on an arc, and its
    // nearest point slides along the thigh), about the same axis, with a gain that fades with
    // the axis's conditioning (rate^2 / (rate^2 + floor^2)): where the rate is near the floor,
    // the regularised 1 / rate turned each millimetre left into a large angle, and the steps ran
    // the arm far past the thigh and back from one frame to the next.
    const float gain = rate * inverse_rate;
    for (int k = 0; k < 2; ++k) {
      glm::vec3 p;
      glm::vec3 g;
      const float d = nearest(glm::angleAxis(angle, axis_local) * upper_local, &p, &g);
      angle += std::max(f.clearance_m - d, 0.0f) * gain * inverse_rate;
    }
    angle = std::clamp(angle, -kMaxAbductionRad, kMaxAbductionRad);
    return glm::normalize(glm::angleAxis(angle, axis_local) * upper_local);
  }
};

// The upper arm's local turned back toward hanging so that it is never more than `cap` from
// straight down (smooth minimum of its angle and the cap, 4 degrees wide: untouched below
// cap - 4 degrees, never above it, no corner). `*turned_back`: by how much (radians).
inline glm::quat limit_angle(const ArmRig& r, const glm::quat& frame_rotation,
                             const glm::quat& upper_local, float cap, float* turned_back) {
  *turned_back = 0.0f;
  if (!(cap > 0.0f)) return upper_local;
  const glm::vec3 dir = glm::normalize(frame_rotation * upper_local * r.elbow_in_upper);
  const glm::vec3 down(0.0f, -1.0f, 0.0f);
  const float angle = std::acos(std::clamp(glm::dot(dir, down), -1.0f, 1.0f));
  const float k = 4.0f * kDegToRad;
  const float h = std::max(k - std::abs(angle - cap), 0.0f) / k;
  const float limited = std::min(angle, cap) - 0.25f * h * h * k;
  const glm::vec3 axis = glm::cross(dir, down);
  const float length = glm::length(axis);
  if (!(angle - limited > 0.0f) || !(length > 1e-6f)) return upper_local;
  *turned_back = angle - limited;
  const glm::vec3 axis_local = glm::conjugate(frame_rotation) * (axis / length);
  return glm::normalize(glm::angleAxis(angle - limited, axis_local) * upper_local);
}

inline glm::quat ref_pose_upper_arm(const ArmRig& r, const ArmFrame& f,
                                    const JointTransform& upper_rest) {
  const glm::quat swung =
      glm::normalize(glm::angleAxis(f.swing_rad, r.swing_axis_local) * f.upper_base);
  float turned_back = 0.0f;
  if (!(f.clearance_m > 0.0f)) {
    return limit_angle(r, f.frame.rotation, swung, f.max_from_hanging_rad, &turned_back);
  }
  const HandAgainstThigh hand{r, f, apply(f.frame, upper_rest.translation)};
  // Away from the thigh by the shortest turn, then back within the limit from hanging. Where
  // the limit brings the hand back to the thigh, the forearm takes it off (pose_lower_arm): a
  // turn about the vertical through the shoulder, which kept the angle from hanging, could not
  // move a hand hanging beside the thigh outward, and its direction (around in front or behind)
  // flipped within a few frames there (3182 deg/s on the Mixamo Soldier's Idle).
  const glm::quat cleared = hand.clear(swung);
  return limit_angle(r, f.frame.rotation, cleared, f.max_from_hanging_rad, &turned_back);
}

inline glm::quat ref_hand_turn_in_lower(const ArmRig& r, const glm::quat& hand_local) {
  if (!r.hand_found) return {1.0f, 0.0f, 0.0f, 0.0f};
  return glm::normalize(r.hand_frame_in_lower * hand_local * glm::conjugate(r.hand_rest_local) *
                        glm::conjugate(r.hand_frame_in_lower));
}

inline glm::quat ref_pose_lower_arm(const ArmRig& r, const ForearmFrame& f,
                                    const JointTransform& lower_rest) {
  if (!(f.clearance_m > 0.0f)) return f.lower_base;
  const glm::vec3 elbow = apply(f.frame, lower_rest.translation);
  const auto lower_at = [&](const glm::quat& local) {
    return ModelTransform{f.frame.rotation * local, elbow, r.lower_scale};
  };
  glm::vec3 on_hand(0.0f);
  glm::vec3 gap(0.0f);
  const float distance = hand_nearest(r, lower_at(f.lower_base), f.hand_turn, f.hip, f.knee,
                                      f.clearance_m, &on_hand, &gap);
  // Rounded as the upper arm's push is, so the forearm starts to move before contact.
  const float deficit = soft_positive(f.clearance_m - distance, 0.25f * f.clearance_m);
  if (!(deficit > 0.0f)) return f.lower_base;
  // Away from the thigh: the gap's direction, leaning (by half the clearance) from the thigh's
  // axis toward the elbow across it, which stays defined when the hand reaches the axis (the
  // elbow never does: the upper arm hangs beside the body).
  const glm::vec3 thigh = f.knee - f.hip;
  const float thigh2 = glm::dot(thigh, thigh);
  glm::vec3 across = elbow - f.hip;
  if (thigh2 > 1e-12f) across -= (glm::dot(across, thigh) / thigh2) * thigh;
  const float across_length = glm::length(across);
  const glm::vec3 away =
      gap + (across_length > 1e-9f ? 0.5f * f.clearance_m / across_length : 0.0f) * across;
  const glm::vec3 lever = on_hand - elbow;
  const float away_length = glm::length(away);
  const float lever_length = glm::length(lever);
  if (!(away_length > 1e-9f) || !(lever_length > 1e-9f)) return f.lower_base;
  const glm::vec3 dir = away / away_length;
  // About lever x away: the hand's nearest point moves straight away, at `rate` m per radian
  // (|lever| sin, >= 0); where the gap runs along the forearm the rate, and with it the angle,
  // fades to 0 (floor), so the axis's direction there does not matter.
  glm::vec3 axis = glm::cross(lever, dir);
  const float axis_length = glm::length(axis);
  if (!(axis_length > 1e-9f)) return f.lower_base;
  axis /= axis_length;
  const float floor = 0.05f * lever_length;
  const float rate = glm::dot(glm::cross(axis, lever), dir);
  const float inverse_rate = rate / (rate * rate + floor * floor);
  const float gain = rate * inverse_rate;
  const glm::vec3 axis_local = glm::conjugate(f.frame.rotation) * axis;
  float angle = deficit * inverse_rate;
  for (int k = 0; k < 2; ++k) {  // two Newton steps, as for the upper arm
    glm::vec3 p;
    glm::vec3 g;
    const float d = hand_nearest(r, lower_at(glm::angleAxis(angle, axis_local) * f.lower_base),
                                 f.hand_turn, f.hip, f.knee, f.clearance_m, &p, &g);
    angle += std::max(f.clearance_m - d, 0.0f) * gain * inverse_rate;
  }
  angle = std::clamp(angle, -kMaxForearmTurnRad, kMaxForearmTurnRad);
  return glm::normalize(glm::angleAxis(angle, axis_local) * f.lower_base);
}

inline float ref_arm_swing_rad(int side, const glm::vec3& left_ankle, const glm::vec3& right_ankle,
                               float pelvis_heading_rad, const MotionSettings& s,
                               float body_height_m) {
  const glm::vec3 forward(std::sin(pelvis_heading_rad), 0.0f, std::cos(pelvis_heading_rad));
  // How far the other foot is ahead of this side's foot.
  const glm::vec3 ahead = side == 0 ? right_ankle - left_ankle : left_ankle - right_ankle;
  const float raw = s.arm_swing_deg_per_bh * glm::dot(ahead, forward) / body_height_m;
  const float limit = s.arm_swing_max_deg;
  if (!(limit > 0.0f)) return 0.0f;
  return limit * std::tanh(raw / limit) * kDegToRad;  // smooth limit, slope 1 at 0
}

inline float smooth_min(float a, float b, float k) {
  if (!(k > 0.0f)) return std::min(a, b);
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - 0.25f * h * h * k;
}

inline glm::quat frame_rotation(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 e1 = glm::normalize(a);
  const glm::vec3 e2 = glm::normalize(b - glm::dot(b, e1) * e1);
  return glm::quat_cast(glm::mat3(e1, e2, glm::cross(e1, e2)));
}

inline JointTransform to_local(const ModelTransform& frame, const ModelTransform& model,
                               const JointTransform& rest) {
  const ModelTransform l = compose(inverse(frame), model);
  return {l.translation, glm::normalize(l.rotation), rest.scale};
}

inline glm::quat layer_rotation(const Character& c, int joint, float t_s) {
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

inline bool reference_pose(const Character& c, const MotionAgent& a,
                           std::span<JointTransform> locals, std::span<ModelTransform> models,
                           PoseReport* report) {
  if (a.plan == nullptr || locals.size() < static_cast<std::size_t>(c.joint_count()) ||
      models.size() < static_cast<std::size_t>(c.joint_count())) {
    return false;
  }
  const MotionSettings& settings = a.settings;
  const float bh = c.rest_height_m;
  const float t =
      std::isfinite(a.time_s) ? std::clamp(a.time_s, 0.0f, a.timeline.duration_s) : 0.0f;

  FootSample feet[2];
  for (int side = 0; side < 2; ++side) {
    feet[side] = sample_foot(c.legs[static_cast<std::size_t>(side)],
                             a.timeline.feet[static_cast<std::size_t>(side)], t, settings, bh);
  }
  const PelvisMotion pm = sample_pelvis(*a.plan, a.timeline, t, settings, bh);
  ModelTransform pelvis = compose(ground_placement(pm.swayed), c.pelvis_in_placement);
  const float rest_height = c.pelvis_in_placement.translation.y;
  const float blend = settings.reach_blend_bh * bh;
  // The nominal height under the plan's smooth schedule, then the exact limits (which the
  // schedule keeps clear of by one blend width, so they change nothing unless it cannot).
  float height = rest_height + pm.height_offset_m;
  if (a.height.count > 0) height = smooth_min(height, schedule_at(a.height, t), blend);
  for (int side = 0; side < 2; ++side) {
    height = smooth_min(
        height,
        pelvis_height_limit(pelvis, c.legs[static_cast<std::size_t>(side)],
                            feet[side].ankle.translation, settings.stance_reach_fraction),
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
    hip_at[side] = apply(pelvis, rig.hip_in_pelvis);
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
  const YawLead lead = sample_yaw_lead(*a.plan, t, pm.trajectory.heading_rad, settings);
  const bool layered = c.layer_frame_count > 0;
  const glm::vec3 up(0.0f, 1.0f, 0.0f);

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
          l.rotation = glm::normalize(glm::conjugate(frame.rotation) * glm::angleAxis(yaw, up) *
                                      frame.rotation * l.rotation);
        } else if (role == JointRole::kUpperArm || role == JointRole::kLowerArm) {
          const int side = j16 == c.arms[0].joints.upper || j16 == c.arms[0].joints.lower ? 0 : 1;
          const auto u = static_cast<std::size_t>(side);
          const ArmRig& arm = c.arms[u];
          const glm::quat hand_turn =
              layered && arm.joints.hand >= 0
                  ? ref_hand_turn_in_lower(arm, layer_rotation(c, arm.joints.hand, t))
                  : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
          if (role == JointRole::kLowerArm) {
            ForearmFrame g;
            g.frame = frame;
            g.lower_base = layered ? l.rotation : a.arm_hang[u].lower_local;
            g.hip = hip_at[side];
            g.knee = knee_at[side];
            g.clearance_m = (settings.thigh_radius_bh + settings.hand_radius_bh) * bh;
            g.hand_turn = hand_turn;
            l.rotation = ref_pose_lower_arm(arm, g, rest);
          } else {
            ArmFrame f;
            f.frame = frame;
            f.upper_base = layered ? l.rotation : a.arm_hang[u].upper_local;
            f.lower_base =
                layered ? layer_rotation(c, arm.joints.lower, t) : a.arm_hang[u].lower_local;
            f.swing_rad =
                ref_arm_swing_rad(side, feet[0].ankle.translation, feet[1].ankle.translation,
                                  pm.trajectory.heading_rad, settings, bh);
            f.hip = hip_at[side];
            f.knee = knee_at[side];
            f.clearance_m = (settings.thigh_radius_bh + settings.hand_radius_bh) * bh;
            f.max_from_hanging_rad = settings.arm_max_from_hanging_deg * kDegToRad;
            f.hand_turn = hand_turn;
            l.rotation = ref_pose_upper_arm(arm, f, rest);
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
        const ModelTransform fk = compose(frame, to_model(rest));
        model = {frame_rotation(knee_at[side] - hip_at[side], hinge_at[side]) *
                     glm::conjugate(rig.thigh_frame),
                 fk.translation, fk.scale};
        break;
      }
      case JointRole::kKnee: {
        const int side = c.leg_of[j];
        const LegRig& rig = c.legs[static_cast<std::size_t>(side)];
        const ModelTransform fk = compose(frame, to_model(rest));
        model = {frame_rotation(ankle_at[side] - knee_at[side], hinge_at[side]) *
                     glm::conjugate(rig.shin_frame),
                 fk.translation, fk.scale};
        break;
      }
      case JointRole::kAnkle: {
        const int side = c.leg_of[j];
        const ModelTransform fk = compose(frame, to_model(rest));
        // Below the shin: where the chain puts it (the target, when reached). Hung elsewhere
        // (IK-style rigs): at the chain's end.
        const bool chained = c.legs[static_cast<std::size_t>(side)].ankle_below_knee;
        model = {feet[side].ankle.rotation, chained ? fk.translation : ankle_at[side], fk.scale};
        break;
      }
    }
    models[j] = model;
    locals[j] = to_local(frame, model, rest);
  }
  if (report != nullptr) report->pelvis_height_m = pelvis.translation.y;
  return true;
}

}  // namespace holostep::test::reference
