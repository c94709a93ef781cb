#include "plugin/src/handle_registry.h"

#include <mutex>
#include <shared_mutex>
#include <unordered_map>
#include <utility>

namespace holostep::plugin {
namespace {

constexpr unsigned kKindBits = 4;
constexpr std::uintptr_t kKindMask = (std::uintptr_t{1} << kKindBits) - 1;

struct Entry {
  HandleKind kind;
  std::shared_ptr<const void> object;
};

struct Registry {
  std::shared_mutex mutex;
  std::unordered_map<std::uintptr_t, Entry> live;
  std::uintptr_t next_serial = 1;
};

// Never destroyed: a handle destroyed from a static destructor of the host program must still
// find the registry.
Registry& registry() {
  static Registry* r = new Registry();
  return *r;
}

bool valid_kind(std::uintptr_t bits) {
  return bits >= static_cast<std::uintptr_t>(HandleKind::kModel) &&
         bits <= static_cast<std::uintptr_t>(HandleKind::kAgent);
}

// Why `handle` is not a live handle of `kind` (called under the lock, `handle` not found as one).
std::string explain(const Registry& r, std::uintptr_t handle, HandleKind kind) {
  const std::uintptr_t kind_bits = handle & kKindMask;
  const std::uintptr_t serial = handle >> kKindBits;
  if (!valid_kind(kind_bits) || serial == 0 || serial >= r.next_serial) {
    return "not a handle of this library";
  }
  const auto actual = static_cast<HandleKind>(kind_bits);
  if (actual != kind) {
    const bool live = r.live.count(handle) != 0;
    return std::string("a ") + (live ? "" : "destroyed ") + kind_name(actual) + " handle, not a " +
           kind_name(kind);
  }
  return std::string("a destroyed handle (") + kind_name(kind) + "_destroy was called on it)";
}

}  // namespace

const char* kind_name(HandleKind kind) {
  switch (kind) {
    case HandleKind::kModel:
      return "holostep_model";
    case HandleKind::kCharacter:
      return "holostep_character";
    case HandleKind::kPlan:
      return "holostep_plan";
    case HandleKind::kAgent:
      return "holostep_agent";
  }
  return "holostep handle";
}

std::uintptr_t register_object(HandleKind kind, std::shared_ptr<const void> object) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  const std::uintptr_t handle = (r.next_serial << kKindBits) | static_cast<std::uintptr_t>(kind);
  ++r.next_serial;
  r.live.emplace(handle, Entry{kind, std::move(object)});
  return handle;
}

std::shared_ptr<const void> find_object(std::uintptr_t handle, HandleKind kind, std::string* why) {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  const auto it = r.live.find(handle);
  if (it != r.live.end() && it->second.kind == kind) return it->second.object;
  *why = explain(r, handle, kind);
  return nullptr;
}

std::shared_ptr<const void> remove_object(std::uintptr_t handle, HandleKind kind,
                                          std::string* why) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  const auto it = r.live.find(handle);
  if (it == r.live.end() || it->second.kind != kind) {
    *why = explain(r, handle, kind);
    return nullptr;
  }
  std::shared_ptr<const void> object = std::move(it->second.object);
  r.live.erase(it);
  return object;
}

std::size_t live_handle_count() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  return r.live.size();
}

}  // namespace holostep::plugin
