// Atomic output: write to a temporary file beside the target, fsync, then rename over it.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "analysis/io/read_error.h"

namespace holostep::io {

// Calls `fill` with a stream on a temp file in the folder of `path`; on success (fill returns
// true and the stream is good) renames it to `path`; otherwise removes it and returns the error.
Result<bool> write_atomically(const std::string& path,
                              const std::function<bool(std::ostream&)>& fill);
// Same for a byte buffer.
Result<bool> write_atomically(const std::string& path, const std::string& bytes);

}  // namespace holostep::io
