// Replaces every form of the global operator new and delete of a test binary with malloc / free,
// counting each allocation in `counter` (a std::atomic<long>), so a test can show that a runtime
// call allocates nothing. Every form that can pair with another is replaced: std::stable_sort's
// temporary buffer comes from the nothrow new and goes back through the plain delete, and a
// sanitizer build reports alloc-dealloc-mismatch when only some forms are replaced. The aligned
// forms stay the library's (they pair only with each other). Expand once per test binary, at
// global namespace scope, in a file of its own or beside the test, never in a header.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

#define HOLOSTEP_COUNT_GLOBAL_NEW(counter)                                          \
  _Pragma("GCC diagnostic push")                                                    \
      _Pragma("GCC diagnostic ignored \"-Wmismatched-new-delete\"") void*           \
      operator new(std::size_t n) {                                                 \
    (counter).fetch_add(1, std::memory_order_relaxed);                              \
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;                            \
    throw std::bad_alloc();                                                         \
  }                                                                                 \
  void* operator new[](std::size_t n) { return ::operator new(n); }                 \
  void* operator new(std::size_t n, const std::nothrow_t&) noexcept {               \
    (counter).fetch_add(1, std::memory_order_relaxed);                              \
    return std::malloc(n == 0 ? 1 : n);                                             \
  }                                                                                 \
  void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {           \
    return ::operator new(n, t);                                                    \
  }                                                                                 \
  void operator delete(void* p) noexcept { std::free(p); }                          \
  void operator delete(void* p, std::size_t) noexcept { std::free(p); }             \
  void operator delete[](void* p) noexcept { std::free(p); }                        \
  void operator delete[](void* p, std::size_t) noexcept { std::free(p); }           \
  void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }   \
  void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); } \
  _Pragma("GCC diagnostic pop")
