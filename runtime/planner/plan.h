// A planned repositioning (schema holostep.plan/1, docs/formats.md): what the planner writes and
// the motion stage reads. Fixed capacity, no heap: a Plan is a plain value an engine can copy,
// store per agent and pass across threads.
//
// Frame: the ground frame of the request (the "take frame" of the CLI): metres, x to the
// character's right, y forward, heading counter-clockwise from +y in radians (a left turn is
// positive). Times: seconds from the start of the request (t = 0: both feet at rest at `start`).
#pragma once

#include <array>
#include <cstdint>

#include "runtime/core/ground_pose.h"
#include "runtime/core/stepping_types.h"

namespace holostep::runtime {

// Capacity of the pelvis curve (kMaxFootprints is in stepping_types.h).
inline constexpr int kMaxPelvisKeys = 2 * kMaxFootprints + 2;

// How a foot turns while it moves: lifted and placed (kNone), or turned on the ground about its
// heel or its toe (a pivot: the foot never leaves the ground far).
enum class Pivot : std::uint8_t { kNone = 0, kHeel = 1, kToe = 2 };

// One foot move: the foot leaves the ground at `lift_s` (the end of its previous stance) and its
// new stance starts at `land_s` at `pose` (the foot's reference point on the ground, see
// docs/formats.md: the ground projection of the midpoint between ankle and ball, heading = the
// yaw of ankle -> ball).
struct Footprint {
  Foot foot = Foot::kLeft;
  StepKind kind = StepKind::kForward;
  Pivot pivot = Pivot::kNone;
  GroundPose pose;
  float lift_s = 0.0f;
  float land_s = 0.0f;
};

// Where both feet and the pelvis are at rest (the start, or the end of the plan).
struct RestPose {
  GroundPose pelvis;
  GroundPose left;
  GroundPose right;
};

// The pelvis's ground trajectory: a C1 piecewise cubic Hermite curve through knots (time, pose,
// planar velocity, yaw rate); heading is unwrapped along the curve (it may leave (-pi, pi]).
// Before the first knot and after the last the pose holds. evaluate_pelvis() in pelvis_curve.h.
struct PelvisKey {
  float t_s = 0.0f;
  GroundPose pose;
  glm::vec2 velocity_mps{0.0f, 0.0f};
  float yaw_rate_radps = 0.0f;
};
struct PelvisCurve {
  int key_count = 0;
  std::array<PelvisKey, kMaxPelvisKeys> keys{};
};

// A limit or choice the planner had to change, and why (a Plan lists every one it made).
enum class Override : std::uint8_t {
  kStepCountRaised = 0,      // the requested or predicted count would break a limit
  kStartingFootChanged = 1,  // the requested starting foot cannot start without crossing
  kStrategyChanged = 2,      // the requested strategy cannot respect the limits
  // The placed footprints were moved to keep clear of obstacles (led round one, or nudged away;
  // docs/planner.md, "Obstacles"): `used` is the largest distance a footprint moved, in
  // millimetres, `requested` 0, `limit` the obstacle and part the placement came too near.
  kObstacleDetour = 3,
};
inline const char* to_string(Override o) {
  return o == Override::kStepCountRaised       ? "step_count_raised"
         : o == Override::kStartingFootChanged ? "starting_foot_changed"
         : o == Override::kStrategyChanged     ? "strategy_changed"
                                               : "obstacle_detour";
}

// Where the footprints came from: the captured exemplars of the model warped to the request, the
// model's aggregate placement (smooth functions of the target), or the rule-based placement
// (docs/planner.md); kNone for a plan with no move.
enum class Placement : std::uint8_t { kNone = 0, kExemplar = 1, kRule = 2, kAggregate = 3 };
inline const char* to_string(Placement p) {
  return p == Placement::kExemplar    ? "exemplar"
         : p == Placement::kRule      ? "rule"
         : p == Placement::kAggregate ? "aggregate"
                                      : "none";
}
inline const char* to_string(Pivot p) {
  return p == Pivot::kHeel ? "heel" : p == Pivot::kToe ? "toe" : "none";
}
struct OverrideNote {
  Override what = Override::kStepCountRaised;
  int requested = 0;  // count, or the Foot / Strategy value as an int
  int used = 0;
  // Static string naming the limit, e.g. "max_step_length_bh", or the obstacle and the part of
  // the plan that came too near it, e.g. "obstacles[2].pelvis".
  const char* limit = "";
};
inline constexpr int kMaxOverrides = 4;

// A plan executed in parts (docs/planner.md, "Re-targeting and chaining"): each re-target or
// queued goal starts a segment at `start_s`, planned from the support state there (both feet
// down, the pelvis at `start_pelvis` moving at `start_velocity_mps` / `start_yaw_rate_radps`;
// `at_rest` when the previous part had settled). Its moves are the footprints from
// `first_footprint` on; it ends at `goal`. A plan planned in one go has no segments.
struct PlanSegment {
  float start_s = 0.0f;
  int first_footprint = 0;
  bool at_rest = true;
  GroundPose start_pelvis;
  glm::vec2 start_velocity_mps{0.0f, 0.0f};
  float start_yaw_rate_radps = 0.0f;
  GroundPose goal;
};
inline constexpr int kMaxPlanSegments = 8;

struct Plan {
  float body_height_m = 1.75f;

  // The choices and the model's probabilities behind them.
  Foot starting_foot = Foot::kLeft;
  int step_count = 0;  // foot moves = footprint_count
  Strategy strategy = Strategy::kShortestPath;
  // True when `strategy` is kOther because the plan follows an exemplar the analysis labelled
  // "other" (the auto strategy may do so).
  bool strategy_from_exemplar = false;
  float p_left = 0.5f;                                  // P(starting foot = left)
  std::array<float, kMaxStepCount + 1> p_step_count{};  // index = count
  std::array<float, kStrategyCount> p_strategy{};       // index = Strategy value
  bool extrapolated = false;  // the goal lies outside the data the model was fitted on
  // False for a plan made without a model (rule-only): the probabilities are then the rule's
  // choices with probability 1.
  bool model_used = false;
  Placement placement = Placement::kNone;

  RestPose start;
  RestPose final_pose;

  int footprint_count = 0;
  std::array<Footprint, kMaxFootprints> footprints{};

  PelvisCurve pelvis;
  float duration_s = 0.0f;  // last land_s plus the settling time (docs/formats.md)

  int override_count = 0;
  std::array<OverrideNote, kMaxOverrides> overrides{};

  // 0 for a plan planned in one go; else the parts it was executed in (the first from `start`).
  int segment_count = 0;
  std::array<PlanSegment, kMaxPlanSegments> segments{};

  // Echo of the request's randomness, so a plan says how it was drawn.
  std::uint64_t seed = 0;
  float variability = 0.0f;
};

}  // namespace holostep::runtime
