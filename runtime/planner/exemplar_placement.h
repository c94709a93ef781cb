// Footprints from the model's captured exemplars (docs/planner.md): the exemplars nearest the
// request with the chosen starting foot and step count, each warped so that it starts at the
// request's feet and ends at its goal feet, blended. Internal to the planner.
#pragma once

#include <array>
#include <span>

#include "runtime/model/model_queries.h"
#include "runtime/model/stepping_model.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

struct ExemplarChoice {
  std::span<const Exemplar> exemplars;
  // The model's compact copy of each exemplar's target and count (SteppingModel::exemplar_keys,
  // beside `exemplars`), so that the search reads 48 bytes an exemplar; empty: read the exemplars.
  std::span<const KnnPoint> keys;
  bool any_strategy = true;  // else only exemplars labelled `strategy` ...
  Strategy strategy = Strategy::kShortestPath;
  bool fall_back_to_any = false;  // ... or, when none of them is near, of any label
  float variability = 0.0f;       // 0: blend of the nearest; 1: one drawn by its weight
  float u_pick = 0.5f;            // the uniform draw behind that pick
};

inline constexpr int kMaxBlend = 8;

// An exemplar offered for a plan: its index, whether it is mirrored (left and right swapped), and
// its squared distance to the request.
struct Candidate {
  int index = -1;
  bool mirrored = false;
  float distance = 0.0f;
};
// The nearest few, kept sorted by squared distance (ties: the earlier exemplar, then the
// unmirrored one, so the choice is deterministic).
struct Nearest {
  std::array<Candidate, kMaxBlend> best{};
  int kept = 0;
  void offer(int want, int index, bool mirrored, float d2);
};
// The exemplars near a request that start with one foot, by step count: found in one pass over
// the model's exemplars, then used for every count the planner tries.
struct ExemplarPool {
  std::array<Nearest, kMaxFootprints + 1> labelled;  // with the wanted label
  std::array<Nearest, kMaxFootprints + 1> any;       // of any label
};
void find_exemplars(const PlanContext& ctx, Foot first, const ExemplarChoice& choice,
                    ExemplarPool& pool);

// "no_exemplar_near" when none is within the settings' distance, the first limit the blend
// breaks, or nullptr when seq holds a placement within the limits (and the exemplars' times).
const char* place_from_exemplars(const PlanContext& ctx, Foot first, int count,
                                 const ExemplarChoice& choice, const ExemplarPool& pool,
                                 MoveSequence& seq);

// Distance of an exemplar (mirrored: left and right swapped) to the request's target, in the
// settings' scales.
float exemplar_distance(const PlannerSettings& settings, const ModelTarget& request,
                        const Exemplar& e, bool mirrored);
float exemplar_distance2(const PlannerSettings& settings, const ModelTarget& request,
                         const Exemplar& e, bool mirrored);

}  // namespace holostep::runtime::detail
