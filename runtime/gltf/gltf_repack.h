// Making what HoloStep writes back of an input document pass the Khronos glTF validator with no
// error, whatever the exporter left in it (docs/characters.md lists what the corpus carries):
//   * accessors of animation samplers and inverse bind matrices on a bufferView with a
//     byteStride (forbidden there; Mixamo's Soldier.glb) get a tightly packed copy;
//   * skin weights whose sum per vertex is not 1 (CesiumMan, RobotExpressive, Soldier) are
//     renormalised (a vertex with no weight at all is bound fully to its first joint);
//   * an image given as a data: URI, which HoloStep reads undecoded and would otherwise write
//     with neither uri nor bufferView (CesiumMan), is embedded as a bufferView.
// The loader runs it once on every document it reads, so the character's own clips, skins and
// meshes are written back clean (or dropped: --drop-clips).
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace holostep::runtime::gltf {

struct RepackReport {
  int unstrided_accessors = 0;       // animation / IBM accessors copied off a strided view
  int renormalised_vertices = 0;     // vertices whose weights were scaled to sum to 1
  int unweighted_vertices = 0;       // of those, vertices with no weight (bound to one joint)
  int embedded_images = 0;           // data-URI images turned into bufferViews
  std::vector<std::string> skipped;  // what could not be repacked, and why
};

void repack_for_validator(tinygltf::Model& model, RepackReport* report);

// The report as notes for the user (empty when nothing was changed).
std::vector<std::string> repack_notes(const RepackReport& report);

}  // namespace holostep::runtime::gltf
