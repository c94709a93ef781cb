#include "samples/cli/parallel_batch.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

namespace holostep::cli {

BatchOutcome run_batch(std::size_t inputs, unsigned jobs, bool progress,
                       const std::function<bool(std::size_t, std::string&)>& job) {
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(inputs, 1)));
  std::vector<std::string> errors(inputs);
  std::vector<char> failed(inputs, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i = next++; i < inputs; i = next++) {
      std::string error;
      // A job that throws is a failed input, not a dead batch.
      try {
        if (!job(i, error)) failed[i] = 1;
      } catch (const std::exception& e) {
        error = e.what();
        failed[i] = 1;
      }
      if (failed[i]) errors[i] = error;
      const std::size_t d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "\r[%zu/%zu]", d, inputs);
        if (failed[i]) std::fprintf(stderr, " failed: %s\n", error.c_str());
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (progress) std::fprintf(stderr, "\n");
  BatchOutcome out;
  for (std::size_t i = 0; i < inputs; ++i) {
    if (failed[i]) {
      out.errors.push_back(errors[i]);
      ++out.failed;
    }
  }
  return out;
}

}  // namespace holostep::cli
