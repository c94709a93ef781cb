// Nudging the moves that come too near an obstacle (docs/planner.md, "Obstacles"): the footprints
// behind one breach are moved straight away from the obstacle by the breach's deficit, so that a
// placement which clears most obstacles can clear the rest without a new placement. Each foot's
// last move (its goal footprint) never moves. Internal to the planner.
#pragma once

#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

// One nudge for `breach`, found on `seq` (start pelvis frame, obstacles prepared in it): a
// footprint too near moves; a swing too near moves its ends that can (in proportion to how
// near each is to the point of the swing nearest the obstacle); a pelvis too near moves both
// feet of the stance whose pelvis is nearest the obstacle. Each by the deficit plus `slack_m`.
// False when nothing behind the breach can move.
bool nudge(const PlanContext& ctx, const PreparedObstacles& obstacles,
           const ClearanceBreach& breach, float slack_m, MoveSequence& seq);

}  // namespace holostep::runtime::detail
