// The checks every entry point makes on its arguments before it touches anything: each throws a
// Failure (call_guard.h) whose message names the argument and the reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "plugin/src/call_guard.h"
#include "plugin/src/objects.h"

namespace holostep::plugin {

inline void require_pointer(const void* p, const char* name) {
  if (p == nullptr) fail(HOLOSTEP_ERROR_NULL_POINTER, std::string(name) + ": NULL");
}

void require_finite(float v, const char* name);

// A versioned struct's `size` field: `known` is sizeof the struct of this ABI.
void require_size(std::uint32_t size, std::size_t known, const char* name, const char* type);

// An int32 option within [lo, hi].
void require_range(std::int32_t v, std::int32_t lo, std::int32_t hi, const char* name);

// The live object behind a handle of the C type `Handle`.
template <class Handle>
std::shared_ptr<const typename HandleTraits<Handle>::Object> lookup(const Handle* handle,
                                                                    const char* name) {
  using Traits = HandleTraits<Handle>;
  require_pointer(handle, name);
  std::string why;
  std::shared_ptr<const void> object =
      find_object(reinterpret_cast<std::uintptr_t>(handle), Traits::kKind, &why);
  if (object == nullptr) fail(HOLOSTEP_ERROR_INVALID_HANDLE, std::string(name) + ": " + why);
  return std::static_pointer_cast<const typename Traits::Object>(object);
}

// Registers a new object and writes its handle to *out.
template <class Handle>
void issue(std::shared_ptr<const typename HandleTraits<Handle>::Object> object, Handle** out) {
  const std::uintptr_t h = register_object(HandleTraits<Handle>::kKind, std::move(object));
  // A handle is an issued id, never an address: the library never dereferences it.
  *out = reinterpret_cast<Handle*>(h);  // NOLINT(performance-no-int-to-ptr)
}

// Unregisters a handle; its object is freed when the last call using it returns.
template <class Handle>
void release(Handle* handle, const char* name) {
  require_pointer(handle, name);
  std::string why;
  std::shared_ptr<const void> object =
      remove_object(reinterpret_cast<std::uintptr_t>(handle), HandleTraits<Handle>::kKind, &why);
  if (object == nullptr) fail(HOLOSTEP_ERROR_INVALID_HANDLE, std::string(name) + ": " + why);
}

// Writes `text` to the caller's string buffer (the contract of holostep_plan_json): *written =
// its length; the NUL follows when there is room; too small: nothing written but out[0] = NUL.
void write_text(const std::string& text, char* out, std::size_t out_size, std::size_t* written);

// Checks an output array: *written = needed; capacity below it fails (nothing written).
void require_capacity(const void* out, std::size_t capacity, std::size_t needed,
                      std::size_t* written, const char* out_name);

}  // namespace holostep::plugin
