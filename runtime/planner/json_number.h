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

}  // namespace holostep::runtime::detail
