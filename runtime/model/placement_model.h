// Where people put their feet, as a smooth function of the target (holostep.model/1 `placement`,
// docs/model-format.md): per step count and move, the footprint relative to a frame that moves
// from the start stance to the goal stance, as linear forms over the target's terms, and the
// spread of the captured footprints about them. Fitted from the episodes' footprints (analysis/
// model/placement_fit.cpp) and holding no per-episode value, so a model fitted aggregate-only
// (the built-in one) places feet like its people without any trial being readable from it.
//
// Canonical frame: a plan starting with the left foot. A right-footed plan is the mirror image
// (x -> -x, heading -> -heading, left <-> right) of the left-footed plan of the mirrored target.
#pragma once

#include <array>
#include <vector>

#include "runtime/core/ground_pose.h"
#include "runtime/core/stepping_types.h"
#include "runtime/model/model_terms.h"

namespace holostep::runtime {

class SteppingModel;

// One intermediate move (not a foot's last: those are each foot's final footprint) of plans with
// `count` moves: move `move` of them, in the canonical frame.
struct MovePlacement {
  int count = 0;
  int move = 0;
  int episodes = 0;      // fitted on this many
  float progress = 0.5;  // w: where along the start -> goal frame the footprint is expressed
  // The footprint in the nominal frame at w (below): x_bh, y_bh, heading_deg.
  std::array<LinearForm, 3> mean{};
  // Lower triangle of the Cholesky factor of the residuals' covariance in (x_bh, y_bh,
  // heading_deg), row-major: l00, l10, l11, l20, l21, l22.
  std::array<float, 6> spread{};
};

struct PlacementModel {
  bool fitted = false;
  // A left-footed plan turns left beyond -wide_turn_deg (goes round on its side): its planned
  // turn is gamma + 360 there.
  float wide_turn_deg = 160.0f;
  std::vector<MovePlacement> moves;
  // Where people's feet end against the start relation carried to the goal (the planner's final
  // footprints): per foot, left then right, x_bh, y_bh, heading_deg in the frame of that carried
  // footprint; the mean and the Cholesky factor of the covariance (lower triangle, row-major, 21
  // values), symmetric under mirroring. A plan with variability v moves its final footprints by v
  // times a draw from it; at variability 0 they keep the start relation exactly.
  bool final_fitted = false;
  int final_episodes = 0;
  std::array<float, 6> final_mean{};
  std::array<float, 21> final_spread{};
  // Derived by the builder: index into `moves` by [count][move], -1 where none.
  std::array<std::array<int, kMaxFootprints>, kMaxFootprints + 1> index{};
};

// The placement of a sub-model (subject index or kPopulation; a subject without its own answers
// with the population's).
const PlacementModel& placement_model(const SteppingModel& model, int subject);

// The model's move `move` of plans with `count` moves, or nullptr when it has none.
const MovePlacement* find_move(const PlacementModel& p, int count, int move);

// The nominal frame of a canonical (left-footed) request at progress w: the midpoint of the
// start feet (heading 0, the start pelvis's) moving on the straight line to its place at the goal
// while turning by the planned turn times w, carrying `foot`'s start relation to it. Poses in the
// start pelvis frame, body heights; goal = (dx_bh, dy_bh, gamma).
GroundPose nominal_footprint(const GroundPose& start_left, const GroundPose& start_right,
                             const GroundPose& goal, float planned_turn_rad, Foot foot, float w);

// A left-footed plan's turn for goal heading gamma (radians, (-pi, pi]).
float canonical_turn_rad(const PlacementModel& p, float gamma_rad);

}  // namespace holostep::runtime
