// Footprints from the model's captured exemplars (docs/planner.md): the exemplars nearest the
// request with the chosen starting foot and step count, each warped so that it starts at the
// request's feet and ends at its goal feet, blended. Internal to the planner.
#pragma once

#include <span>

#include "runtime/model/model_queries.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

struct ExemplarChoice {
  std::span<const Exemplar> exemplars;
  bool any_strategy = true;  // else only exemplars labelled `strategy`
  Strategy strategy = Strategy::kShortestPath;
  float variability = 0.0f;  // 0: blend of the nearest; 1: one drawn by its weight
  float u_pick = 0.5f;       // the uniform draw behind that pick
};

// "no_exemplar_near" when none is within the settings' distance, the first limit the blend
// breaks, or nullptr when seq holds a placement within the limits (and the exemplars' times).
const char* place_from_exemplars(const PlanContext& ctx, Foot first, int count,
                                 const ExemplarChoice& choice, MoveSequence& seq);

// Distance of an exemplar (mirrored: left and right swapped) to the request's target, in the
// settings' scales.
float exemplar_distance(const PlannerSettings& settings, const ModelTarget& request,
                        const Exemplar& e, bool mirrored);

}  // namespace holostep::runtime::detail
