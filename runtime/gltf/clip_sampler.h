// Reading one of a file's own animations and sampling it at any time (LINEAR, STEP and
// CUBICSPLINE, as the glTF spec defines them): for the layered idle clip and the naive baseline.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "runtime/motion/transform.h"

namespace holostep::runtime::gltf {

struct ClipTrack {
  int joint = -1;  // joint index (only channels on the skin's joints are kept)
  enum class Path { kTranslation, kRotation, kScale } path = Path::kRotation;
  enum class Interpolation { kLinear, kStep, kCubic } interpolation = Interpolation::kLinear;
  std::vector<float> times;
  std::vector<float> values;  // per key: 3 or 4 floats (x3 with tangents for CUBICSPLINE)
};

struct Clip {
  std::string name;
  float duration_s = 0.0f;
  std::vector<ClipTrack> tracks;
};

// Animation `index` of `model`, keeping the channels that target joints (`node_joints`: node
// index -> joint index or -1). Returns "" or the reason (bad accessors, times not increasing).
std::string read_clip(const tinygltf::Model& model, int index, const std::vector<int>& node_joints,
                      Clip* out);
// Overwrites the animated parts of `locals` (start from the rest pose) with the clip at t_s,
// looped over its duration.
void sample_clip(const Clip& clip, float t_s, std::span<JointTransform> locals);
// Index of the animation named `name` (or given as a decimal index), or -1.
int find_animation(const tinygltf::Model& model, const std::string& name);
// Index of the character's idle clip: the first animation whose name holds "idle" or
// "breathing" as a word (idle, Idle, Robot_Idle, "Breathing Idle"; not "IdleToRun"-style
// transitions, which hold more), or -1.
int find_idle_animation(const tinygltf::Model& model);

}  // namespace holostep::runtime::gltf
