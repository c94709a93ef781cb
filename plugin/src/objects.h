// The C++ objects behind the C handles, and the map from each handle type to its object and
// kind. Every object is immutable once registered (shared read-only across threads).
#pragma once

#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/handle_registry.h"
#include "runtime/model/model_loader.h"
#include "runtime/motion/character.h"
#include "runtime/motion/motion_agent.h"
#include "runtime/planner/plan.h"

namespace holostep::plugin {

struct ModelObject {
  runtime::ModelPtr model;
};

struct CharacterObject {
  runtime::Character character;
  std::string source;  // file name or buffer name, for messages
};

struct PlanObject {
  runtime::Plan plan;
};

// Owns its copy of the plan (MotionAgent points at it, so the object never moves: it lives on
// the heap behind a shared_ptr) and shares its character.
struct AgentObject {
  std::shared_ptr<const CharacterObject> character;
  runtime::Plan plan;
  runtime::MotionAgent agent;
  AgentObject() = default;
  AgentObject(const AgentObject&) = delete;
  AgentObject& operator=(const AgentObject&) = delete;
};

template <class Handle>
struct HandleTraits;
template <>
struct HandleTraits<holostep_model> {
  using Object = ModelObject;
  static constexpr HandleKind kKind = HandleKind::kModel;
};
template <>
struct HandleTraits<holostep_character> {
  using Object = CharacterObject;
  static constexpr HandleKind kKind = HandleKind::kCharacter;
};
template <>
struct HandleTraits<holostep_plan> {
  using Object = PlanObject;
  static constexpr HandleKind kKind = HandleKind::kPlan;
};
template <>
struct HandleTraits<holostep_agent> {
  using Object = AgentObject;
  static constexpr HandleKind kKind = HandleKind::kAgent;
};

}  // namespace holostep::plugin
