// The per-frame calls allocate nothing once a thread has made its first: holostep_agent_evaluate,
// holostep_agent_state_get and a one-thread holostep_agents_evaluate. The counter replaces
// operator new for this binary, and libholostep.so's calls to it resolve here too (the first call
// on a fresh thread, which grows the pose scratch, is seen: the counter does count the library).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "tests/plugin/plugin_fixture.h"

// Every form that can pair with another is replaced, so that all of them allocate with malloc
// and free with free (std::stable_sort's temporary buffer comes from the nothrow new and goes
// back through the plain delete: a sanitizer build reports a mismatch otherwise).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
void* counted(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace
void* operator new(std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace holostep::test {
namespace {

using Allocation = PluginObjects;

TEST_F(Allocation, NonePerFrameAfterAThreadsFirstCall) {
  const auto n = static_cast<std::size_t>(joints);
  std::thread([&] {
    std::vector<holostep_joint_transform> locals(2 * n);  // room for the two-agent batch
    std::vector<float> models(n * HOLOSTEP_MATRIX_FLOATS * 2);
    const holostep_agent* agents[2] = {agent, agent};
    const float times[2] = {0.3f, 1.1f};
    holostep_agent_state state;
    state.size = sizeof state;

    long before = g_allocations.load();
    ASSERT_OK(holostep_agent_evaluate(agent, 0.5f, locals.data(), models.data(), n));
    EXPECT_GT(g_allocations.load(), before) << "the first call grows this thread's scratch";
    ASSERT_OK(holostep_agents_evaluate(agents, 2, times, nullptr, models.data(), 2 * n, 1));

    before = g_allocations.load();
    for (int frame = 0; frame < 100; ++frame) {
      const float t = 0.04f * static_cast<float>(frame);
      ASSERT_OK(holostep_agent_evaluate(agent, t, locals.data(), models.data(), n));
      ASSERT_OK(holostep_agent_state_get(agent, t, &state));
      ASSERT_OK(holostep_agents_evaluate(agents, 2, times, locals.data(), models.data(), 2 * n, 1));
    }
    EXPECT_EQ(g_allocations.load(), before) << "allocations in 100 frames";
  }).join();
}

}  // namespace
}  // namespace holostep::test
