// `holostep synth --out FILE.c3d [--scenario NAME] [--rate HZ] [--noise-mm X] [--seed N]
// [--truth FILE.json] [--layout L] [--gap MARKER:START:DURATION]... [--list]`: writes a synthetic
// stepping take with known ground truth, both files atomically.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/io/writers.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"
#include "analysis/synth/target_script.h"
#include "analysis/synth/truth_json.h"
#include "samples/cli/commands.h"

namespace holostep::cli {
namespace {

struct SynthArgs {
  std::string out;
  std::string scenario = synth::kDefaultScenario;
  double rate_hz = 480.0;
  double noise_mm = 0.0;
  std::uint64_t seed = 1;
  std::string truth;
  std::string layout = "phasespace19";
  std::string up = "z";
  double floor_m = 0.0;
  bool no_units = false;
  bool no_screen_axes = false;
  bool no_events = false;
  std::vector<std::string> gaps;
  bool list = false;
  std::string target;  // "dx,dy,gamma": a script to that target instead of a scenario
  std::string first_foot = "left";
  int moves = 2;
  std::string gait = "walk";
};

// "M003:1.2:0.25" -> gap of M003 from 1.2 s for 0.25 s.
bool parse_gap(const std::string& text, synth::OcclusionGap& gap) {
  const auto a = text.find(':');
  const auto b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos || a == 0) return false;
  gap.marker = text.substr(0, a);
  try {
    std::size_t used = 0;
    const std::string start = text.substr(a + 1, b - a - 1);
    const std::string duration = text.substr(b + 1);
    gap.start_s = std::stod(start, &used);
    if (used != start.size()) return false;
    gap.duration_s = std::stod(duration, &used);
    return used == duration.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::string fixed(double v, int digits) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;  // no "-0.00"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int run_synth(const SynthArgs& args) {
  if (args.list) {
    for (const auto& s : synth::scenario_list()) {
      std::cout << s.name << "\t" << s.description << "\n";
    }
    return 0;
  }
  if (args.out.empty()) {
    std::cerr << "holostep synth: --out FILE.c3d is required (or --list)\n";
    return 2;
  }
  auto script = synth::make_scenario(args.scenario);
  if (!args.target.empty()) {
    synth::TargetRequest request;
    if (!synth::parse_target(args.target, request)) {
      std::cerr << "holostep synth: --target: '" << args.target
                << "' is not DX_M,DY_M,GAMMA_DEG (three numbers)\n";
      return 2;
    }
    if (args.first_foot != "left" && args.first_foot != "right") {
      std::cerr << "holostep synth: --first-foot: '" << args.first_foot
                << "' is not left or right\n";
      return 2;
    }
    request.first_foot = args.first_foot == "left" ? synth::Foot::kLeft : synth::Foot::kRight;
    request.moves = args.moves;
    if (args.gait != "walk" && args.gait != "pairs") {
      std::cerr << "holostep synth: --gait: '" << args.gait << "' is not walk or pairs\n";
      return 2;
    }
    request.gait = args.gait == "walk" ? synth::TargetGait::kWalk : synth::TargetGait::kPairs;
    request.pelvis_start = {0.2, -0.1, synth::deg_to_rad(20.0)};  // anywhere but the lab origin
    script = synth::target_script(request);
  }
  if (!script) {
    std::cerr << "holostep synth: " << script.error().message() << "\n";
    return 2;
  }
  synth::TakeOptions options;
  options.rate_hz = args.rate_hz;
  options.noise_mm = args.noise_mm;
  options.seed = args.seed;
  const auto layout = synth::parse_layout(args.layout);
  if (!layout) {
    std::cerr << "holostep synth: --layout: unknown layout '" << args.layout
              << "'; known: phasespace19, plug-in-gait, bts-gait\n";
    return 2;
  }
  options.layout = *layout;
  options.up = args.up == "y" ? io::UpAxis::kY : io::UpAxis::kZ;
  options.floor_m = args.floor_m;
  options.foot_events = !args.no_events;
  for (const std::string& g : args.gaps) {
    synth::OcclusionGap gap;
    if (!parse_gap(g, gap)) {
      std::cerr << "holostep synth: --gap: '" << g << "' is not MARKER:START_S:DURATION_S\n";
      return 2;
    }
    options.gaps.push_back(gap);
  }

  auto take = synth::generate_take(script.value(), options);
  if (!take) {
    std::cerr << "holostep synth: " << take.error().message() << "\n";
    return 2;
  }
  io::C3dWriteOptions write;
  write.point_units = !args.no_units;
  write.screen_axes = !args.no_screen_axes;
  auto written = io::write_c3d(take->capture, args.out, write);
  if (!written) {
    std::cerr << "holostep synth: " << written.error().message() << "\n";
    return 1;
  }
  if (!args.truth.empty()) {
    auto truth = synth::write_truth_json(take->truth, options, args.truth);
    if (!truth) {
      std::cerr << "holostep synth: " << truth.error().message() << "\n";
      return 1;
    }
  }
  const synth::TakeTruth& t = take->truth;
  std::cout << "synth " << t.scenario << ": " << t.frames << " frames @ " << fixed(t.rate_hz, 0)
            << " Hz (" << fixed(t.duration_s, 2) << " s), " << take->capture.markers.size()
            << " markers, " << t.step_count << " steps, starting foot "
            << (t.starting_foot ? synth::to_string(*t.starting_foot) : "none") << ", gamma "
            << fixed(t.gamma_deg, 1) << " deg, displacement (" << fixed(t.displacement_m.x, 2)
            << ", " << fixed(t.displacement_m.y, 2) << ") m, noise " << fixed(args.noise_mm, 2)
            << " mm -> " << args.out << (args.truth.empty() ? "" : " + " + args.truth) << "\n";
  return 0;
}

}  // namespace

void register_synth(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synth", "Write a synthetic stepping take (C3D) with its ground truth (JSON)");
  cmd->add_option("--out", args->out, "Output C3D file");
  CLI::Option* scenario = cmd->add_option(
      "--scenario", args->scenario,
      std::string("Built-in scenario (default ") + synth::kDefaultScenario + "; see --list)");
  cmd->add_option("--rate", args->rate_hz, "Sampling rate in Hz (default 480)")
      ->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--noise-mm", args->noise_mm, "Gaussian marker noise, standard deviation in mm")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--seed", args->seed, "Noise seed (default 1)");
  cmd->add_option("--truth", args->truth,
                  "Also write the ground truth JSON (holostep.synth-truth/1)");
  cmd->add_option("--layout", args->layout,
                  "Marker layout: phasespace19 (default), plug-in-gait, bts-gait (no head)");
  cmd->add_option("--up", args->up, "The lab's vertical axis: z (default) or y")
      ->check(CLI::IsMember({"y", "z"}));
  cmd->add_option("--floor-m", args->floor_m,
                  "Height of the floor in the lab frame, metres (default 0)")
      ->check(CLI::Range(-10.0, 10.0));
  cmd->add_flag("--no-units", args->no_units, "Leave POINT:UNITS out (readers assume mm)");
  cmd->add_flag("--no-screen-axes", args->no_screen_axes,
                "Leave POINT:X_SCREEN / Y_SCREEN out (readers infer the vertical axis)");
  cmd->add_flag("--no-events", args->no_events, "Write no foot events");
  cmd->add_option("--gap", args->gaps, "Occlusion MARKER:START_S:DURATION_S (repeatable)");
  cmd->add_flag("--list", args->list, "List the built-in scenarios and exit");
  cmd->add_option("--target", args->target,
                  "Instead of a scenario: step to this goal pelvis DX_M,DY_M,GAMMA_DEG (initial "
                  "body frame, x right, y forward, gamma counter-clockwise)")
      ->excludes(scenario);
  cmd->add_option("--first-foot", args->first_foot, "With --target: left (default) or right");
  cmd->add_option("--moves", args->moves, "With --target: foot moves, the step count (default 2)")
      ->check(CLI::Range(2, 16));
  cmd->add_option("--gait", args->gait,
                  "With --target: walk (feet pass each other, default) or pairs (the second foot "
                  "joins the first; even move counts)");
  cmd->callback([args, &exit_code] { exit_code = run_synth(*args); });
}

}  // namespace holostep::cli
