// `holostep preview --plan P.json --glb A.glb [--take T.take.json] [--obstacles OBS.json] --out
// DIR [--serve]`: a self-contained web page folder that plays the planned repositioning on the
// animated character, with the planned footprints and, given a take, the captured stances and the
// person's motion, given obstacles, those the plan kept clear of (docs/viewer.md); with the
// WebAssembly module staged, the page also plans goals clicked on the ground. Every input is
// checked first; a missing or mismatched file is named, exits 2 and writes nothing. `--serve` then
// serves the folder on 127.0.0.1 (alone: an existing folder).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/obstacle_json.h"
#include "runtime/planner/plan_json.h"
#include "samples/cli/character_source.h"
#include "samples/cli/commands.h"
#include "samples/cli/obstacles_file.h"
#include "samples/cli/preview_folder.h"
#include "samples/cli/preview_inputs.h"
#include "samples/cli/preview_skeleton.h"
#include "samples/cli/static_server.h"

namespace holostep::cli {
namespace {

struct PreviewArgs {
  std::string plan;
  std::string glb;
  std::string take;
  std::string take_motion;  // default: <take stem>.motion.json beside the take, when present
  std::string obstacles;
  std::string out;
  bool serve = false;
  int port = 8000;
  CharacterArgs character;  // how the interactive mode loads --glb (file = --glb)
  std::string name;         // default: the plan's file name without .json / .plan.json
  std::string left_foot, right_foot;
};

constexpr int kBadInput = 2;
constexpr int kCannotWrite = 1;

std::string default_name(const std::string& plan_path) {
  std::string name = std::filesystem::path(plan_path).filename().string();
  for (const char* suffix : {".json", ".plan"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      name.erase(name.size() - s.size());
    }
  }
  return name.empty() ? "preview" : name;
}

std::string seconds(double s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << s << " s";
  return o.str();
}

// The take's motion beside it: T.take.json -> T.motion.json (holostep analyze --motion).
std::string motion_beside(const std::string& take) {
  const std::string suffix = ".take.json";
  if (take.size() <= suffix.size() ||
      take.compare(take.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return "";
  }
  const std::string motion = take.substr(0, take.size() - suffix.size()) + ".motion.json";
  return std::filesystem::is_regular_file(motion) ? motion : "";
}

int serve(const std::string& dir, int port) {
  const ServeResult served = serve_folder(dir, port, [&](const std::string& url) {
    std::cout << "serving " << dir << " at " << url << " (Ctrl-C stops)" << std::endl;
  });
  if (!served.ok) {
    std::cerr << "holostep preview: " << served.error << "\n";
    return 1;
  }
  return 0;
}

// "" when the plan keeps the planner's clearances from the obstacles (docs/planner.md), else a
// sentence saying where it comes too near: a plan made without them shows through them.
std::string plan_clearance_note(const std::string& plan_path, const std::string& obstacles_path) {
  const auto text = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  runtime::Plan plan;
  runtime::ObstacleSet obstacles;
  if (!runtime::parse_plan_json(text(plan_path), plan).ok ||
      !runtime::parse_obstacles_json(text(obstacles_path), obstacles).ok) {
    return "";  // both were checked already
  }
  const runtime::ClearanceBreach b = runtime::plan_clearance(
      plan, obstacles, runtime::ObstacleClearances{}, runtime::HumanLimits{});
  if (b.clear()) return "";
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << "the plan's " << runtime::to_string(b.part)
    << " comes " << b.distance_m << " m from obstacles[" << b.obstacle << "] (the planner keeps "
    << b.required_m << " m): it was not planned among these obstacles";
  return o.str();
}

int run_preview(const PreviewArgs& args) {
  const auto fail = [](int code, const io::ReadError& e) {
    std::cerr << "holostep preview: " << e.message() << "\n";
    return code;
  };
  if (args.serve && args.plan.empty() && args.glb.empty()) {  // serve an existing folder
    if (!std::filesystem::is_regular_file(std::filesystem::path(args.out) / "preview.json")) {
      return fail(kBadInput, {args.out, "", "is not a preview folder (no preview.json) to serve"});
    }
    return serve(args.out, args.port);
  }
  if (args.plan.empty() || args.glb.empty()) {
    std::cerr << "holostep preview: --plan and --glb are required (or --serve alone with the "
                 "--out folder of an earlier preview)\n";
    return kBadInput;
  }
  if (args.left_foot.empty() != args.right_foot.empty()) {
    std::cerr << "holostep preview: --left-foot and --right-foot go together\n";
    return kBadInput;
  }
  const auto plan = read_plan_summary(args.plan);
  if (!plan) return fail(kBadInput, plan.error());
  std::optional<TakeSummary> take;
  if (!args.take.empty()) {
    auto t = read_take_summary(args.take);
    if (!t) return fail(kBadInput, t.error());
    take = *t;
  }
  const std::string motion =
      !args.take_motion.empty() ? args.take_motion : motion_beside(args.take);
  if (!args.take_motion.empty() && args.take.empty()) {
    std::cerr << "holostep preview: --take-motion goes with --take\n";
    return kBadInput;
  }
  std::optional<TakeMotionSummary> motion_summary;
  if (!motion.empty()) {
    auto m = read_take_motion_summary(motion);
    if (!m) return fail(kBadInput, m.error());
    motion_summary = *m;
  }
  std::string clearance_note;
  if (!args.obstacles.empty()) {
    // Checked as the planner reads it (the page draws what the plan kept clear of).
    nlohmann::json items;
    std::string error;
    if (!read_obstacles_file(args.obstacles, items, error)) {
      std::cerr << "holostep preview: " << error << "\n";
      return kBadInput;
    }
    clearance_note = plan_clearance_note(args.plan, args.obstacles);
  }
  auto viewer = find_viewer_dir();
  if (!viewer) return fail(kCannotWrite, viewer.error());
  auto candidates = read_foot_joint_names(*viewer + "/foot_joint_names.json");
  if (!candidates) return fail(kCannotWrite, candidates.error());
  FootJointPairs pairs;
  if (!args.left_foot.empty()) pairs.emplace_back(args.left_foot, args.right_foot);
  if (plan->foot_joints) pairs.push_back(*plan->foot_joints);
  pairs.insert(pairs.end(), candidates->begin(), candidates->end());
  const auto glb = read_glb_summary(args.glb, pairs);
  if (!glb) return fail(kBadInput, glb.error());

  PreviewItem item;
  item.name = args.name.empty() ? default_name(args.plan) : args.name;
  item.glb_path = args.glb;
  item.plan_path = args.plan;
  item.take_path = args.take;
  item.take_motion_path = motion;
  item.obstacles_path = args.obstacles;
  item.foot_joints = std::make_pair(glb->left_foot, glb->right_foot);
  // The interactive mode drives the character as `holostep animate` would load it.
  CharacterArgs character = args.character;
  character.file = args.glb;
  const runtime::gltf::LoadResult loaded = load_character(character);
  if (loaded.file) {
    item.skeleton_json = preview_skeleton_json(*loaded.file, /*units_in_file=*/false);
  } else {
    const CharacterArgs& c = args.character;
    if (!c.rig_map.empty() || !c.skin.empty() || !c.layer_clip.empty() || c.metres_per_unit != 0) {
      std::cerr << "holostep preview: " << loaded.error << "\n";  // options given for it
      return kBadInput;
    }
    item.skeleton_note = "the character cannot be driven: " + loaded.error;
  }
  auto written = write_preview_folder(*viewer, {item}, args.out);
  if (!written) return fail(kCannotWrite, written.error());
  const auto module = find_module_dir(*viewer);

  std::cout << "preview " << item.name << ": plan " << plan->step_count << " steps, "
            << plan->starting_foot << " foot first, " << plan->strategy << ", "
            << seconds(plan->duration_s);
  if (take) {
    std::cout << "; take " << take->step_count << " steps, "
              << (take->starting_foot ? *take->starting_foot + " foot first" : "not at rest")
              << ", " << (take->strategy.empty() ? "no strategy" : take->strategy) << ", "
              << take->stance_count << " stances";
  }
  std::cout << "\n  character: clip \"" << glb->clip << "\" " << seconds(glb->clip_duration_s)
            << ", feet " << glb->left_foot << " / " << glb->right_foot << "\n";
  if (!glb->clip_named) {
    std::cout << "  note: no animation is named \"holostep\"; the page plays the first one\n";
  }
  if (!clearance_note.empty()) std::cout << "  note: " << clearance_note << "\n";
  if (std::abs(glb->clip_duration_s - plan->duration_s) > 1.0 / 30.0) {
    std::cout << "  note: the animation lasts " << seconds(glb->clip_duration_s) << ", the plan "
              << seconds(plan->duration_s) << "\n";
  }
  if (motion_summary) {
    std::cout << "  captured motion: " << motion_summary->samples << " samples at "
              << motion_summary->rate_hz << " Hz (feet, pelvis"
              << (motion_summary->has_head ? ", head" : "") << ")\n";
  }
  if (!module) {
    std::cout << "  note: no interactive mode: " << module.error().reason << "\n";
  } else if (!loaded.file) {
    std::cout << "  note: no interactive mode: " << item.skeleton_note << "\n";
  }
  std::cout << "wrote " << args.out << "/ (index.html, preview.json, assets/, three/"
            << (module ? ", wasm/" : "") << ")\n";
  if (args.serve) return serve(args.out, args.port);
  std::cout << "open it through a local web server: holostep preview --serve --out " << args.out
            << "\n";
  return 0;
}

}  // namespace

void register_preview(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PreviewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "preview", "Write a web page folder that plays a plan on an animated glTF beside a take");
  cmd->add_option("--plan", args->plan, "Plan (holostep.plan/1 JSON)");
  cmd->add_option("--glb", args->glb, "Animated, skinned glTF binary (.glb)");
  cmd->add_option("--take", args->take,
                  "Analysed take of the same repositioning (holostep.take/1)");
  cmd->add_option("--take-motion", args->take_motion,
                  "The take's motion (holostep.take-motion/1; default: <take>.motion.json beside "
                  "it, written by holostep analyze --motion)");
  cmd->add_option("--obstacles", args->obstacles,
                  "Obstacles the plan kept clear of (holostep.obstacles/1), drawn on the ground");
  cmd->add_option("--out", args->out, "Output folder (replaced if it is an earlier preview)")
      ->required();
  cmd->add_option("--name", args->name, "Name shown in the page (default: the plan's file name)");
  cmd->add_option("--left-foot", args->left_foot, "Left foot joint name (default: common names)");
  cmd->add_option("--right-foot", args->right_foot, "Right foot joint name");
  cmd->add_flag("--serve", args->serve,
                "Serve the folder on 127.0.0.1 and print its URL (alone: an existing folder)");
  cmd->add_option("--port", args->port, "Port for --serve (0: any free one)")
      ->check(CLI::Range(0, 65535));
  add_character_options(cmd, args->character, false);
  cmd->callback([args, &exit_code] { exit_code = run_preview(*args); });
}

}  // namespace holostep::cli
