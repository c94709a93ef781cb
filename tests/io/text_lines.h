// Building malformed text captures line by line: the bad-input suites of TRC, MOT and BVH start
// from one good file and break one line at a time.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/io/capture.h"
#include "analysis/io/read_error.h"

namespace holostep::test {

// One malformed file and the error it must give.
struct BadTextCase {
  const char* name;
  std::vector<std::string> lines;
  const char* where;   // exact ReadError::where
  const char* reason;  // must appear in ReadError::reason
};

// `base` with its 1-based `line` replaced by `text`.
inline std::vector<std::string> with_line(std::vector<std::string> base, std::size_t line,
                                          const std::string& text) {
  base[line - 1] = text;
  return base;
}

// `base` without its 1-based `line`.
inline std::vector<std::string> without_line(std::vector<std::string> base, std::size_t line) {
  base.erase(base.begin() + static_cast<long>(line) - 1);
  return base;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) {
    out += l;
    out += '\n';
  }
  return out;
}

// A text reader's failure on `path`: names the file, the exact place, and the reason, and the
// message starts "<path>: line ".
inline void expect_line_error(const io::Result<io::Capture>& r, const std::string& path,
                              const char* where, const char* reason) {
  ASSERT_FALSE(r.ok());
  const io::ReadError& e = r.error();
  EXPECT_EQ(e.file, path);
  EXPECT_EQ(e.where, where) << e.message();
  EXPECT_NE(e.reason.find(reason), std::string::npos) << e.message();
  EXPECT_EQ(e.message().rfind(path + ": line ", 0), 0u) << e.message();
}

}  // namespace holostep::test
