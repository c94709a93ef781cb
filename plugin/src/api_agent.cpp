// Agents: a character following a plan; its pose, state and footprints at a time; destroy.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"
#include "plugin/src/pose_output.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/planner/pelvis_curve.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;

namespace {

rt::MotionSettings motion_settings(const holostep_motion_settings* s) {
  rt::MotionSettings m;
  if (s == nullptr) return m;
  require_size(s->size, sizeof(holostep_motion_settings), "settings", "holostep_motion_settings");
  const auto take = [](float v, const char* name, float* to) {
    require_finite(v, name);
    *to = v;
  };
  take(s->swing_height_bh, "settings->swing_height_bh", &m.swing_height_bh);
  take(s->pivot_pitch_deg, "settings->pivot_pitch_deg", &m.pivot_pitch_deg);
  take(s->weight_shift_s, "settings->weight_shift_s", &m.weight_shift_s);
  take(s->sway_fraction, "settings->sway_fraction", &m.sway_fraction);
  take(s->sway_max_bh, "settings->sway_max_bh", &m.sway_max_bh);
  take(s->bob_height_bh, "settings->bob_height_bh", &m.bob_height_bh);
  take(s->stepping_crouch_bh, "settings->stepping_crouch_bh", &m.stepping_crouch_bh);
  take(s->stance_reach_fraction, "settings->stance_reach_fraction", &m.stance_reach_fraction);
  take(s->reach_blend_bh, "settings->reach_blend_bh", &m.reach_blend_bh);
  take(s->min_pelvis_height_fraction, "settings->min_pelvis_height_fraction",
       &m.min_pelvis_height_fraction);
  take(s->soften_start_fraction, "settings->soften_start_fraction", &m.soften_start_fraction);
  take(s->max_reach_fraction, "settings->max_reach_fraction", &m.max_reach_fraction);
  return m;
}

std::size_t joint_count_of(const AgentObject& a) {
  return static_cast<std::size_t>(a.character->character.joint_count());
}

}  // namespace

int holostep_agent_create(const holostep_character* character, const holostep_plan* plan,
                          const holostep_motion_settings* settings, holostep_agent** out) noexcept {
  return guarded("holostep_agent_create", [&] {
    auto c = lookup(character, "character");
    const auto p = lookup(plan, "plan");
    require_pointer(out, "out");
    const rt::MotionSettings m = motion_settings(settings);
    auto object = std::make_shared<AgentObject>();
    object->character = std::move(c);
    object->plan = p->plan;
    const std::string error =
        rt::start_plan(object->character->character, object->plan, m, &object->agent);
    if (!error.empty()) {
      fail(HOLOSTEP_ERROR_CANNOT_ANIMATE,
           "plan: cannot drive " + object->character->source + ": " + error);
    }
    issue<holostep_agent>(std::move(object), out);
  });
}

int holostep_agent_duration(const holostep_agent* agent, float* duration_s) noexcept {
  return guarded("holostep_agent_duration", [&] {
    const auto a = lookup(agent, "agent");
    require_pointer(duration_s, "duration_s");
    *duration_s = a->agent.timeline.duration_s;
  });
}

int holostep_agent_joint_count(const holostep_agent* agent, int32_t* count) noexcept {
  return guarded("holostep_agent_joint_count", [&] {
    const auto a = lookup(agent, "agent");
    require_pointer(count, "count");
    *count = a->character->character.joint_count();
  });
}

int holostep_agent_evaluate(const holostep_agent* agent, float t_s,
                            holostep_joint_transform* locals, float* models,
                            size_t joint_capacity) noexcept {
  return guarded("holostep_agent_evaluate", [&] {
    const auto a = lookup(agent, "agent");
    require_finite(t_s, "t_s");
    require_pose_arrays(locals, models, joint_capacity, joint_count_of(*a));
    evaluate_agent(*a, t_s, locals, models, nullptr);
  });
}

int holostep_agent_state_get(const holostep_agent* agent, float t_s,
                             holostep_agent_state* out) noexcept {
  return guarded("holostep_agent_state_get", [&] {
    const auto a = lookup(agent, "agent");
    require_finite(t_s, "t_s");
    require_pointer(out, "out");
    require_size(out->size, sizeof(holostep_agent_state), "out", "holostep_agent_state");
    // The state is read off the same evaluation that makes the pose, so the two always agree.
    rt::PoseReport report;
    const rt::ModelTransform* models = evaluate_agent_models(*a, t_s, &report);
    const rt::Plan& plan = a->plan;
    const rt::Character& c = a->character->character;
    const float duration = a->agent.timeline.duration_s;
    const float t = std::clamp(t_s, 0.0f, duration);

    holostep_agent_state s{};
    s.size = sizeof(holostep_agent_state);
    s.time_s = t;
    s.duration_s = duration;
    s.finished = t >= duration ? 1 : 0;
    s.swinging_footprint = -1;
    for (int i = 0; i < plan.footprint_count; ++i) {
      const rt::Footprint& f = plan.footprints[static_cast<std::size_t>(i)];
      if (f.land_s <= t) {
        ++s.footprints_landed;
        ++s.feet[static_cast<int>(f.foot)].moves_done;
      } else if (f.lift_s <= t) {
        s.swinging_footprint = i;
      }
    }
    s.pelvis = to_c(rt::evaluate_pelvis(plan.pelvis, t).pose);
    for (int side = 0; side < 2; ++side) {
      const rt::LegRig& rig = c.legs[static_cast<std::size_t>(side)];
      const rt::ModelTransform& ankle = models[rig.joints.ankle];
      // The foot's ground placement (reference point, heading) is the ankle seen back through
      // the rig's fixed ankle-from-placement transform.
      const rt::ModelTransform placement = rt::compose(ankle, rt::inverse(rig.ankle_in_placement));
      const glm::vec2 ground = rt::model_to_ground(placement.translation);
      const glm::vec3 forward = placement.rotation * glm::vec3(0.0f, 0.0f, 1.0f);
      holostep_foot_state& f = s.feet[side];
      f.in_stance = report.stance[static_cast<std::size_t>(side)] ? 1 : 0;
      f.pose = {ground.x, ground.y, std::atan2(forward.x, forward.z)};
      f.ankle_m[0] = ankle.translation.x;
      f.ankle_m[1] = ankle.translation.y;
      f.ankle_m[2] = ankle.translation.z;
    }
    *out = s;
  });
}

int holostep_agent_footprints(const holostep_agent* agent, holostep_footprint* out, size_t capacity,
                              size_t* written) noexcept {
  return guarded("holostep_agent_footprints", [&] {
    const auto a = lookup(agent, "agent");
    const auto n = static_cast<std::size_t>(a->plan.footprint_count);
    require_capacity(out, capacity, n, written, "out");
    for (std::size_t i = 0; i < n; ++i) out[i] = to_c(a->plan.footprints[i]);
  });
}

int holostep_agent_destroy(holostep_agent* agent) noexcept {
  return guarded("holostep_agent_destroy", [&] { release(agent, "agent"); });
}
