#include "runtime/motion/arm_pose.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
// Most a thigh may push the arm aside: a hand that would need more is left where it is (a plan
// whose thigh reaches that far is not one a person stands in).
constexpr float kMaxAbductionRad = 35.0f * kDegToRad;
// Most the forearm turns about the elbow to take the hand off the thigh (the same reasoning).
constexpr float kMaxForearmTurnRad = 35.0f * kDegToRad;

// The shortest rotation taking direction a to direction b (both non-zero).
glm::quat arc(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 u = glm::normalize(a);
  const glm::vec3 v = glm::normalize(b);
  const float d = glm::dot(u, v);
  if (d < -0.999999f) {  // opposite: half a turn about any axis across them
    glm::vec3 axis = glm::cross(glm::vec3(1.0f, 0.0f, 0.0f), u);
    if (glm::length(axis) < 1e-3f) axis = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), u);
    return glm::angleAxis(3.14159265358979323846f, glm::normalize(axis));
  }
  const glm::vec3 c = glm::cross(u, v);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

glm::quat frame_rotation_of(const Character& c, int joint) {
  const int p = c.parents[static_cast<std::size_t>(joint)];
  const ModelTransform& o = c.parent_offsets[static_cast<std::size_t>(joint)];
  return p < 0 ? o.rotation : c.rest_models[static_cast<std::size_t>(p)].rotation * o.rotation;
}

bool descends(const Character& c, int joint, int ancestor) {
  for (int j = c.parents[static_cast<std::size_t>(joint)]; j >= 0;
       j = c.parents[static_cast<std::size_t>(j)]) {
    if (j == ancestor) return true;
  }
  return false;
}

// Closest points of segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection 5.1.9).
void closest_points(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& q0,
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
float soft_positive(float x, float w) {
  if (x <= -w) return 0.0f;
  if (x >= w) return x;
  return (x + w) * (x + w) / (4.0f * w);
}

}  // namespace

