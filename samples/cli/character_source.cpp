#include "samples/cli/character_source.h"

#include <fstream>
#include <sstream>

#include "runtime/gltf/mannequin.h"

namespace holostep::cli {

void add_character_options(CLI::App* cmd, CharacterArgs& args, bool with_file) {
  if (with_file) {
    cmd->add_option("--character", args.file,
                    "Skinned glTF/GLB character (default: the built-in mannequin)");
  }
  cmd->add_option("--skin", args.skin,
                  "Skin to drive, by index or name (default: the one with legs)");
  cmd->add_option(
      "--rig-map", args.rig_map,
      "JSON naming the pelvis and leg joints (holostep.rig-map/1), when the names are not "
      "common ones");
  cmd->add_option("--metres-per-unit", args.metres_per_unit,
                  "Scene units in metres (default: read from the rest height: m, cm or mm)")
      ->check(CLI::Range(1e-6f, 1e6f));
  // `holostep step` has its own --body-height (the plan's); elsewhere it sets the character's.
  if (cmd->get_option_no_throw("--body-height") == nullptr) {
    cmd->add_option("--body-height", args.body_height_m,
                    "The character's height in metres: read as that tall, in its own units "
                    "(default: m, cm or mm from its height, else 1.75 m assumed)")
        ->check(CLI::Range(0.05f, 100.0f));
  }
  cmd->add_option("--layer-clip", args.layer_clip,
                  "One of the character's animations to play on the upper body, or none (default: "
                  "its idle clip when it has one, else the rest pose)");
}

std::string character_label(const CharacterArgs& args) {
  return args.file.empty() ? "the built-in mannequin" : args.file;
}

runtime::gltf::LoadResult load_character(const CharacterArgs& args) {
  namespace gltf = runtime::gltf;
  gltf::RigMap map;
  gltf::LoadOptions options;
  options.skin = args.skin;
  options.metres_per_unit = args.metres_per_unit;
  options.body_height_m = args.body_height_m;
  options.layer_clip = args.layer_clip == "none" ? std::string() : args.layer_clip;
  if (!args.rig_map.empty()) {
    std::ifstream in(args.rig_map, std::ios::binary);
    if (!in) return {nullptr, args.rig_map + ": cannot open the rig map"};
    std::stringstream text;
    text << in.rdbuf();
    const std::string err = gltf::parse_rig_map(text.str(), &map);
    if (!err.empty()) return {nullptr, args.rig_map + ": " + err};
    options.rig_map = &map;
  }
  if (args.file.empty())
    return gltf::load_character_model(gltf::make_mannequin(), "mannequin", options);
  return gltf::load_character_file(args.file, options);
}

}  // namespace holostep::cli
