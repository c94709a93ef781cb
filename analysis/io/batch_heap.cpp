#include "analysis/io/batch_heap.h"

#include <cstdlib>  // defines __GLIBC__ (through <features.h>) on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace holostep::io {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Above a take's working set, so its buffers are reused instead of unmapped and refaulted.
  // 32 MB is the largest mmap threshold glibc accepts on 64-bit systems (larger is refused).
  constexpr int kTrimBytes = 256 << 20;
  constexpr int kMmapBytes = 32 << 20;
  mallopt(M_TRIM_THRESHOLD, kTrimBytes);
  mallopt(M_MMAP_THRESHOLD, kMmapBytes);
#endif
}

}  // namespace holostep::io
