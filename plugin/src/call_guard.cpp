#include "plugin/src/call_guard.h"

namespace holostep::plugin {

std::string& last_error_slot() {
  thread_local std::string message;
  return message;
}

void record_failure(const char* function, int status, const std::string& message) {
  // Recording must not throw itself (it runs inside the catch blocks of a noexcept function): on
  // a failed allocation the message is what fits in the string's existing capacity.
  std::string& slot = last_error_slot();
  try {
    slot = std::string(function) + ": " + message;
  } catch (...) {
    slot.clear();
    const char* fallback = status == HOLOSTEP_ERROR_OUT_OF_MEMORY ? "out of memory" : "error";
    for (const char* c = fallback; *c != '\0' && slot.size() < slot.capacity(); ++c) slot += *c;
  }
}

}  // namespace holostep::plugin
