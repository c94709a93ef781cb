// Two doubles per vector register, through GCC/Clang vector extensions: SSE2 on any x86-64, NEON
// on ARM, no target flags. Arithmetic is element-wise IEEE, and the build's -ffp-contract=off
// keeps every lane performing exactly the scalar operations (no fused multiply-add), so code
// written on pairs gives each lane the scalar code's result bit for bit.
#pragma once

#include <cmath>

namespace holostep::stance {

using Pair = double __attribute__((vector_size(16)));
using PairMask = long long __attribute__((vector_size(16)));  // a Pair comparison: -1 or 0

// |x|, for code templated on double or Pair.
inline double abs_of(double x) { return std::abs(x); }
inline Pair abs_of(Pair x) {
  constexpr long long kNoSign = 0x7fffffffffffffffLL;
  return reinterpret_cast<Pair>(reinterpret_cast<PairMask>(x) & kNoSign);
}

}  // namespace holostep::stance
