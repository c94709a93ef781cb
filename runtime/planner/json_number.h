// The numbers of the planner's JSON writers: a float as its shortest round-trip text, and an
// angle in degrees with three decimals. Internal to the planner.
//
// The text is the planner's own (json_number.cpp), not the C++ library's std::to_chars: the
// WebAssembly build (emscripten 3.1.6's libc++) has no floating-point to_chars, and the plan
// JSON must be the same bytes in the browser as in `holostep plan`. The functions write
// exactly what libstdc++'s to_chars writes (checked against it on every positive float and on a
// grid of doubles: tests/planner/json_number_test.cpp; docs/planner.md, "Numbers in the JSON").
#pragma once

#include <cmath>
#include <string>

namespace holostep::runtime::detail {

// Longest text of shortest_float_chars ("-1.1754944e-38" is 14) and of fixed3_chars (a double
// up to 1.8e308 with three decimals: 309 digits, '.', 3 decimals, a sign).
inline constexpr int kShortestFloatCharsMax = 16;
inline constexpr int kFixed3CharsMax = 320;

// Writes the shortest decimal text that reads back as `v` (of several, the nearest to v; ties to
// an even last digit), in fixed notation unless the scientific one ("1e-05", "1.5e+10") is
// shorter: the bytes of std::to_chars(first, last, v). Non-finite values give "inf", "-inf",
// "nan". Returns the length; writes no terminating NUL. No allocation.
int shortest_float_chars(float v, char (&buf)[kShortestFloatCharsMax]);

// Writes `v` in fixed notation with exactly three decimals, rounded from its exact binary value
// (ties to even): the bytes of std::to_chars(first, last, v, std::chars_format::fixed, 3).
// Finite values only. Returns the length; no NUL, no allocation.
int fixed3_chars(double v, char (&buf)[kFixed3CharsMax]);

inline void append_number(std::string& out, float v) {
  if (!std::isfinite(v)) {  // never in a valid plan; keeps the JSON valid (the parser refuses it)
    out += "null";
    return;
  }
  if (v == 0.0f) v = 0.0f;  // -0 -> 0
  char buf[kShortestFloatCharsMax];
  out.append(buf, static_cast<std::size_t>(shortest_float_chars(v, buf)));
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
  char buf[kFixed3CharsMax];
  const char* end = buf + fixed3_chars(d, buf);
  while (end > buf && end[-1] == '0') --end;
  if (end > buf && end[-1] == '.') --end;
  out.append(buf, static_cast<std::size_t>(end - buf));
}

}  // namespace holostep::runtime::detail
