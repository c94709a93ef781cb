// The entry points that concern no object: errors, status names, versions, struct defaults.
#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"
#include "plugin/src/plan_codes.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_request.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_settings.h"

using namespace holostep::plugin;

const char* holostep_last_error(void) noexcept { return last_error_slot().c_str(); }

const char* holostep_status_name(int status) noexcept {
  switch (status) {
    case HOLOSTEP_OK:
      return "ok";
    case HOLOSTEP_ERROR_NULL_POINTER:
      return "null_pointer";
    case HOLOSTEP_ERROR_INVALID_HANDLE:
      return "invalid_handle";
    case HOLOSTEP_ERROR_BAD_SIZE:
      return "bad_size";
    case HOLOSTEP_ERROR_NON_FINITE:
      return "non_finite";
    case HOLOSTEP_ERROR_INVALID_ARGUMENT:
      return "invalid_argument";
    case HOLOSTEP_ERROR_BUFFER_TOO_SMALL:
      return "buffer_too_small";
    case HOLOSTEP_ERROR_IO:
      return "io";
    case HOLOSTEP_ERROR_BAD_DATA:
      return "bad_data";
    case HOLOSTEP_ERROR_NOT_FOUND:
      return "not_found";
    case HOLOSTEP_ERROR_CANNOT_ANIMATE:
      return "cannot_animate";
    case HOLOSTEP_ERROR_OUT_OF_MEMORY:
      return "out_of_memory";
    case HOLOSTEP_ERROR_INTERNAL:
      return "internal";
    case HOLOSTEP_PLAN_BAD_REQUEST_JSON:
      return "bad_request_json";
    default:
      break;
  }
  // The planner's own identifiers, so the names cannot drift from runtime/planner.
  if (status > kPlanStatusBase + static_cast<int>(holostep::runtime::PlanStatus::kNoOutput) &&
      status <=
          kPlanStatusBase + static_cast<int>(holostep::runtime::PlanStatus::kStartInObstacle)) {
    return holostep::runtime::to_string(
        static_cast<holostep::runtime::PlanStatus>(status - kPlanStatusBase));
  }
  return "unknown";
}

int holostep_version(uint32_t* abi_version, uint32_t* major, uint32_t* minor,
                     uint32_t* patch) noexcept {
  return guarded("holostep_version", [&] {
    require_pointer(abi_version, "abi_version");
    require_pointer(major, "major");
    require_pointer(minor, "minor");
    require_pointer(patch, "patch");
    *abi_version = HOLOSTEP_ABI_VERSION;
    *major = HOLOSTEP_VERSION_MAJOR;
    *minor = HOLOSTEP_VERSION_MINOR;
    *patch = HOLOSTEP_VERSION_PATCH;
  });
}

int holostep_plan_request_init(holostep_plan_request* request) noexcept {
  return guarded("holostep_plan_request_init", [&] {
    require_pointer(request, "request");
    const holostep::runtime::PlanRequest defaults;
    holostep_plan_request r{};
    r.size = sizeof(holostep_plan_request);
    r.starting_foot = static_cast<int32_t>(defaults.options.starting_foot);
    r.step_count = defaults.options.step_count;
    r.strategy = static_cast<int32_t>(defaults.options.strategy);
    r.placement = static_cast<int32_t>(defaults.options.placement);
    r.subject = defaults.options.subject;
    r.goal_frame = static_cast<int32_t>(defaults.goal_frame);
    r.has_start = 0;
    r.seed = defaults.options.seed;
    r.variability = defaults.options.variability;
    r.body_height_m = defaults.body_height_m;
    r.goal = to_c(defaults.goal);
    // The start the planner takes when has_start is 0 and no model is given (init knows no
    // model; with one, the planner uses the model's median rest gap instead).
    const holostep::runtime::PlannerSettings planner;
    r.start = to_c(holostep::runtime::side_by_side_start(
        holostep::runtime::GroundPose{}, planner.prior_rest_gap_bh * defaults.body_height_m));
    *request = r;
  });
}

int holostep_character_options_init(holostep_character_options* options) noexcept {
  return guarded("holostep_character_options_init", [&] {
    require_pointer(options, "options");
    holostep_character_options o{};
    o.size = sizeof(holostep_character_options);
    *options = o;
  });
}

int holostep_motion_settings_init(holostep_motion_settings* settings) noexcept {
  return guarded("holostep_motion_settings_init", [&] {
    require_pointer(settings, "settings");
    const holostep::runtime::MotionSettings d;
    holostep_motion_settings s{};
    s.size = sizeof(holostep_motion_settings);
    s.swing_height_bh = d.swing_height_bh;
    s.pivot_pitch_deg = d.pivot_pitch_deg;
    s.weight_shift_s = d.weight_shift_s;
    s.sway_fraction = d.sway_fraction;
    s.sway_max_bh = d.sway_max_bh;
    s.bob_height_bh = d.bob_height_bh;
    s.stepping_crouch_bh = d.stepping_crouch_bh;
    s.stance_reach_fraction = d.stance_reach_fraction;
    s.reach_blend_bh = d.reach_blend_bh;
    s.min_pelvis_height_fraction = d.min_pelvis_height_fraction;
    s.soften_start_fraction = d.soften_start_fraction;
    s.max_reach_fraction = d.max_reach_fraction;
    *settings = s;
  });
}

int holostep_live_handle_count(size_t* count) noexcept {
  return guarded("holostep_live_handle_count", [&] {
    require_pointer(count, "count");
    *count = live_handle_count();
  });
}
