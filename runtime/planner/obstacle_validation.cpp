#include "runtime/planner/obstacle_validation.h"

#include <cmath>

#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/obstacle_fields.h"
#include "runtime/planner/obstacle_geometry.h"

namespace holostep::runtime::detail {
namespace {

bool clearance_ok(float bh) { return std::isfinite(bh) && bh >= 0.0f && bh <= kMaxClearanceBh; }

}  // namespace

PlanResult validate_obstacles(const PlanRequest& r, const HumanLimits& limits) {
  const ObstacleClearances& c = r.clearances;
  if (!clearance_ok(c.footprint_bh)) return {PlanStatus::kBadObstacle, "clearances.footprint_bh"};
  if (!clearance_ok(c.swing_bh)) return {PlanStatus::kBadObstacle, "clearances.swing_bh"};
  if (!clearance_ok(c.pelvis_bh)) return {PlanStatus::kBadObstacle, "clearances.pelvis_bh"};
  const ObstacleSet& set = r.obstacles;
  if (set.count < 0 || set.count > kMaxObstacles) {
    return {PlanStatus::kBadObstacle, "obstacles.count"};
  }
  for (int i = 0; i < set.count; ++i) {
    const ObstacleCheck check = check_obstacle(set.items[i], limits.max_coordinate_m);
    if (check.ok()) continue;
    const PlanStatus status = check.fault == ObstacleFault::kNonFinite ? PlanStatus::kNonFiniteInput
                              : check.fault == ObstacleFault::kCoordinateOutOfRange
                                  ? PlanStatus::kCoordinateOutOfRange
                                  : PlanStatus::kBadObstacle;
    return {status, obstacle_field(i, check.member)};
  }
  for (int i = 0; i < set.count; ++i) {
    const StartDistances d = start_distances(set.items[i], r.start);
    if (!(d.feet_m > kStartSlack_m) || !(d.pelvis_m > kStartSlack_m)) {
      return {PlanStatus::kStartInObstacle, obstacle_field(i, "")};
    }
  }
  return {};
}

}  // namespace holostep::runtime::detail
