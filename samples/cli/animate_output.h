// What `holostep animate` and `holostep step` share once they have a Plan: load the character,
// add the plan's animation, optionally write the naive baseline beside it, and write the GLB
// atomically. Nothing is written unless every input checks.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "runtime/planner/plan.h"
#include "samples/cli/character_source.h"

namespace holostep::cli {

struct AnimateOutputArgs {
  CharacterArgs character;
  float fps = 60.0f;
  std::string out;
  bool drop_clips = false;
  std::string baseline_out;
  std::string baseline_clip;  // "" = the character's walk clip, else idle, else its rest pose
};

// Adds --fps, --out, --drop-clips, --baseline-out, --baseline-clip and the character options.
void add_animate_output_options(CLI::App* cmd, AnimateOutputArgs& args);
// Loads the character; "" or the error (a bad character).
std::string load_for_animation(const AnimateOutputArgs& args, runtime::gltf::LoadResult* loaded);
// Animates `plan` on the loaded character and writes --out (and --baseline-out). Returns the
// exit status: 0 written, 2 a plan the motion refuses, 1 an output that cannot be written.
int write_animation_files(const std::string& command, const runtime::Plan& plan,
                          const AnimateOutputArgs& args, runtime::gltf::LoadResult& loaded);

}  // namespace holostep::cli
