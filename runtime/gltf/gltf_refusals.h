// Files the loader refuses before handing them to tinygltf, each with its own reason, so that a
// user reads what is wrong instead of a parser's symptom ("accessor[77] invalid bufferView" for a
// Draco file, "larger than 1 GiB" for a folder): a path that is a directory or not a regular
// file, an empty file, bytes that are neither GLB nor JSON, and a document that requires an
// extension HoloStep does not decode (Draco or meshopt compressed geometry).
#pragma once

#include <string>

namespace holostep::runtime::gltf {

// Extensions whose data HoloStep would have to decode to read the skin and the mesh, and the
// fix a user can apply.
struct UndecodedExtension {
  const char* name;
  const char* what;
};
inline constexpr UndecodedExtension kUndecodedExtensions[] = {
    {"KHR_draco_mesh_compression", "Draco-compressed meshes"},
    {"EXT_meshopt_compression", "meshopt-compressed buffers"},
    {"KHR_meshopt_compression", "meshopt-compressed buffers"},
};

// "" or why `path` cannot be a character file (a directory, a device, missing).
std::string refuse_path(const std::string& path);
// "" or why these bytes are not a glTF document HoloStep can read (empty, not GLB/JSON, an
// extension it does not decode). Malformed documents are left to the parser.
std::string refuse_bytes(const std::string& bytes);

}  // namespace holostep::runtime::gltf
