// The options every command that drives a character shares (--character, --skin, --rig-map,
// --metres-per-unit, --layer-clip), and loading the character they name: a glTF file, or the
// built-in mannequin when none is given.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "runtime/gltf/gltf_character.h"

namespace holostep::cli {

struct CharacterArgs {
  std::string file;  // "" = the built-in mannequin
  std::string skin;
  std::string rig_map;
  std::string layer_clip = runtime::gltf::kLayerIdleClip;  // "none": the rest pose
  float metres_per_unit = 0.0f;
  float body_height_m = 0.0f;  // 0: read from the file
};

// `with_file`: also --character FILE (a command may take the file otherwise).
void add_character_options(CLI::App* cmd, CharacterArgs& args, bool with_file);
// Loads the character; on failure the error names the file (or the rig map) and the reason.
runtime::gltf::LoadResult load_character(const CharacterArgs& args);
// "the built-in mannequin" or the file name, for messages.
std::string character_label(const CharacterArgs& args);

}  // namespace holostep::cli
