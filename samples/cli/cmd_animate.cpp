// `holostep animate --plan PLAN.json [--character F.glb] [--fps 60] --out OUT.glb
// [--drop-clips] [--baseline-out B.glb [--baseline-clip NAME|rest]]`: the character (the
// built-in mannequin by default) with one new animation `holostep` that walks the plan
// (docs/motion.md): LINEAR keys on the 1/fps grid and at every lift_s and land_s, time 0 = plan
// time 0. The character's own clips are kept unless --drop-clips. Exit status 2 on a bad plan or
// character (nothing written), 1 when the output cannot be written.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "samples/cli/animate_output.h"
#include "samples/cli/commands.h"

#if __has_include("runtime/planner/plan_json.h")
#include "runtime/planner/plan_json.h"
#define HOLOSTEP_HAVE_PLAN_JSON 1
#endif

namespace holostep::cli {
namespace {

struct AnimateArgs {
  std::string plan;
  AnimateOutputArgs output;
};

int run_animate(const AnimateArgs& args) {
  std::ifstream in(args.plan, std::ios::binary);
  if (!in) {
    std::cerr << "holostep animate: " << args.plan << ": cannot open the plan\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  auto plan = std::make_unique<runtime::Plan>();
#ifdef HOLOSTEP_HAVE_PLAN_JSON
  const runtime::PlanParseResult parsed = runtime::parse_plan_json(text.str(), *plan);
  if (!parsed.ok) {
    std::cerr << "holostep animate: " << args.plan << ": " << parsed.error << "\n";
    return 2;
  }
#else
  std::cerr << "holostep animate: this build has no holostep.plan/1 reader "
               "(runtime/planner/plan_json.h)\n";
  return 2;
#endif
  runtime::gltf::LoadResult loaded;
  const std::string err = load_for_animation(args.output, &loaded);
  if (!err.empty()) {
    std::cerr << "holostep animate: " << err << "\n";
    return 2;
  }
  return write_animation_files("holostep animate", *plan, args.output, loaded);
}

}  // namespace

void register_animate(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnimateArgs>();
  CLI::App* cmd = app.add_subcommand("animate", "Animate a plan on a skinned glTF character");
  cmd->add_option("--plan", args->plan, "Plan (holostep.plan/1 JSON)")->required();
  add_animate_output_options(cmd, args->output);
  cmd->callback([args, &exit_code] { exit_code = run_animate(*args); });
}

}  // namespace holostep::cli
