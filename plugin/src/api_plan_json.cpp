// holostep_plan_json: request JSON in, the bytes `holostep plan` prints out, through the one
// function the CLI uses too (runtime::plan_json_for_request).
#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/plan_codes.h"
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_service.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;

namespace {

void plan_json(const rt::SteppingModel* model, const char* request_json, char* out, size_t out_size,
               size_t* written) {
  require_pointer(request_json, "request_json");
  require_pointer(written, "written");
  if (out == nullptr && out_size > 0) {
    fail(HOLOSTEP_ERROR_NULL_POINTER, "out: NULL with out_size " + std::to_string(out_size));
  }
  *written = 0;
  if (out_size > 0) out[0] = '\0';
  const rt::JsonPlanOutcome r = rt::plan_json_for_request(request_json, model);
  if (!r.ok) {
    fail(r.status == rt::PlanStatus::kOk ? HOLOSTEP_PLAN_BAD_REQUEST_JSON
                                         : plan_status_code(r.status),
         r.error);
  }
  write_text(r.json, out, out_size, written);
}

}  // namespace

int holostep_plan_json(const char* request_json, char* out, size_t out_size,
                       size_t* written) noexcept {
  return guarded("holostep_plan_json", [&] {
    const rt::ModelResult<rt::ModelPtr> model = rt::load_default_model();
    if (!model.ok()) {
      fail(HOLOSTEP_ERROR_INTERNAL, "the built-in model: " + model.error().message());
    }
    plan_json(model.value().get(), request_json, out, out_size, written);
  });
}

int holostep_model_plan_json(const holostep_model* model, const char* request_json, char* out,
                             size_t out_size, size_t* written) noexcept {
  return guarded("holostep_model_plan_json", [&] {
    std::shared_ptr<const ModelObject> m;
    if (model != nullptr) m = lookup(model, "model");
    plan_json(m == nullptr ? nullptr : m->model.get(), request_json, out, out_size, written);
  });
}
