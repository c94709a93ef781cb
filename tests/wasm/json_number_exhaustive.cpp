// Every positive finite float (2^31 - 2^23 of them) through the planner's printer and through
// std::to_chars: prints the count and the mismatches (none expected), exits 1 on any. Not in
// ctest (about 20 minutes of one core); `cmake --build build --target json_number_exhaustive`
// then `build/bin/json_number_exhaustive [FIRST_BITS [LAST_BITS]]`. docs/planner.md quotes its
// result. Negative floats print as "-" and the positive text, so they add nothing.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "runtime/planner/json_number.h"

int main(int argc, char** argv) {
  const std::uint64_t first = argc > 1 ? std::strtoull(argv[1], nullptr, 0) : 1;
  const std::uint64_t last = argc > 2 ? std::strtoull(argv[2], nullptr, 0) : 0x7f800000u;
  std::uint64_t count = 0;
  std::uint64_t bad = 0;
  for (std::uint64_t b = first; b < last; ++b) {
    const auto bits = static_cast<std::uint32_t>(b);
    float v = 0.0f;
    std::memcpy(&v, &bits, sizeof v);
    char lib[64];
    const auto r = std::to_chars(lib, lib + sizeof lib, v);
    char own[holostep::runtime::detail::kShortestFloatCharsMax];
    const int n = holostep::runtime::detail::shortest_float_chars(v, own);
    ++count;
    if (n != r.ptr - lib || std::memcmp(own, lib, static_cast<std::size_t>(n)) != 0) {
      if (++bad <= 20) {
        std::printf("0x%08x: %.*s vs std::to_chars %.*s\n", bits, n, own,
                    static_cast<int>(r.ptr - lib), lib);
      }
    }
  }
  std::printf("%llu floats (bits 0x%llx..0x%llx): %llu printed differently from std::to_chars\n",
              static_cast<unsigned long long>(count), static_cast<unsigned long long>(first),
              static_cast<unsigned long long>(last), static_cast<unsigned long long>(bad));
  return bad == 0 ? 0 : 1;
}
