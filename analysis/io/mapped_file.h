// Read-only view of a whole file through mmap: readers decode straight from the page cache, so a
// 1 GB capture costs its decoded form in RAM, not a second full copy of the bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "analysis/io/read_error.h"

namespace holostep::io {

class MappedFile {
 public:
  // Maps `path` read-only; an empty file maps to size 0 with a null data pointer.
  static Result<MappedFile> open(const std::string& path);

  MappedFile() = default;
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  const std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }

  // Drops the pages wholly inside [offset, offset + length) from this process (they stay in the
  // page cache and fault back in if read again): a reader that is done with a stretch of a large
  // file keeps its resident size near the decoded data alone.
  void release(std::size_t offset, std::size_t length) const;

 private:
  void release();
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace holostep::io
