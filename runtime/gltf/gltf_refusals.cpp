#include "runtime/gltf/gltf_refusals.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

namespace holostep::runtime::gltf {
namespace {

constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"

// The JSON text of a GLB (its first chunk) or of a .gltf, or "" when it cannot be located.
std::string json_text(const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") != 0) return bytes;
  if (bytes.size() < 20) return "";
  std::uint32_t length = 0;
  std::uint32_t type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != kJsonChunk || length > bytes.size() - 20) return "";
  return bytes.substr(20, length);
}

}  // namespace

std::string refuse_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "cannot open the file (it does not exist)";
  if (std::filesystem::is_directory(st)) {
    return "is a directory, not a glTF file (give the .glb, .gltf or .vrm file inside it)";
  }
  if (!std::filesystem::is_regular_file(st)) return "is not a regular file";
  return "";
}

std::string refuse_bytes(const std::string& bytes) {
  if (bytes.empty()) return "the file is empty";
  std::size_t first = 0;
  // A .gltf may start with a UTF-8 byte order mark or white space before its JSON object.
  if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) first = 3;
  while (first < bytes.size() && (bytes[first] == ' ' || bytes[first] == '\n' ||
                                  bytes[first] == '\r' || bytes[first] == '\t')) {
    ++first;
  }
  const bool glb = bytes.compare(0, 4, "glTF") == 0;
  if (!glb && (first == bytes.size() || bytes[first] != '{')) {
    return "not a glTF file: it starts neither with the GLB magic \"glTF\" nor with a JSON "
           "object";
  }
  const nlohmann::json doc = nlohmann::json::parse(json_text(bytes), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return "";  // the parser names what is wrong
  const auto required = doc.find("extensionsRequired");
  if (required == doc.end() || !required->is_array()) return "";
  for (const nlohmann::json& e : *required) {
    if (!e.is_string()) continue;
    for (const UndecodedExtension& u : kUndecodedExtensions) {
      if (e.get<std::string>() == u.name) {
        return std::string("the file requires the glTF extension ") + u.name + " (" + u.what +
               "), which HoloStep does not decode; re-export it without that compression "
               "(e.g. import it in Blender and export glTF with compression off)";
      }
    }
  }
  return "";
}

}  // namespace holostep::runtime::gltf
