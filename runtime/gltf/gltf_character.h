// A skinned glTF 2.0 / GLB character as the motion drives it: the document (kept whole, to be
// written back with a new animation), the chosen skin, the explicit node <-> joint maps, and the
// built Character. The only runtime code that knows tinygltf.
//
// What real files do and how it is handled (docs/motion.md, "Characters"): no skin.skeleton
// (the joints' own parents are used); a root that is not a joint and non-joint nodes inside the
// hierarchy (folded into each joint's parent offset); missing inverse bind matrices (identity,
// as the spec says); unnamed nodes (reachable through a rig map by node index); joints given as
// a matrix (turned into TRS so they can be animated); units other than metres (a scale node is
// added above the scene); a Z-up root matrix (part of the parent offset: the motion works in the
// scene's world); several skins (the one with legs, or --skin).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

// Which joints are the pelvis, the legs and (optionally) the arms, spine, neck and head, by node
// name or "#N" for node N (schema holostep.rig-map/1, docs/formats.md). A map may name only the
// upper body: the legs then come from the file's VRM map, the names or the shape.
struct RigMap {
  std::string pelvis;  // "" = the lowest common ancestor of the two hips
  struct Leg {
    std::string hip, knee, ankle, toe;  // toe may be ""
  };
  bool has_legs = true;
  std::array<Leg, 2> legs{};  // index = Foot value
  struct Arm {
    std::string clavicle, upper, lower, hand;  // any may be ""
  };
  std::array<Arm, 2> arms{};
  std::vector<std::string> spine;  // lowest first; empty = the joints between pelvis and neck
  std::string neck, head;
};
// Parses holostep.rig-map/1 JSON. Returns "" or the reason.
std::string parse_rig_map(const std::string& json_text, RigMap* out);

struct LoadOptions {
  std::string skin;                 // skin index or name; "" = the skin with legs (most joints)
  const RigMap* rig_map = nullptr;  // nullptr = find the legs by names
  float metres_per_unit = 0.0f;     // 0 = from the rest height (m, cm or mm); else as given
  std::string layer_clip;  // the file's animation (name or index) to layer on the upper body
};

struct CharacterFile {
  std::string source;  // file name, for messages
  tinygltf::Model model;
  int skin = -1;
  std::vector<int> joint_nodes;  // joint index -> node index (= skin.joints)
  std::vector<int> node_joints;  // node index -> joint index, or -1
  float metres_per_unit = 1.0f;
  int units_node = -1;          // node added above the scene to scale it to metres, or -1
  bool rest_from_mesh = false;  // ground and height measured on the skinned mesh (else joints)
  // Where the legs, arms, spine and head were found: "rig map", "VRM humanoid (VRMC_vrm)",
  // "joint names", "the skeleton's shape ...", "not found".
  std::string legs_from, arms_from, spine_from, head_from;
  Character character;
  std::vector<std::string> notes;  // assumptions made while loading, for the user
};

struct LoadResult {
  std::unique_ptr<CharacterFile> file;
  std::string error;  // "" on success; else names the file and the reason
};

// Reads a .glb or .gltf file (external buffers relative to it). Images are kept undecoded.
LoadResult load_character_file(const std::string& path, const LoadOptions& options);
// The same from bytes already in memory (`base_dir` for external URIs of a .gltf).
LoadResult load_character_bytes(const std::string& bytes, const std::string& source,
                                const std::string& base_dir, const LoadOptions& options);
// The same from a document built in memory (the built-in mannequin).
LoadResult load_character_model(tinygltf::Model model, const std::string& source,
                                const LoadOptions& options);

}  // namespace holostep::runtime::gltf