void build_arm_rig(const Character& c, int side, const ArmJoints& joints, ArmRig* rig) {
  ArmRig r;
  r.joints = joints;
  const int n = c.joint_count();
  const auto valid = [n](int j) { return j >= 0 && j < n; };
  if (!valid(joints.upper) || !valid(joints.lower) || !descends(c, joints.lower, joints.upper)) {
    *rig = r;
    return;
  }
  const auto model = [&c](int j) -> const ModelTransform& {
    return c.rest_models[static_cast<std::size_t>(j)];
  };
  r.shoulder_rest = model(joints.upper).translation;
  r.elbow_rest = model(joints.lower).translation;
  const float upper_length = glm::length(r.elbow_rest - r.shoulder_rest);
  if (!(upper_length > 1e-4f * c.rest_height_m)) {
    *rig = r;
    return;
  }
  const bool hand = valid(joints.hand) && descends(c, joints.hand, joints.lower);
  r.wrist_rest = hand ? model(joints.hand).translation
                      : r.elbow_rest + 0.9f * (r.elbow_rest - r.shoulder_rest);
  if (!(glm::length(r.wrist_rest - r.elbow_rest) > 1e-4f * c.rest_height_m)) {
    r.wrist_rest = r.elbow_rest + 0.9f * (r.elbow_rest - r.shoulder_rest);
  }
  // The end of the hand: its farthest descendant (a fingertip), else a hand's length (0.1 body
  // heights) on along the forearm.
  glm::vec3 tip =
      r.wrist_rest + 0.1f * c.rest_height_m * glm::normalize(r.wrist_rest - r.elbow_rest);
  // The hand's breadth: the descendant farthest from the wrist -> tip line (a flat T-pose hand's
  // thumb ends up toward the thigh once the arm hangs: 6 to 9 cm off that line on Mixamo hands)
  // and the farthest on the other side. The hand is the three segments from the wrist.
  glm::vec3 thumb = tip;
  glm::vec3 edge = tip;
  int thumb_joint_found = -1;
  if (hand) {
    float far = 0.0f;
    for (int j = 0; j < n; ++j) {
      if (!descends(c, j, joints.hand)) continue;
      const float d = glm::length(model(j).translation - r.wrist_rest);
      if (d > far) {
        far = d;
        tip = model(j).translation;
        r.tip_joint = j;
      }
    }
    const glm::vec3 along = tip - r.wrist_rest;
    const float length2 = glm::dot(along, along);
    const auto offset = [&](int j) {
      const glm::vec3 p = model(j).translation - r.wrist_rest;
      return p - (length2 > 0.0f ? glm::dot(p, along) / length2 : 0.0f) * along;
    };
    float off = 0.0f;
    int thumb_joint = -1;
    for (int j = 0; j < n; ++j) {
      if (!descends(c, j, joints.hand) || !(glm::length(offset(j)) > off)) continue;
      off = glm::length(offset(j));
      thumb = model(j).translation;
      thumb_joint = j;
    }
    thumb_joint_found = thumb_joint;
    // And the other edge of the palm: the farthest off the line on the far side from the thumb
    // (a flat hand's little finger).
    off = 0.0f;
    for (int j = 0; thumb_joint >= 0 && j < n; ++j) {
      if (!descends(c, j, joints.hand)) continue;
      const glm::vec3 o = offset(j);
      const float d = -glm::dot(o, glm::normalize(offset(thumb_joint)));
      if (d > off) {
        off = d;
        edge = model(j).translation;
        r.edge_joint = j;
      }
    }
  }
  r.forward = {std::sin(c.rest_facing_rad), 0.0f, std::cos(c.rest_facing_rad)};
  r.right = glm::cross(r.forward, glm::vec3(0.0f, 1.0f, 0.0f));
  r.outward = side == 0 ? -r.right : r.right;
  r.upper_frame_rest = frame_rotation_of(c, joints.upper);
  r.lower_frame_rest = frame_rotation_of(c, joints.lower);
  r.upper_model_rest = model(joints.upper).rotation;
  r.lower_model_rest = model(joints.lower).rotation;
  r.upper_scale = model(joints.upper).scale;
  r.lower_scale = model(joints.lower).scale;
  // Abduction turns about the forward axis; for the left arm (+outward = -right) that is
  // +forward, for the right arm -forward.
  const glm::vec3 abduction_axis = side == 0 ? r.forward : -r.forward;
  r.swing_axis_local = glm::conjugate(r.upper_frame_rest) * r.right;
  r.abduction_axis_local = glm::conjugate(r.upper_frame_rest) * abduction_axis;
  const ModelTransform to_upper = inverse(model(joints.upper));
  const ModelTransform to_lower = inverse(model(joints.lower));
  r.lower_frame_in_upper = glm::conjugate(r.upper_model_rest) * r.lower_frame_rest;
  r.elbow_in_upper = apply(to_upper, r.elbow_rest);
  r.wrist_in_lower = apply(to_lower, r.wrist_rest);
  r.tip_in_lower = apply(to_lower, tip);
  r.tip_rest = tip;
  r.thumb_joint = thumb_joint_found;
  r.thumb_in_lower = apply(to_lower, thumb);
  r.thumb_rest = thumb;
  r.edge_in_lower = apply(to_lower, edge);
  r.edge_rest = edge;
  r.hand_reach_in_lower = std::max({glm::length(r.tip_in_lower - r.wrist_in_lower),
                                    glm::length(r.thumb_in_lower - r.wrist_in_lower),
                                    glm::length(r.edge_in_lower - r.wrist_in_lower)});
  if (hand) {
    const glm::quat hand_frame = frame_rotation_of(c, joints.hand);
    r.hand_frame_in_lower = glm::conjugate(r.lower_model_rest) * hand_frame;
    r.hand_rest_local = glm::normalize(glm::conjugate(hand_frame) * model(joints.hand).rotation);
    r.hand_found = true;
  }
  const LegJoints& leg = c.legs[static_cast<std::size_t>(side)].joints;
  r.hip_rest = model(leg.hip).translation;
  r.knee_rest = model(leg.knee).translation;
  r.posed = true;
  *rig = r;
}

