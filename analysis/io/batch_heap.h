// Heap policy for processes that analyse take after take (the CLI, the benchmarks). glibc gives
// freed memory back to the kernel as soon as the top of the heap is 128 KB free, and serves
// blocks over 128 KB from fresh mappings, so every take faults its few megabytes of buffers in
// again (a quarter of a 480 Hz take's analysis time, measured in docs/performance.md). Keeping
// freed memory for the next take removes that; the process's peak footprint is unchanged.
#pragma once

namespace holostep::io {

// Call once at process start. No effect where the C library has no such knobs.
void keep_freed_memory_for_reuse();

}  // namespace holostep::io
