// Many agents of one character in one call, on the calling thread or on N threads (contiguous
// slices of the batch, one per thread; each thread writes only its agents' joints).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/pose_output.h"

using namespace holostep::plugin;

namespace {

// Threads one call may start (beyond it a batch gains nothing on any machine HoloStep targets).
constexpr int32_t kMaxBatchThreads = 256;

using AgentRef = std::shared_ptr<const AgentObject>;

void evaluate_slice(const std::vector<AgentRef>& agents, const float* times_s, std::size_t first,
                    std::size_t end, std::size_t joints, holostep_joint_transform* locals,
                    float* models) {
  for (std::size_t i = first; i < end; ++i) {
    evaluate_agent(*agents[i], times_s[i], locals == nullptr ? nullptr : locals + i * joints,
                   models == nullptr ? nullptr : models + i * joints * HOLOSTEP_MATRIX_FLOATS,
                   nullptr);
  }
}

// Joins every started thread, whatever happens while they run.
struct Joiner {
  std::vector<std::thread>& threads;
  ~Joiner() {
    for (std::thread& t : threads) {
      if (t.joinable()) t.join();
    }
  }
};

}  // namespace

int holostep_agents_evaluate(const holostep_agent* const* agents, size_t agent_count,
                             const float* times_s, holostep_joint_transform* locals, float* models,
                             size_t joint_capacity, int32_t thread_count) noexcept {
  return guarded("holostep_agents_evaluate", [&] {
    require_pointer(agents, "agents");
    require_pointer(times_s, "times_s");
    require_range(thread_count, 0, kMaxBatchThreads, "thread_count");
    // Every agent is checked before anything is written. The references live in this thread's
    // list (grown once, then reused: no allocation per frame on the calling thread).
    thread_local std::vector<AgentRef> this_threads_list;
    // A named reference: a lambda on a worker thread that named the thread_local itself would
    // see that worker's own (empty) list.
    std::vector<AgentRef>& objects = this_threads_list;
    objects.clear();
    struct Clear {
      std::vector<AgentRef>& v;
      ~Clear() { v.clear(); }  // drop the references: a destroyed agent is freed after the call
    } clear{objects};
    char name[48];
    for (std::size_t i = 0; i < agent_count; ++i) {
      std::snprintf(name, sizeof name, "agents[%zu]", i);
      objects.push_back(lookup(agents[i], name));
      if (objects[i]->character != objects[0]->character) {
        fail(HOLOSTEP_ERROR_INVALID_ARGUMENT,
             std::string(name) +
                 ": follows another character than agents[0] (a batch is one "
                 "character's agents)");
      }
      std::snprintf(name, sizeof name, "times_s[%zu]", i);
      require_finite(times_s[i], name);
    }
    if (agent_count == 0) {
      require_pose_arrays(locals, models, joint_capacity, 0);
      return;
    }
    const auto joints = static_cast<std::size_t>(objects[0]->character->character.joint_count());
    if (joints == 0) fail(HOLOSTEP_ERROR_INTERNAL, "agents[0]: its character has no joint");
    if (agent_count > std::numeric_limits<std::size_t>::max() / joints / HOLOSTEP_MATRIX_FLOATS) {
      fail(HOLOSTEP_ERROR_INVALID_ARGUMENT, "agent_count: too many agents for this address space");
    }
    require_pose_arrays(locals, models, joint_capacity, agent_count * joints);

    std::size_t threads = thread_count == 0 ? std::max(1u, std::thread::hardware_concurrency())
                                            : static_cast<std::size_t>(thread_count);
    threads = std::min(threads, agent_count);
    if (threads <= 1) {
      evaluate_slice(objects, times_s, 0, agent_count, joints, locals, models);
      return;
    }
    // Slice k is [k * n / threads, (k + 1) * n / threads); the calling thread takes the last.
    std::vector<std::exception_ptr> errors(threads);
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    {
      Joiner joiner{workers};
      const auto bound = [&](std::size_t k) { return k * agent_count / threads; };
      for (std::size_t k = 0; k + 1 < threads; ++k) {
        workers.emplace_back([&, k] {
          try {
            evaluate_slice(objects, times_s, bound(k), bound(k + 1), joints, locals, models);
          } catch (...) {
            errors[k] = std::current_exception();
          }
        });
      }
      try {
        evaluate_slice(objects, times_s, bound(threads - 1), agent_count, joints, locals, models);
      } catch (...) {
        errors[threads - 1] = std::current_exception();
      }
    }
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  });
}
