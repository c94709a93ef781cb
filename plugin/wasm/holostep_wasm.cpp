// The module's state and its C entry points (holostep_wasm.h): the same library calls as
// `holostep plan --request` (plan_json_for_request) and `holostep animate` (build_character,
// start_plan, EvaluatePoseJob), nothing of its own.
#include "plugin/wasm/holostep_wasm.h"

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "plugin/wasm/skeleton_json.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"

namespace {

using namespace holostep::runtime;

constexpr int kLocalFloats = 10;  // translation 3, rotation 4, scale 3
constexpr int kModelFloats = 8;   // rotation 4, translation 3, scale 1

struct Module {
  ModelPtr model;  // null until the first plan loads the default
  std::string plan_text;
  std::string error;
  bool has_character = false;
  Character character;
  Plan plan;  // the plan being shown (the agent points at it)
  bool has_plan = false;
  MotionAgent agent;
  std::vector<JointTransform> locals;
  std::vector<ModelTransform> models;
  std::vector<float> local_floats;
  std::vector<float> model_floats;
};

Module& module() {
  static Module* m = new Module();  // never destroyed: the page calls until it closes
  return *m;
}

bool fail(const std::string& why) {
  module().error = why;
  return false;
}

bool ensure_model() {
  Module& m = module();
  if (m.model) return true;
  auto loaded = load_default_model();
  if (!loaded.ok()) return fail("the built-in model does not load: " + loaded.error().message());
  m.model = loaded.value();
  return true;
}

}  // namespace

extern "C" {

const char* holostep_wasm_plan(const char* request_json) {
  Module& m = module();
  if (request_json == nullptr) {
    fail("no request given");
    return nullptr;
  }
  if (!ensure_model()) return nullptr;
  try {
    JsonPlanOutcome out = plan_json_for_request(request_json, m.model.get());
    if (!out.ok) {
      fail(out.error);
      return nullptr;
    }
    m.plan_text = std::move(out.json);
  } catch (const std::exception& e) {  // only an allocation failure can throw here
    fail(std::string("planning failed: ") + e.what());
    return nullptr;
  }
  m.error.clear();
  return m.plan_text.c_str();
}

const char* holostep_wasm_error(void) { return module().error.c_str(); }

int holostep_wasm_set_model(const char* model_json) {
  if (model_json == nullptr) return fail("no model given");
  auto loaded = load_model_buffer(model_json, "the model");
  if (!loaded.ok()) return fail(loaded.error().message());
  module().model = loaded.value();
  module().error.clear();
  return 1;
}

int holostep_wasm_set_character(const char* skeleton_json) {
  Module& m = module();
  if (skeleton_json == nullptr) return fail("no character given");
  RawCharacter raw;
  SkeletonPlacement placement;
  const SkeletonJsonResult parsed = parse_skeleton_json(skeleton_json, &raw, &placement);
  if (!parsed.ok) return fail("the character: " + parsed.error);
  Character built;
  const std::string err = build_character(raw, &built);
  if (!err.empty()) return fail("the character cannot be driven: " + err);
  m.character = std::move(built);
  const auto n = static_cast<std::size_t>(m.character.joint_count());
  m.locals.assign(n, JointTransform{});
  m.models.assign(n, ModelTransform{});
  m.local_floats.assign(n * kLocalFloats, 0.0f);
  m.model_floats.assign(n * kModelFloats, 0.0f);
  m.has_character = true;
  m.has_plan = false;  // a plan is checked against its character: start it again
  m.error.clear();
  return 1;
}

int holostep_wasm_joint_count(void) {
  return module().has_character ? module().character.joint_count() : 0;
}

int holostep_wasm_start_plan(const char* plan_json) {
  Module& m = module();
  if (plan_json == nullptr) return fail("no plan given");
  if (!m.has_character) return fail("no character: call holostep_wasm_set_character first");
  auto plan = std::make_unique<Plan>();
  const PlanParseResult parsed = parse_plan_json(plan_json, *plan);
  if (!parsed.ok) return fail("the plan: " + parsed.error);
  MotionAgent agent;
  const std::string err = start_plan(m.character, *plan, MotionSettings{}, &agent);
  if (!err.empty()) return fail("the plan cannot be animated: " + err);
  m.plan = *plan;
  agent.plan = &m.plan;  // the agent points at the plan it follows: the module's copy
  m.agent = agent;
  m.has_plan = true;
  m.error.clear();
  return 1;
}

float holostep_wasm_duration(void) { return module().has_plan ? module().plan.duration_s : 0.0f; }

const float* holostep_wasm_pose(float t) {
  Module& m = module();
  if (!m.has_character || !m.has_plan) {
    fail("no character or no plan to pose");
    return nullptr;
  }
  m.agent.time_s = t;
  EvaluatePoseJob job;
  job.character = &m.character;
  job.agent = &m.agent;
  job.locals = m.locals;
  job.models = m.models;
  if (!job.Run()) {
    fail("the pose evaluation refused its inputs");
    return nullptr;
  }
  float* out = m.local_floats.data();
  for (const JointTransform& l : m.locals) {
    const float v[kLocalFloats] = {l.translation.x, l.translation.y, l.translation.z, l.rotation.x,
                                   l.rotation.y,    l.rotation.z,    l.rotation.w,    l.scale.x,
                                   l.scale.y,       l.scale.z};
    for (const float f : v) *out++ = f;
  }
  float* mo = m.model_floats.data();
  for (const ModelTransform& x : m.models) {
    const float v[kModelFloats] = {x.rotation.x,    x.rotation.y,    x.rotation.z,    x.rotation.w,
                                   x.translation.x, x.translation.y, x.translation.z, x.scale};
    for (const float f : v) *mo++ = f;
  }
  return m.local_floats.data();
}

const float* holostep_wasm_models(void) {
  return module().has_plan ? module().model_floats.data() : nullptr;
}

}  // extern "C"
