// Case folding for the names in capture files (C3D parameters, marker and joint labels, units,
// file extensions). The formats define them as ASCII, so folding is ASCII-only and does not depend
// on the process locale; it is also inline, where std::tolower is a libc call per character (the
// marker-set match and the C3D parameter lookup spent a tenth of a small take's analysis there).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace holostep::io {

constexpr char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; }
constexpr char ascii_upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 32) : c; }

inline std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_lower(c);
  return out;
}

inline std::string ascii_upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_upper(c);
  return out;
}

constexpr bool ascii_iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  }
  return true;
}

}  // namespace holostep::io
