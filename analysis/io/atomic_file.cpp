#include "analysis/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace holostep::io {
namespace {

std::string temp_name_for(const std::string& path) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  const std::filesystem::path p(path);
  // Appending, not operator+ chains: GCC 12 warns falsely (-Wrestrict, PR 105329) on those.
  std::string name = ".";
  name += p.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += ".";
  name += std::to_string(rng() % 1000000);
  return (p.parent_path() / name).string();
}

// Makes the bytes durable before the rename publishes them.
bool sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

Result<bool> write_atomically(const std::string& path,
                              const std::function<bool(std::ostream&)>& fill) {
  const std::string tmp = temp_name_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return ReadError{path, "",
                       std::string("cannot create temporary file: ") + std::strerror(errno)};
    }
    const bool filled = fill(out);
    out.flush();
    if (!filled || !out.good()) {
      out.close();
      std::remove(tmp.c_str());
      return ReadError{path, "", filled ? "write failed (disk full?)" : "writer reported failure"};
    }
  }
  if (!sync_file(tmp) || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return ReadError{path, "", "cannot publish file: " + why};
  }
  return true;
}

Result<bool> write_atomically(const std::string& path, const std::string& bytes) {
  return write_atomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return true;
  });
}

}  // namespace holostep::io
