// The skeleton file of the web preview's interactive mode (holostep.skeleton/1,
// plugin/wasm/skeleton_json.h): the loaded character as the WebAssembly module rebuilds it,
// with the node of each joint and the scale the page puts above the file's scene.
#pragma once

#include <string>

#include "runtime/gltf/gltf_character.h"

namespace holostep::cli {

// `units_in_file`: the .glb the page shows already holds the loader's metre scale (a file written
// by holostep animate or demo); otherwise the page scales the scene by metres_per_unit itself.
std::string preview_skeleton_json(const runtime::gltf::CharacterFile& file, bool units_in_file);

}  // namespace holostep::cli
