// The C++ side of the client tests: what samples/c_api and the Python client must print, computed
// through the runtime directly (no plugin): plan with the built-in model, animate the built-in
// mannequin, both ankles' model-space positions at eleven times of the plan.
//
//   holostep_plugin_reference [DX_M DY_M GAMMA_DEG [auto|left|right]]   -> "pose T LX LY LZ RX RY
//   RZ"
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/mannequin.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/evaluate_pose.h"
#include "runtime/planner/plan_service.h"

namespace rt = holostep::runtime;

int main(int argc, char** argv) {
  if (argc != 1 && argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: holostep_plugin_reference [DX_M DY_M GAMMA_DEG [FOOT]]\n");
    return 2;
  }
  double dx = 0.3, dy = 0.2, gamma_deg = 90.0;
  std::string foot = "auto";
  if (argc >= 4) {
    dx = std::atof(argv[1]);
    dy = std::atof(argv[2]);
    gamma_deg = std::atof(argv[3]);
  }
  if (argc == 5) foot = argv[4];

  const rt::ModelResult<rt::ModelPtr> model = rt::load_default_model();
  if (!model.ok()) {
    std::fprintf(stderr, "%s\n", model.error().message().c_str());
    return 1;
  }
  rt::PlanRequestSpec spec;
  spec.request.goal.position = {static_cast<float>(dx), static_cast<float>(dy)};
  spec.request.goal.heading_rad = static_cast<float>(gamma_deg * (3.14159265358979323846 / 180.0));
  spec.request.options.starting_foot = foot == "left"    ? rt::FootOption::kLeft
                                       : foot == "right" ? rt::FootOption::kRight
                                                         : rt::FootOption::kAuto;
  rt::Plan plan;
  std::string error;
  if (!rt::plan_from_spec(spec, model.value().get(), rt::PlannerSettings{}, plan, error).ok()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  rt::gltf::LoadResult loaded =
      rt::gltf::load_character_model(rt::gltf::make_mannequin(), "mannequin", {});
  if (loaded.file == nullptr) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 1;
  }
  const rt::Character& character = loaded.file->character;
  rt::MotionAgent agent;
  error = rt::start_plan(character, plan, rt::MotionSettings{}, &agent);
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const auto n = static_cast<std::size_t>(character.joint_count());
  std::vector<rt::JointTransform> locals(n);
  std::vector<rt::ModelTransform> models(n);
  const float duration = agent.timeline.duration_s;
  for (int k = 0; k <= 10; ++k) {
    agent.time_s = duration * static_cast<float>(k) / 10.0f;
    rt::EvaluatePoseJob job;
    job.character = &character;
    job.agent = &agent;
    job.locals = locals;
    job.models = models;
    if (!job.Run()) {
      std::fprintf(stderr, "the pose evaluation failed\n");
      return 1;
    }
    const glm::vec3 l =
        models[static_cast<std::size_t>(character.legs[0].joints.ankle)].translation;
    const glm::vec3 r =
        models[static_cast<std::size_t>(character.legs[1].joints.ankle)].translation;
    std::printf("pose %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", agent.time_s, l.x, l.y, l.z, r.x, r.y,
                r.z);
  }
  return 0;
}
