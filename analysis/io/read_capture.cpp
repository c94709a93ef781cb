#include <algorithm>
#include <filesystem>
#include <string>

#include "analysis/io/ascii_case.h"
#include "analysis/io/readers.h"

namespace holostep::io {

Result<Capture> read_capture(const std::string& path, const ReadOptions& options) {
  const std::string ext = ascii_lower(std::filesystem::path(path).extension().string());
  if (ext == ".c3d") return read_c3d(path, options.c3d);
  if (ext == ".trc") return read_trc(path, options.trc);
  if (ext == ".mot" || ext == ".sto") return read_mot(path);
  if (ext == ".bvh") return read_bvh(path, options.bvh);
  return ReadError{path, "",
                   "unknown capture format '" + ext +
                       "' (expected .c3d, .trc, .mot, "
                       ".sto or .bvh)"};
}

}  // namespace holostep::io
