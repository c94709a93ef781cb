// Static strings naming the fields of a request's obstacles ("obstacles[3]",
// "obstacles[3].radius_m", "obstacles[3].pelvis"): PlanResult::field and OverrideNote::limit are
// static strings, so a plan call names an obstacle without building text. Internal to the
// planner.
#pragma once

#include <string_view>

namespace holostep::runtime::detail {

// `member` is "" (the obstacle itself) or one of shape, centre_m, radius_m, vertices_m,
// footprint, swing, pelvis; an index outside 0 .. kMaxObstacles - 1 or another member gives
// "obstacles".
const char* obstacle_field(int index, std::string_view member);

// The static string equal to `text` among those obstacle_field gives, or nullptr.
const char* find_obstacle_field(std::string_view text);

}  // namespace holostep::runtime::detail