void curl_hand_from_layer(const Character& c, ArmRig* rig) {
  ArmRig& r = *rig;
  const int frames = c.layer_frame_count;
  if (!r.posed || !r.hand_found || frames <= 0) return;
  const auto n = static_cast<std::size_t>(c.joint_count());
  const ModelTransform to_lower = inverse(c.rest_models[static_cast<std::size_t>(r.joints.lower)]);
  // Where joint `j` is with the joints between the hand and it at the layer's frame `k` (the
  // hand itself and everything above it at rest), in the forearm joint's frame.
  constexpr int kMaxChain = 32;  // joints from the hand to a finger's end (5 on Mixamo hands)
  const auto curled = [&](int j, int k, glm::vec3* at) {
    std::array<int, kMaxChain> chain{};
    int count = 0;
    int i = j;
    for (; i >= 0 && i != r.joints.hand && count < kMaxChain;
         i = c.parents[static_cast<std::size_t>(i)]) {
      chain[static_cast<std::size_t>(count++)] = i;
    }
    if (i != r.joints.hand) return false;  // a longer chain: left at rest
    ModelTransform m = c.rest_models[static_cast<std::size_t>(r.joints.hand)];
    for (int q = count - 1; q >= 0; --q) {
      const auto u = static_cast<std::size_t>(chain[static_cast<std::size_t>(q)]);
      JointTransform l = c.rest_locals[u];
      l.rotation = c.layer_rotations[static_cast<std::size_t>(k) * n + u];
      m = compose(compose(m, c.parent_offsets[u]), to_model(l));
    }
    *at = apply(to_lower, m.translation);
    return true;
  };
  // The clip's mean over its frames (an idle's fingers barely move).
  const auto mean = [&](int j, const glm::vec3& rest) {
    if (j < 0) return rest;
    glm::vec3 sum(0.0f);
    for (int k = 0; k < frames; ++k) {
      glm::vec3 at;
      if (!curled(j, k, &at)) return rest;
      sum += at;
    }
    return sum / static_cast<float>(frames);
  };
  r.tip_in_lower = mean(r.tip_joint, r.tip_in_lower);
  r.thumb_in_lower = mean(r.thumb_joint, r.thumb_in_lower);
  r.edge_in_lower = mean(r.edge_joint, r.edge_in_lower);
  r.hand_reach_in_lower = std::max({glm::length(r.tip_in_lower - r.wrist_in_lower),
                                    glm::length(r.thumb_in_lower - r.wrist_in_lower),
                                    glm::length(r.edge_in_lower - r.wrist_in_lower)});
}

namespace {

// The hanging rotations (model space, about the shoulder and the elbow) for an abduction.
struct HangRotations {
  glm::quat upper{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat lower{1.0f, 0.0f, 0.0f, 0.0f};
};

HangRotations hang_rotations(const ArmRig& r, const MotionSettings& s, float abduction_rad) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const bool left = glm::dot(r.outward, r.right) < 0.0f;
  const glm::vec3 abduction_axis = left ? r.forward : -r.forward;
  // Straight down, out by the abduction, then forward by arm_forward_deg.
  const glm::vec3 upper_dir = glm::angleAxis(s.arm_forward_deg * kDegToRad, r.right) *
                              (glm::angleAxis(abduction_rad, abduction_axis) * -up);
  HangRotations h;
  h.upper = arc(r.elbow_rest - r.shoulder_rest, upper_dir);
  // The forearm: the upper arm's direction turned toward the front by the elbow's flexion.
  glm::vec3 hinge = glm::cross(upper_dir, r.forward);
  hinge = glm::length(hinge) > 1e-6f ? glm::normalize(hinge) : r.right;
  const glm::vec3 lower_dir = glm::angleAxis(s.elbow_flexion_deg * kDegToRad, hinge) * upper_dir;
  h.lower = arc(h.upper * (r.wrist_rest - r.elbow_rest), lower_dir) * h.upper;
  return h;
}

// Distance of the hanging hand (wrist -> end) from the rest thigh's axis.
float hang_clearance(const ArmRig& r, const HangRotations& h) {
  const glm::vec3 elbow = r.shoulder_rest + h.upper * (r.elbow_rest - r.shoulder_rest);
  const glm::vec3 wrist = elbow + h.lower * (r.wrist_rest - r.elbow_rest);
  float nearest = 1e30f;
  for (const glm::vec3& end : {r.tip_rest, r.thumb_rest, r.edge_rest}) {
    glm::vec3 on_hand;
    glm::vec3 on_thigh;
    closest_points(wrist, elbow + h.lower * (end - r.elbow_rest), r.hip_rest, r.knee_rest, &on_hand,
                   &on_thigh);
    nearest = std::min(nearest, glm::length(on_hand - on_thigh));
  }
  return nearest;
}

}  // namespace

