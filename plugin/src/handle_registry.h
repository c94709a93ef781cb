// The live handles of the C ABI. A handle is a value the registry issues, never a memory address:
// (serial << 4) | kind, with serials counting up from 1 and never reused. A call looks its handle
// up under a shared lock and holds a reference to the object for the call, so a destroyed, foreign
// or wrongly-typed handle is reported (never dereferenced) and a destroy on another thread frees
// the object only after the calls using it return.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace holostep::plugin {

enum class HandleKind : std::uint8_t { kModel = 1, kCharacter = 2, kPlan = 3, kAgent = 4 };

// "holostep_model", ...
const char* kind_name(HandleKind kind);

// Registers `object` and returns its new handle value.
std::uintptr_t register_object(HandleKind kind, std::shared_ptr<const void> object);

// The object behind `handle` if it is a live handle of `kind`; else nullptr and `why` says what
// the value is instead ("destroyed", "a holostep_plan handle", "not a handle of this library").
std::shared_ptr<const void> find_object(std::uintptr_t handle, HandleKind kind, std::string* why);

// Unregisters a live handle of `kind` and hands its object back (the caller drops it outside the
// registry's lock); nullptr and `why` as find_object when it is not one.
std::shared_ptr<const void> remove_object(std::uintptr_t handle, HandleKind kind, std::string* why);

// Live handles of every kind (for tests: leaks show as a count that does not return to zero).
std::size_t live_handle_count();

}  // namespace holostep::plugin
