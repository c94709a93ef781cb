// The rule-based placement (docs/planner.md): the feet follow a pelvis path chosen by the
// strategy, each move at a front-loaded share of the way, each foot keeping its start offset from
// that path's pelvis. Internal to the planner.
#pragma once

#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

// The goal's turn as a plan starting with `first` turns it (unwrapped, radians): the wrapped goal
// heading, or, beyond wide_turn_deg, the way round on the starting foot's side.
float planned_turn_rad(const PlanContext& ctx, Foot first);

// Places `count` moves starting with `first` along `strategy` (kOther is not a rule geometry and
// is treated as kShortestPath). Returns the first limit the result breaks, or nullptr.
const char* place_by_rule(const PlanContext& ctx, Foot first, int count, Strategy strategy,
                          MoveSequence& seq);

// True when the goal stance equals the start stance within the settings' rest tolerance.
bool goal_is_start(const PlanContext& ctx);

}  // namespace holostep::runtime::detail