ArmHang hang_arm(const ArmRig& r, const MotionSettings& s, float body_height_m) {
  ArmHang out;
  if (!r.posed) return out;
  float abduction = s.arm_abduction_deg * kDegToRad;
  HangRotations h = hang_rotations(r, s, abduction);
  // A standing hand keeps the clearance with room to spare (a quarter more), so that the
  // per-frame push only answers the thighs' motion: wider hips or a narrower chest than a
  // person's (the Quaternius robot) get a wider hang, found by bisection.
  const float wanted = 1.15f * (s.thigh_radius_bh + s.hand_radius_bh) * body_height_m;
  if (wanted > 0.0f && hang_clearance(r, h) < wanted) {
    float lo = abduction;
    float hi = abduction + kMaxAbductionRad;
    if (hang_clearance(r, hang_rotations(r, s, hi)) < wanted) {
      abduction = hi;
    } else {
      for (int k = 0; k < 24; ++k) {
        const float mid = 0.5f * (lo + hi);
        (hang_clearance(r, hang_rotations(r, s, mid)) < wanted ? lo : hi) = mid;
      }
      abduction = hi;
    }
    h = hang_rotations(r, s, abduction);
  }
  // Locals: the upper arm's in its (rest) parent frame; the forearm's in its frame carried by
  // the upper arm's turn (the chain between the two is rigid).
  out.upper_local =
      glm::normalize(glm::conjugate(r.upper_frame_rest) * h.upper * r.upper_model_rest);
  out.lower_local =
      glm::normalize(glm::conjugate(h.upper * r.lower_frame_rest) * h.lower * r.lower_model_rest);
  return out;
}

namespace {

// The hand's nearest point to the thigh's axis hip -> knee (on its three segments from the
// wrist) with the forearm's model `lower`, the gap between them, and their distance. Far from
// the thigh (most frames) the hand's bounding sphere about the wrist settles it without the
// three segment tests (every hand point is within the reach of the wrist): the bound is
// returned, on_hand and gap untouched.
float hand_nearest(const ArmRig& r, const ModelTransform& lower, const glm::quat& hand_turn,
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
glm::quat limit_angle(const ArmRig& r, const glm::quat& frame_rotation,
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

}  // namespace

glm::quat pose_upper_arm(const ArmRig& r, const ArmFrame& f, const JointTransform& upper_rest) {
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

glm::quat hand_turn_in_lower(const ArmRig& r, const glm::quat& hand_local) {
  if (!r.hand_found) return {1.0f, 0.0f, 0.0f, 0.0f};
  return glm::normalize(r.hand_frame_in_lower * hand_local * glm::conjugate(r.hand_rest_local) *
                        glm::conjugate(r.hand_frame_in_lower));
}

glm::quat pose_lower_arm(const ArmRig& r, const ForearmFrame& f, const JointTransform& lower_rest) {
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

float arm_swing_rad(int side, const glm::vec3& left_ankle, const glm::vec3& right_ankle,
                    float pelvis_heading_rad, const MotionSettings& s, float body_height_m) {
  const glm::vec3 forward(std::sin(pelvis_heading_rad), 0.0f, std::cos(pelvis_heading_rad));
  // How far the other foot is ahead of this side's foot.
  const glm::vec3 ahead = side == 0 ? right_ankle - left_ankle : left_ankle - right_ankle;
  const float raw = s.arm_swing_deg_per_bh * glm::dot(ahead, forward) / body_height_m;
  const float limit = s.arm_swing_max_deg;
  if (!(limit > 0.0f)) return 0.0f;
  return limit * std::tanh(raw / limit) * kDegToRad;  // smooth limit, slope 1 at 0
}

}  // namespace holostep::runtime
