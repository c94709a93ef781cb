#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "analysis/io/readers.h"

namespace holostep::io {

Result<Capture> read_capture(const std::string& path, const ReadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".c3d") return read_c3d(path, options.c3d);
  if (ext == ".trc") return read_trc(path);
  if (ext == ".mot" || ext == ".sto") return read_mot(path);
  if (ext == ".bvh") return read_bvh(path, options.bvh);
  return ReadError{path, "",
                   "unknown capture format '" + ext +
                       "' (expected .c3d, .trc, .mot, "
                       ".sto or .bvh)"};
}

}  // namespace holostep::io
