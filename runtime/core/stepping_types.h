// The vocabulary the model, the planner and the motion share: which foot, which strategy, which
// kind of step. Values are stable: the C ABI (plugin/) and the file formats use them.
#pragma once

#include <cstdint>

namespace holostep::runtime {

// Capacity of a plan and of a captured exemplar: foot moves (what a take calls step_count). Step
// counts a model can give a probability to: 0 .. kMaxStepCount.
inline constexpr int kMaxFootprints = 16;
inline constexpr int kMaxStepCount = kMaxFootprints;

enum class Foot : std::uint8_t { kLeft = 0, kRight = 1 };
inline const char* to_string(Foot f) { return f == Foot::kLeft ? "left" : "right"; }
inline Foot other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

// As the analysis labels a take (holostep.take/1 `strategy`).
enum class Strategy : std::uint8_t { kLineOfSight = 0, kShortestPath = 1, kOther = 2 };
inline constexpr int kStrategyCount = 3;
inline const char* to_string(Strategy s) {
  return s == Strategy::kLineOfSight    ? "line_of_sight"
         : s == Strategy::kShortestPath ? "shortest_path"
                                        : "other";
}

// A foot move, by its displacement in the body frame of the stance foot's partner before the
// move (docs/model-format.md gives the exact rule): mostly forward, mostly sideways, mostly
// backward, or mostly rotation (a pivot).
enum class StepKind : std::uint8_t { kForward = 0, kSide = 1, kBack = 2, kPivot = 3 };
inline constexpr int kStepKindCount = 4;
inline const char* to_string(StepKind k) {
  return k == StepKind::kForward ? "forward"
         : k == StepKind::kSide  ? "side"
         : k == StepKind::kBack  ? "back"
                                 : "pivot";
}

}  // namespace holostep::runtime
