#include "plugin/src/arg_checks.h"

#include <cmath>
#include <cstdio>

namespace holostep::plugin {

void require_finite(float v, const char* name) {
  if (!std::isfinite(v)) {
    fail(HOLOSTEP_ERROR_NON_FINITE, std::string(name) + ": not a finite number (" +
                                        (std::isnan(v) ? "nan"
                                         : v > 0       ? "inf"
                                                       : "-inf") +
                                        ")");
  }
}

void require_size(std::uint32_t size, std::size_t known, const char* name, const char* type) {
  if (size != known) {
    fail(HOLOSTEP_ERROR_BAD_SIZE,
         std::string(name) + "->size is " + std::to_string(size) +
             ", but this library knows sizeof(" + type + ") = " + std::to_string(known) + " (ABI " +
             std::to_string(HOLOSTEP_ABI_VERSION) + "); set size = sizeof(" + type + ")");
  }
}

void require_range(std::int32_t v, std::int32_t lo, std::int32_t hi, const char* name) {
  if (v < lo || v > hi) {
    fail(HOLOSTEP_ERROR_INVALID_ARGUMENT, std::string(name) + ": " + std::to_string(v) +
                                              " is outside " + std::to_string(lo) + ".." +
                                              std::to_string(hi));
  }
}

void write_text(const std::string& text, char* out, std::size_t out_size, std::size_t* written) {
  require_pointer(written, "written");
  if (out == nullptr && out_size > 0) {
    fail(HOLOSTEP_ERROR_NULL_POINTER, "out: NULL with out_size " + std::to_string(out_size));
  }
  *written = text.size();
  if (out_size < text.size()) {
    if (out_size > 0) out[0] = '\0';
    fail(HOLOSTEP_ERROR_BUFFER_TOO_SMALL, "out_size is " + std::to_string(out_size) +
                                              ", the text needs " + std::to_string(text.size()) +
                                              " bytes (" + std::to_string(text.size() + 1) +
                                              " with its NUL); *written says so");
  }
  if (!text.empty()) text.copy(out, text.size());
  if (out_size > text.size()) out[text.size()] = '\0';
}

void require_capacity(const void* out, std::size_t capacity, std::size_t needed,
                      std::size_t* written, const char* out_name) {
  require_pointer(written, "written");
  if (out == nullptr && capacity > 0) {
    fail(HOLOSTEP_ERROR_NULL_POINTER,
         std::string(out_name) + ": NULL with capacity " + std::to_string(capacity));
  }
  *written = needed;
  if (capacity < needed) {
    fail(HOLOSTEP_ERROR_BUFFER_TOO_SMALL, std::string(out_name) + ": capacity " +
                                              std::to_string(capacity) + ", " +
                                              std::to_string(needed) + " needed (*written)");
  }
}

}  // namespace holostep::plugin
