// Building malformed text captures line by line: the bad-input suites of TRC, MOT and BVH start
// from one good file and break one line at a time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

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

}  // namespace holostep::test
