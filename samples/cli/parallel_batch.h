// Runs one job per input on all cores with a progress line on stderr. A failing input is reported
// and the others go on; the caller learns which failed.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace holostep::cli {

struct BatchOutcome {
  std::vector<std::string> errors;  // one message per failed input, in input order
  std::size_t failed = 0;
};

// `job(i, error)` processes input i and returns false with `error` set on failure. jobs = 0 means
// one per hardware thread.
BatchOutcome run_batch(std::size_t inputs, unsigned jobs, bool progress,
                       const std::function<bool(std::size_t, std::string&)>& job);

}  // namespace holostep::cli
