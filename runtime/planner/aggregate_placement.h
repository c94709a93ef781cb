// Footprints from a model's aggregate placement (runtime/model/placement_model.h): each
// intermediate move where the model's smooth function of the target puts it, relative to the
// frame moving from the start stance to the goal stance; each foot's last move its final
// footprint. With variability v, each move moves v times a draw from the captured footprints'
// spread about that function. Internal to the planner.
#pragma once

#include <cstdint>

#include "runtime/model/placement_model.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

// "no_placement_model" when the model has no function for some move of `count` (or count < 3:
// each foot's final footprint is all there is, the rules' placement), the first limit the
// placement breaks (after trying it without the spread), or nullptr with `seq` filled.
const char* place_from_aggregate(const PlanContext& ctx, Foot first, int count,
                                 const PlacementModel& model, float variability, std::uint64_t seed,
                                 MoveSequence& seq);

// With variability v > 0 and a model that holds where people's feet end: each final footprint
// moved by v times a draw from that spread (one draw per plan), unless the final stance would
// then break a limit. At v = 0 the final footprints keep the start relation exactly. True when
// they moved.
bool vary_final_stance(PlanContext& ctx, const PlacementModel& model, float variability,
                       std::uint64_t seed);

}  // namespace holostep::runtime::detail
