// `holostep step --to DX,DY,GAMMA_DEG [--then [T:]DX,DY,GAMMA_DEG ...] [the plan options]
// [--character F.glb] --out OUT.glb [--plan-out PLAN.json]`: plans the repositioning (the planner
// of `holostep plan`, with the character's own rest height as the body height unless
// --body-height) and animates it on the character in one go (docs/motion.md). Each --then is a
// new goal (start pelvis frame) given at T seconds from the start (a re-target), or without T
// queued after the previous goal's last touch-down (docs/planner.md, "Re-targeting and
// chaining"); the plan written is the one executed. Exit status 2 on a bad request, character
// or plan (nothing written), 1 when an output cannot be written.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/atomic_file.h"
#include "samples/cli/animate_output.h"
#include "samples/cli/commands.h"
#include "samples/cli/obstacles_file.h"

#if __has_include("runtime/planner/plan_service.h") && __has_include("runtime/planner/plan_json.h")
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "runtime/planner/retarget_plan.h"
#define HOLOSTEP_HAVE_PLANNER 1
#endif

namespace holostep::cli {
namespace {

struct StepArgs {
  std::string to;
  std::string plan_out;
  std::string model;
  bool no_model = false;
  double body_height_m = 0.0;  // 0: the character's rest height
  std::string foot = "auto";
  std::string steps = "auto";
  std::string strategy = "auto";
  std::string placement = "auto";
  std::string subject;
  std::uint64_t seed = 0;
  double variability = 0.0;
  std::string obstacles;          // holostep.obstacles/1 file
  std::vector<std::string> then;  // "[T:]DX,DY,GAMMA_DEG", in order
  AnimateOutputArgs output;
};

// One --then: a goal in the start pelvis frame, given at `at_s` or queued.
struct ThenGoal {
  bool queued = true;
  double at_s = 0.0;
  double to[3] = {0.0, 0.0, 0.0};
};

// "DX,DY,GAMMA" -> three numbers, or false.
bool parse_triple(const std::string& text, double out[3]) {
  std::stringstream in(text);
  std::string part;
  int k = 0;
  while (std::getline(in, part, ',')) {
    if (k == 3 || part.empty()) return false;
    errno = 0;
    char* end = nullptr;
    out[k] = std::strtod(part.c_str(), &end);
    if (errno != 0 || end != part.c_str() + part.size()) return false;
    ++k;
  }
  return k == 3;
}

// "T:DX,DY,GAMMA" or "DX,DY,GAMMA" -> a goal, or the reason it is not one (naming --then[i]).
std::string parse_then(const std::string& text, int i, double previous_s, ThenGoal& out) {
  const std::string name = "--then[" + std::to_string(i) + "] '" + text + "'";
  std::string goal = text;
  const std::size_t colon = text.find(':');
  if (colon != std::string::npos) {
    const std::string t = text.substr(0, colon);
    errno = 0;
    char* end = nullptr;
    out.at_s = std::strtod(t.c_str(), &end);
    if (t.empty() || errno != 0 || end != t.c_str() + t.size() || !std::isfinite(out.at_s) ||
        out.at_s < 0.0) {
      return name + ": the time T is not a number of seconds >= 0";
    }
    if (out.at_s < previous_s) {
      return name + ": the time T is earlier than the previous --then's";
    }
    out.queued = false;
    goal = text.substr(colon + 1);
  }
  if (!parse_triple(goal, out.to)) return name + ": the goal is not DX_M,DY_M,GAMMA_DEG";
  return "";
}

int run_step(const StepArgs& args) {
  double to[3];
  if (!parse_triple(args.to, to)) {
    std::cerr << "holostep step: --to '" << args.to << "' is not DX_M,DY_M,GAMMA_DEG\n";
    return 2;
  }
  std::vector<ThenGoal> thens(args.then.size());
  double previous_s = 0.0;
  for (std::size_t i = 0; i < args.then.size(); ++i) {
    const std::string bad = parse_then(args.then[i], static_cast<int>(i), previous_s, thens[i]);
    if (!bad.empty()) {
      std::cerr << "holostep step: " << bad << "\n";
      return 2;
    }
    if (!thens[i].queued) previous_s = thens[i].at_s;
  }
  runtime::gltf::LoadResult loaded;
  const std::string err = load_for_animation(args.output, &loaded);
  if (!err.empty()) {
    std::cerr << "holostep step: " << err << "\n";
    return 2;
  }
#ifdef HOLOSTEP_HAVE_PLANNER
  nlohmann::json req;
  req["to"] = {to[0], to[1], to[2]};
  req["body_height_m"] =
      args.body_height_m > 0.0 ? args.body_height_m : loaded.file->character.rest_height_m;
  req["foot"] = args.foot;
  if (args.steps == "auto") {
    req["steps"] = "auto";
  } else {
    char* end = nullptr;
    const long n = std::strtol(args.steps.c_str(), &end, 10);
    if (end != args.steps.c_str() + args.steps.size() || args.steps.empty()) {
      std::cerr << "holostep step: --steps '" << args.steps << "' is not auto or a count\n";
      return 2;
    }
    req["steps"] = n;
  }
  req["strategy"] = args.strategy;
  req["placement"] = args.placement;
  req["seed"] = args.seed;
  req["variability"] = args.variability;
  if (!args.subject.empty()) req["subject"] = args.subject;
  if (!args.obstacles.empty()) {
    std::string error;
    nlohmann::json items;
    if (!read_obstacles_file(args.obstacles, items, error)) {
      std::cerr << "holostep step: " << error << "\n";
      return 2;
    }
    req["obstacles"] = items;
  }
  runtime::ModelPtr model;
  if (!args.no_model) {
    auto m =
        args.model.empty() ? runtime::load_default_model() : runtime::load_model_file(args.model);
    if (!m.ok()) {
      std::cerr << "holostep step: " << m.error().message() << "\n";
      return 2;
    }
    model = std::move(m.value());
  }
  // Not UTF-8 (an option's bytes): U+FFFD, so the request parser names the field.
  const runtime::JsonPlanOutcome planned = runtime::plan_json_for_request(
      req.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), model.get());
  if (!planned.ok) {
    std::cerr << "holostep step: " << planned.error << "\n";
    return 2;
  }
  auto plan = std::make_unique<runtime::Plan>();
  const runtime::PlanParseResult parsed = runtime::parse_plan_json(planned.json, *plan);
  if (!parsed.ok) {
    std::cerr << "holostep step: the planner's plan does not read back: " << parsed.error << "\n";
    return 2;
  }
  std::string plan_json = planned.json;
  if (!thens.empty()) {
    // The options of every part: the request as given (its start and goal are the job's).
    runtime::PlanRequestSpec spec;
    const runtime::RequestParseResult again = runtime::parse_plan_request_json(
        req.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), spec);
    if (!again.ok) {
      std::cerr << "holostep step: request: " << again.error << "\n";
      return 2;
    }
    auto next = std::make_unique<runtime::Plan>();
    for (std::size_t i = 0; i < thens.size(); ++i) {
      const ThenGoal& g = thens[i];
      runtime::RetargetPlanJob job;
      job.executed = plan.get();
      job.queued = g.queued;
      job.now_s = static_cast<float>(g.at_s);
      job.goal = runtime::compose(
          plan->start.pelvis,
          runtime::GroundPose{{static_cast<float>(g.to[0]), static_cast<float>(g.to[1])},
                              static_cast<float>(g.to[2] * 3.14159265358979323846 / 180.0)});
      job.request = spec;
      job.model = model.get();
      job.output = next.get();
      std::string error;
      if (!job.Run(error).ok()) {
        std::cerr << "holostep step: --then[" << i << "] '" << args.then[i] << "': " << error
                  << "\n";
        return 2;
      }
      std::swap(plan, next);
    }
    plan_json = runtime::plan_to_json(*plan);
    // What is animated is what is written: the plan as its JSON reads back.
    const runtime::PlanParseResult reread = runtime::parse_plan_json(plan_json, *plan);
    if (!reread.ok) {
      std::cerr << "holostep step: the chained plan does not read back: " << reread.error << "\n";
      return 2;
    }
  }
  if (!args.plan_out.empty()) {
    auto written = io::write_atomically(args.plan_out, plan_json);
    if (!written) {
      std::cerr << "holostep step: " << written.error().message() << "\n";
      return 1;
    }
  }
  return write_animation_files("holostep step", *plan, args.output, loaded);
#else
  std::cerr << "holostep step: this build has no planner (runtime/planner/plan_service.h)\n";
  return 2;
#endif
}

}  // namespace

