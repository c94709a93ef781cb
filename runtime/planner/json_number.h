// Shortest round-trip text of a float for the planner's JSON writers, with -0 written as 0.
// Internal to the planner.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace holostep::runtime::detail {

inline void append_number(std::string& out, float v) {
  if (!std::isfinite(v)) {  // never in a valid plan; keeps the JSON valid (the parser refuses it)
    out += "null";
    return;
  }
  if (v == 0.0f) v = 0.0f;  // -0 -> 0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// An angle in radians written in degrees with three decimals (trailing zeros dropped): 0.001 degree
// is far below any use, and a value read back and written again gives the same text (a float's
// rounding moves a few thousand degrees by less than the half-unit 0.0005).
inline void append_degrees(std::string& out, float radians) {
  if (!std::isfinite(radians)) {
    out += "null";
    return;
  }
  double d =
      std::round(static_cast<double>(radians) * (180.0 / 3.14159265358979323846) * 1000.0) / 1000.0;
  if (d == 0.0) d = 0.0;  // -0 -> 0
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed, 3);
  char* end = r.ptr;
  while (end > buf && end[-1] == '0') --end;
  if (end > buf && end[-1] == '.') --end;
  out.append(buf, end);
}

}  // namespace holostep::runtime::detail
