// Counts every operator new of the model test binary, so a test can show that the runtime
// queries allocate nothing (model_queries_test.cpp). In its own file: the replacement must not be
// inlined beside the code it counts.
#include <gtest/gtest.h>

#include "tests/support/counting_operator_new.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

long allocations_so_far() { return g_allocations.load(); }

HOLOSTEP_COUNT_GLOBAL_NEW(g_allocations)

TEST(AllocationCounter, SeesAnAllocation) {
  const long before = allocations_so_far();
  auto* v = new std::vector<int>(100);
  EXPECT_GE(allocations_so_far() - before, 2);
  delete v;
}
