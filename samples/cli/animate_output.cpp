#include "samples/cli/animate_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "analysis/io/atomic_file.h"
#include "runtime/gltf/animation_export.h"

namespace holostep::cli {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

bool contains_word(std::string name, const std::string& word) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name.find(word) != std::string::npos;
}

// The clip an engine would play under a moving root: a walk, else an idle, else none.
std::string default_baseline_clip(const tinygltf::Model& m) {
  for (const char* word : {"walk", "idle"}) {
    for (const tinygltf::Animation& a : m.animations) {
      if (contains_word(a.name, word)) return a.name;
    }
  }
  // One unnamed clip (RiggedFigure's walk cycle): that one.
  if (m.animations.size() == 1) return "0";
  return "";
}

}  // namespace

void add_animate_output_options(CLI::App* cmd, AnimateOutputArgs& args) {
  add_character_options(cmd, args.character, true);
  cmd->add_option("--fps", args.fps,
                  "Key rate of the animation (default 60); lift and land times are keyed too")
      ->check(CLI::Range(1.0f, 1000.0f));
  cmd->add_option("--out", args.out, "Output GLB: the character with the animation 'holostep'")
      ->required();
  cmd->add_flag("--drop-clips", args.drop_clips,
                "Drop the character's own animations (kept by default)");
  cmd->add_option("--baseline-out", args.baseline_out,
                  "Also write the naive baseline (root carried along the plan while a clip plays)");
  cmd->add_option("--baseline-clip", args.baseline_clip,
                  "Clip of the baseline (default: a walk, else an idle, else the rest pose; 'rest' "
                  "for the rest pose)");
}

std::string load_for_animation(const AnimateOutputArgs& args, runtime::gltf::LoadResult* loaded) {
  *loaded = load_character(args.character);
  return loaded->file ? "" : loaded->error;
}

int write_animation_files(const std::string& command, const runtime::Plan& plan,
                          const AnimateOutputArgs& args, runtime::gltf::LoadResult& loaded) {
  namespace gltf = runtime::gltf;
  gltf::CharacterFile& file = *loaded.file;
  const float bh = file.character.rest_height_m;
  if (std::abs(plan.body_height_m - bh) > 0.1f * bh) {
    std::cerr << command << ": note: the plan was made for a body height of "
              << fixed(plan.body_height_m, 2) << " m, the character is " << fixed(bh, 2)
              << " m tall; its footprints are used as they are\n";
  }
  // The baseline from an untouched copy of the document (before the new animation is added).
  std::string baseline_bytes;
  if (!args.baseline_out.empty()) {
    gltf::LoadResult copy{std::make_unique<gltf::CharacterFile>(file), ""};
    const std::string clip = args.baseline_clip == "rest" ? ""
                             : args.baseline_clip.empty() ? default_baseline_clip(file.model)
                                                          : args.baseline_clip;
    gltf::ExportOptions o;
    o.fps = args.fps;
    o.animation_name = "baseline";
    o.keep_clips = false;
    std::string err = gltf::add_baseline_animation(*copy.file, plan, clip, o);
    if (!err.empty()) {
      std::cerr << command << ": baseline: " << err << "\n";
      return 2;
    }
    err = gltf::to_glb(*copy.file, &baseline_bytes);
    if (!err.empty()) {
      std::cerr << command << ": " << err << "\n";
      return 1;
    }
    std::cout << command << ": baseline plays "
              << (clip.empty() ? std::string("the rest pose") : "clip '" + clip + "'")
              << " under the plan's root trajectory\n";
  }
  gltf::ExportOptions options;
  options.fps = args.fps;
  options.keep_clips = !args.drop_clips;
  gltf::ExportSummary summary;
  std::string err =
      gltf::add_plan_animation(file, plan, runtime::MotionSettings{}, options, &summary);
  if (!err.empty()) {
    std::cerr << command << ": " << err << "\n";
    return 2;
  }
  std::string bytes;
  err = gltf::to_glb(file, &bytes);
  if (!err.empty()) {
    std::cerr << command << ": " << err << "\n";
    return 1;
  }
  auto written = io::write_atomically(args.out, bytes);
  if (written && !args.baseline_out.empty())
    written = io::write_atomically(args.baseline_out, baseline_bytes);
  if (!written) {
    std::cerr << command << ": " << written.error().message() << "\n";
    return 1;
  }
  for (const std::string& n : file.notes) std::cout << command << ": note: " << n << "\n";
  std::cout << command << ": " << plan.footprint_count << " steps over "
            << fixed(summary.duration_s, 2) << " s on " << character_label(args.character) << ": "
            << summary.key_count << " keys (" << fixed(args.fps, 0) << " fps + lift/land), "
            << summary.channel_count
            << " channels, reach <= " << fixed(100.0 * summary.max_reach_fraction, 1)
            << " % of the leg, knee " << fixed(summary.min_knee_flexion_deg, 0) << ".."
            << fixed(summary.max_knee_flexion_deg, 0) << " deg"
            << (summary.reach_limited_keys > 0 ? ", " + std::to_string(summary.reach_limited_keys) +
                                                     " keys reach-limited (a foot may slip)"
                                               : std::string())
            << " -> " << args.out << (args.baseline_out.empty() ? "" : " + " + args.baseline_out)
            << "\n";
  return 0;
}

}  // namespace holostep::cli
