// Plans: from a request struct or from holostep.plan/1 JSON, their choices, footprints,
// overrides, pelvis trajectory and JSON; destroy.
#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"
#include "plugin/src/plan_codes.h"
#include "plugin/src/request_from_c.h"
#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;

namespace {

const rt::Plan& plan_of(const std::shared_ptr<const PlanObject>& p) { return p->plan; }

}  // namespace

int holostep_plan_create(const holostep_model* model, const holostep_plan_request* request,
                         holostep_plan** out) noexcept {
  return guarded("holostep_plan_create", [&] {
    std::shared_ptr<const ModelObject> m;
    if (model != nullptr) m = lookup(model, "model");
    require_pointer(request, "request");
    require_pointer(out, "out");
    const rt::PlanRequestSpec spec = request_spec_from_c(*request);
    auto object = std::make_shared<PlanObject>();
    std::string error;
    const rt::PlanResult r = rt::plan_from_spec(spec, m == nullptr ? nullptr : m->model.get(),
                                                rt::PlannerSettings{}, object->plan, error);
    if (!r.ok()) fail(plan_status_code(r.status), error);
    issue<holostep_plan>(std::move(object), out);
  });
}

int holostep_plan_create_among_obstacles(const holostep_model* model,
                                         const holostep_plan_request* request,
                                         const holostep_obstacle* obstacles, size_t obstacle_count,
                                         holostep_plan** out) noexcept {
  return guarded("holostep_plan_create_among_obstacles", [&] {
    std::shared_ptr<const ModelObject> m;
    if (model != nullptr) m = lookup(model, "model");
    require_pointer(request, "request");
    require_pointer(out, "out");
    rt::PlanRequestSpec spec = request_spec_from_c(*request);
    spec.request.obstacles = obstacles_from_c(obstacles, obstacle_count);
    auto object = std::make_shared<PlanObject>();
    std::string error;
    const rt::PlanResult r = rt::plan_from_spec(spec, m == nullptr ? nullptr : m->model.get(),
                                                rt::PlannerSettings{}, object->plan, error);
    if (!r.ok()) fail(plan_status_code(r.status), error);
    issue<holostep_plan>(std::move(object), out);
  });
}

int holostep_plan_from_json(const char* plan_json, holostep_plan** out) noexcept {
  return guarded("holostep_plan_from_json", [&] {
    require_pointer(plan_json, "plan_json");
    require_pointer(out, "out");
    auto object = std::make_shared<PlanObject>();
    const rt::PlanParseResult r = rt::parse_plan_json(plan_json, object->plan);
    if (!r.ok) fail(HOLOSTEP_ERROR_BAD_DATA, "plan_json: " + r.error);
    issue<holostep_plan>(std::move(object), out);
  });
}

int holostep_plan_info_get(const holostep_plan* plan, holostep_plan_info* out) noexcept {
  return guarded("holostep_plan_info_get", [&] {
    const auto p = lookup(plan, "plan");
    require_pointer(out, "out");
    require_size(out->size, sizeof(holostep_plan_info), "out", "holostep_plan_info");
    const rt::Plan& pl = plan_of(p);
    holostep_plan_info info{};
    info.size = sizeof(holostep_plan_info);
    info.starting_foot = static_cast<int32_t>(pl.starting_foot);
    info.step_count = pl.step_count;
    info.strategy = static_cast<int32_t>(pl.strategy);
    info.strategy_from_exemplar = pl.strategy_from_exemplar ? 1 : 0;
    info.extrapolated = pl.extrapolated ? 1 : 0;
    info.model_used = pl.model_used ? 1 : 0;
    info.placement = static_cast<int32_t>(pl.placement);
    info.footprint_count = pl.footprint_count;
    info.override_count = pl.override_count;
    info.p_left = pl.p_left;
    static_assert(HOLOSTEP_MAX_FOOTPRINTS + 1 == rt::kMaxStepCount + 1);
    static_assert(HOLOSTEP_STRATEGY_COUNT == rt::kStrategyCount);
    for (int c = 0; c <= rt::kMaxStepCount; ++c) {
      info.p_step_count[c] = pl.p_step_count[static_cast<std::size_t>(c)];
    }
    for (int s = 0; s < rt::kStrategyCount; ++s) {
      info.p_strategy[s] = pl.p_strategy[static_cast<std::size_t>(s)];
    }
    info.duration_s = pl.duration_s;
    info.body_height_m = pl.body_height_m;
    info.variability = pl.variability;
    info.seed = pl.seed;
    info.start = to_c(pl.start);
    info.final_pose = to_c(pl.final_pose);
    *out = info;
  });
}

int holostep_plan_footprints(const holostep_plan* plan, holostep_footprint* out, size_t capacity,
                             size_t* written) noexcept {
  return guarded("holostep_plan_footprints", [&] {
    const rt::Plan& pl = plan_of(lookup(plan, "plan"));
    const auto n = static_cast<std::size_t>(pl.footprint_count);
    require_capacity(out, capacity, n, written, "out");
    for (std::size_t i = 0; i < n; ++i) out[i] = to_c(pl.footprints[i]);
  });
}

int holostep_plan_overrides(const holostep_plan* plan, holostep_plan_override* out, size_t capacity,
                            size_t* written) noexcept {
  return guarded("holostep_plan_overrides", [&] {
    const rt::Plan& pl = plan_of(lookup(plan, "plan"));
    const auto n = static_cast<std::size_t>(pl.override_count);
    require_capacity(out, capacity, n, written, "out");
    for (std::size_t i = 0; i < n; ++i) {
      const rt::OverrideNote& o = pl.overrides[i];
      out[i] = {static_cast<int32_t>(o.what), o.requested, o.used, o.limit};
    }
  });
}

int holostep_plan_pelvis_at(const holostep_plan* plan, float t_s,
                            holostep_ground_pose* out) noexcept {
  return guarded("holostep_plan_pelvis_at", [&] {
    const auto p = lookup(plan, "plan");
    require_finite(t_s, "t_s");
    require_pointer(out, "out");
    *out = to_c(rt::evaluate_pelvis(p->plan.pelvis, t_s).pose);
  });
}

int holostep_plan_to_json(const holostep_plan* plan, char* out, size_t out_size,
                          size_t* written) noexcept {
  return guarded("holostep_plan_to_json", [&] {
    const auto p = lookup(plan, "plan");
    write_text(rt::plan_to_json(p->plan), out, out_size, written);
  });
}

int holostep_plan_destroy(holostep_plan* plan) noexcept {
  return guarded("holostep_plan_destroy", [&] { release(plan, "plan"); });
}
