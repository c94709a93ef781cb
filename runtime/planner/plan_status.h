// Why a plan request was refused: one code per reason, a fixed message for each and the request
// field at fault. Values are stable (the C ABI passes them on).
#pragma once

#include <cstdint>

namespace holostep::runtime {

enum class PlanStatus : std::uint8_t {
  kOk = 0,
  kNoOutput = 1,               // the job has no Plan to write into
  kNonFiniteInput = 2,         // a NaN or infinite number in the request
  kBodyHeightNotPositive = 3,  // body height <= 0
  kBodyHeightImplausible = 4,  // outside [min_body_height_m, max_body_height_m]
  kCoordinateOutOfRange = 5,   // |coordinate| beyond max_coordinate_m (float rounding)
  kFeetCrossed = 6,            // the left foot is not left of the right foot at the start
  kFeetOverlapping = 7,        // the foot outlines intersect at the start
  kStartOutsideLimits = 8,     // start feet too far apart, too far turned, or far from the pelvis
  kGoalTooFar = 9,             // the goal is beyond max_goal_distance_bh: use locomotion
  kBadOption = 10,             // an option out of range (step count, variability, enum, subject)
  kBadLimits = 11,             // a limit that is not finite or not in its range
  kNoFeasiblePlan = 12,        // no plan of at most kMaxFootprints moves respects the limits
  kNoClearPlan = 13,           // no variant tried keeps every obstacle clearance (obstacles.h)
  kBadObstacle = 14,           // an obstacle that is not valid, or more than kMaxObstacles
  kStartInObstacle = 15,       // the start pelvis or a start foot stands inside an obstacle
};

// "ok", "non_finite_input", ... (stable identifiers, used in JSON).
const char* to_string(PlanStatus status);
// A sentence saying what is wrong and what to do.
const char* message(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kOk;
  const char* field = "";  // static string naming the request field or limit at fault, or ""
  bool ok() const { return status == PlanStatus::kOk; }
};

}  // namespace holostep::runtime