void register_step(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<StepArgs>();
  CLI::App* cmd = app.add_subcommand("step", "Plan a repositioning and animate it on a character");
  cmd->add_option("--to", a->to, "Goal pelvis DX_M,DY_M,GAMMA_DEG in the start pelvis frame")
      ->required();
  cmd->add_option("--plan-out", a->plan_out, "Also write the plan (holostep.plan/1)");
  cmd->add_option("--model", a->model, "Stepping model (holostep.model/1); default: built in");
  cmd->add_flag("--no-model", a->no_model, "Rule-only planning (no model)");
  cmd->add_option("--body-height", a->body_height_m,
                  "Body height in metres (default: the character's rest height)");
  cmd->add_option("--foot", a->foot, "Starting foot: auto (default), left, right");
  cmd->add_option("--steps", a->steps, "Step count (foot moves): auto (default) or 0..16");
  cmd->add_option("--strategy", a->strategy, "auto (default), line_of_sight, shortest_path");
  cmd->add_option("--placement", a->placement, "auto (default) or rule");
  cmd->add_option("--subject", a->subject, "Subject id of the model (default: the population)");
  cmd->add_option("--seed", a->seed, "Seed of the variability draws (default 0)");
  cmd->add_option("--variability", a->variability,
                  "0 (default): most likely choices; 1: drawn from the model's distributions");
  cmd->add_option("--obstacles", a->obstacles,
                  "Obstacles on the ground (holostep.obstacles/1): the plan keeps clear of them");
  cmd->add_option("--then", a->then,
                  "Next goal [T:]DX_M,DY_M,GAMMA_DEG (start pelvis frame): given at T s from the "
                  "start, or without T queued after the previous one's last touch-down")
      ->allow_extra_args(false);
  add_animate_output_options(cmd, a->output);
  cmd->callback([a, &exit_code] { exit_code = run_step(*a); });
}

}  // namespace holostep::cli
