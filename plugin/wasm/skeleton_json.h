// holostep.skeleton/1 (docs/formats.md): a built Character as JSON, so that a runtime without
// a glTF loader (the WebAssembly module in the web preview) drives the same character as
// `holostep animate`. The native loader (runtime/gltf) reads the .glb once; the page fetches
// this file and hands it to the module, which rebuilds the Character with build_character().
//
// It carries what RawCharacter holds (joints with their parent offsets and rest TRS, pelvis,
// legs, upper body, ground and rest heights, the layered clip) plus what the page needs to find
// each joint among the glTF nodes three.js made (the node index) and to put the scene in metres
// (the scale the loader put above it). Floats are written in their shortest round-trip text, so
// reading gives the same floats.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "runtime/motion/character.h"

namespace holostep::runtime {

inline constexpr const char* kSkeletonSchema = "holostep.skeleton/1";

// What the page needs beside the character itself.
struct SkeletonPlacement {
  std::string source;        // the .glb it was read from (for messages)
  std::vector<int> nodes;    // joint index -> glTF node index (skin.joints)
  float scene_scale = 1.0f;  // uniform scale to put above the file's scene (metres per unit)
};

// The RawCharacter that builds `character` again: every input of build_character() is kept in
// the built Character (parent offsets as similarities, the legs' and body's joint indices).
RawCharacter raw_character_of(const Character& character);

std::string skeleton_to_json(const Character& character, const SkeletonPlacement& placement);

struct SkeletonJsonResult {
  bool ok = false;
  std::string error;  // names the field: "joints[3].rest.r: expected [x, y, z, w]"
};
// Parses holostep.skeleton/1 into the builder's input; `raw` and `placement` are left as they
// were unless ok. Never throws.
SkeletonJsonResult parse_skeleton_json(std::string_view text, RawCharacter* raw,
                                       SkeletonPlacement* placement);

}  // namespace holostep::runtime
