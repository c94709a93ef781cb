// How every entry point of the C ABI runs: its body inside guarded(), which turns a failed check
// (a thrown Failure) or any exception at all into the status and this thread's message, so no
// C++ exception leaves the library. Failure is only ever thrown by the plugin's own checks
// (arg_checks.h) and caught here.
#pragma once

#include <new>
#include <string>
#include <utility>

#include "holostep/holostep.h"

namespace holostep::plugin {

struct Failure {
  int status;
  std::string message;  // "<argument>: <reason>"; guarded() prefixes the function's name
};

[[noreturn]] inline void fail(int status, std::string message) {
  throw Failure{status, std::move(message)};
}

// This thread's message of the last call ("" after a success).
std::string& last_error_slot();

void record_failure(const char* function, int status, const std::string& message);

template <class Body>
int guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    last_error_slot().clear();
    return HOLOSTEP_OK;
  } catch (const Failure& f) {
    record_failure(function, f.status, f.message);
    return f.status;
  } catch (const std::bad_alloc&) {
    record_failure(function, HOLOSTEP_ERROR_OUT_OF_MEMORY, "out of memory");
    return HOLOSTEP_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    record_failure(function, HOLOSTEP_ERROR_INTERNAL, std::string("unexpected error: ") + e.what());
    return HOLOSTEP_ERROR_INTERNAL;
  } catch (...) {
    record_failure(function, HOLOSTEP_ERROR_INTERNAL, "unexpected error of unknown type");
    return HOLOSTEP_ERROR_INTERNAL;
  }
}

}  // namespace holostep::plugin
