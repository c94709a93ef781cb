#include "samples/cli/preview_skeleton.h"

#include <filesystem>

#include "plugin/wasm/skeleton_json.h"

namespace holostep::cli {

std::string preview_skeleton_json(const runtime::gltf::CharacterFile& file, bool units_in_file) {
  runtime::SkeletonPlacement placement;
  placement.source = std::filesystem::path(file.source).filename().string();
  placement.nodes = file.joint_nodes;
  placement.scene_scale = units_in_file || file.units_node < 0 ? 1.0f : file.metres_per_unit;
  return runtime::skeleton_to_json(file.character, placement);
}

}  // namespace holostep::cli
