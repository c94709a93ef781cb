// Counts every operator new of the model test binary, so a test can show that the runtime
// queries allocate nothing (model_queries_test.cpp). In its own file: the replacement must not be
// inlined beside the code it counts.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

long allocations_so_far() { return g_allocations.load(); }

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST(AllocationCounter, SeesAnAllocation) {
  const long before = allocations_so_far();
  auto* v = new std::vector<int>(100);
  EXPECT_GE(allocations_so_far() - before, 2);
  delete v;
}
