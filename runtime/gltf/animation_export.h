// Writing motion into a character's glTF document: the plan's animation (`holostep`), or the
// naive baseline engines use today (the root carried along the plan while one of the
// character's own clips, or its rest pose, plays), and the document as GLB bytes.
#pragma once

#include <string>
#include <vector>

#include "runtime/gltf/gltf_character.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/motion/plan_timeline.h"

namespace holostep::runtime::gltf {

struct ExportOptions {
  float fps = 60.0f;
  std::string animation_name = "holostep";
  // Keep the character's own animations (an animation already named `animation_name` is
  // replaced either way).
  bool keep_clips = true;
};

struct ExportSummary {
  int key_count = 0;
  int channel_count = 0;
  float duration_s = 0.0f;
  int reach_limited_keys = 0;  // keys where an IK softened the reach (a foot may slip)
  float max_reach_fraction = 0.0f;
  float min_knee_flexion_deg = 0.0f;
  float max_knee_flexion_deg = 0.0f;
};

// The key times of a plan: the 1/fps grid from 0 to the duration (the duration itself
// included), plus every lift_s and land_s; strictly increasing (a grid time within 0.1 ms of a
// lift or land time gives way to it).
std::vector<float> plan_key_times(const Plan& plan, const PlanTimeline& timeline, float fps);

// Adds the plan's animation (LINEAR; rotation of every driven joint, translation of the root
// motion joint, the pelvis and any ankle that does not hang below its knee). Returns "" or why.
std::string add_plan_animation(CharacterFile& file, const Plan& plan,
                               const MotionSettings& settings, const ExportOptions& options,
                               ExportSummary* summary);

// Adds the naive baseline as animation `options.animation_name`: the character's clip
// `clip_name` looped ("" = its rest pose: an idle that does not move), its skeleton root carried
// rigidly along the plan's pelvis trajectory, the clip's own horizontal root travel removed
// (in place, as an engine's capsule carries it). Same key times as the plan's animation.
std::string add_baseline_animation(CharacterFile& file, const Plan& plan,
                                   const std::string& clip_name, const ExportOptions& options);

// The document as one self-contained GLB (buffers merged; images passed through).
std::string to_glb(CharacterFile& file, std::string* bytes);

}  // namespace holostep::runtime::gltf
