// Choosing the plan among obstacles (docs/planner.md, "Obstacles"): the variants (starting foot,
// strategy, step count) in order of nearness to the model's choice, each placed as the planner
// places it without obstacles, then, when none is clear as placed (or the straight way is
// blocked), the nearest ones led round the obstacle in the way (obstacle_detour.h) and nudged
// (obstacle_nudge.h). The first that keeps every clearance and every human limit is the plan.
// Internal to the planner.
#pragma once

#include <array>
#include <cstddef>

#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_assembly.h"
#include "runtime/planner/plan_request.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_context.h"
#include "runtime/planner/planner_core.h"

namespace holostep::runtime::detail {

// One placement of a variant as the planner makes it without obstacles (planner_core.cpp).
class VariantPlacer {
 public:
  // nullptr with `seq`, `placement` and `label` filled, or the first limit the placement breaks.
  // Pass 1 admits null moves (the one documented exception, docs/planner.md).
  virtual const char* place(int pass, Foot foot, int count, Strategy strategy, MoveSequence& seq,
                            Placement& placement, Strategy& label) const = 0;

 protected:
  VariantPlacer() = default;
  VariantPlacer(const VariantPlacer&) = default;
  VariantPlacer& operator=(const VariantPlacer&) = default;
  ~VariantPlacer() = default;
};

struct Variant {
  Foot foot = Foot::kLeft;
  Strategy strategy = Strategy::kShortestPath;
  int count = 0;
};

// How many variants the search places at most: as placed, and then to be moved (each costs a
// placement and, when its footprints are clear, an assembly: about a microsecond).
inline constexpr int kAsPlacedVariants = 8;
inline constexpr int kMaxVariantsDetoured = 8;
// Counts are raised by at most this many moves from the chosen one (without obstacles the
// limits raise a count by at most 6 over goals to 0.7 m, every 15 degrees of bearing and 5 of
// turn, every forced strategy and foot, with the rules or the built-in model).
inline constexpr int kMaxAddedMoves = 8;
// Every variant there can be: 2 feet, 3 strategy labels, 17 counts.
inline constexpr std::size_t kVariantCapacity = std::size_t{2} * 3 * (kMaxFootprints + 1);

struct ObstacleProblem {
  const PlanContext* ctx = nullptr;  // the request in the start pelvis frame
  const PlanRequest* request = nullptr;
  GroundPose goal_world;
  const HumanLimits* limits = nullptr;
  const ModelAnswers* answers = nullptr;
  TimingSource timing;
  Variant chosen;  // forced or drawn, as without obstacles
  bool foot_forced = false;
  bool strategy_forced = false;
  bool count_forced = false;
  const VariantPlacer* placer = nullptr;
};

// The candidate variants in the order the search tries them: the chosen one first; then those
// that change no forced option; then by the model's probability P(foot) P(strategy) P(count),
// the more likely first; ties (the rules' zeros) by how many of the three choices differ from
// the chosen ones, then by the fewer moves added; then left before right, and line of sight,
// shortest path, other. Counts are only raised from the chosen one (as for the limits), by at
// most kMaxAddedMoves; the label "other" is a candidate only when it is the chosen strategy.
// Returns how many.
int order_variants(const ObstacleProblem& problem, std::array<Variant, kVariantCapacity>& order);

// Plans the problem clear of the request's obstacles. `plan` holds the probabilities and the
// echo of the request (as planner_core.cpp fills them); on success its choices, overrides,
// footprints and pelvis are filled. kNoClearPlan names the obstacle (and the part) nearest to
// the first variant that could be placed; kNoFeasiblePlan when no variant keeps the limits.
PlanResult plan_among_obstacles(const ObstacleProblem& problem, Plan& plan);

}  // namespace holostep::runtime::detail
