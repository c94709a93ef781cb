// The planner's own tunables (not limits): how the rule-based placement spreads the moves, how
// exemplars are matched and blended, how the pelvis curve is shaped, and the timing the planner
// uses when it has no model. docs/planner.md says where each value comes from.
#pragma once

namespace holostep::runtime {

struct PlannerSettings {
  // Rule-based placement. The j-th of n moves reaches progress s = 1 - (1 - (j + 1) / (n - 1))^p
  // of the way (the last two moves close at s = 1): p > 1 front-loads the repositioning, as
  // people do (their first move turns about half of a 180 degree turn).
  float progress_exponent = 1.6f;
  // line_of_sight: the progress is shared between the turn toward the target's bearing, the walk
  // and the turn to the goal heading in proportion to each one's effort (metres walked, and
  // turn_travel_bh_per_rad body heights per radian turned: the exchange rate the candidates'
  // nearness uses too), so a phase with nothing to do gets no moves and raising the count adds
  // moves where the work is. Below los_min_distance_bh the bearing is undefined and the geometry
  // is that of shortest_path.
  float turn_travel_bh_per_rad = 0.11f;
  float los_min_distance_bh = 0.05f;
  // A turn wider than this (either way) goes toward the starting foot's side: people turning
  // about 180 degrees open with the foot on the side they turn to.
  float wide_turn_deg = 160.0f;
  // A move that would crowd the other foot may instead land this much farther from it.
  float rule_outward_bh = 0.04f;

  // Rule-only choices (no model): the step count is the smallest for which no move is longer
  // than rule_step_bh nor turns more than rule_step_turn_deg; the starting foot is the turn's
  // side beyond rule_turn_side_deg, else the side of the displacement.
  float rule_step_bh = 0.25f;
  float rule_step_turn_deg = 90.0f;
  float rule_turn_side_deg = 10.0f;

  // Exemplars: distance to a request = hypot(d_position / exemplar_scale_bh, d_gamma /
  // exemplar_scale_deg); only those within exemplar_max_distance count, the nearest
  // exemplar_blend_count are blended with weights exp(-distance^2 / 2). Mirrored exemplars
  // (left <-> right) count too when mirror_exemplars.
  // Chosen on the EPFL development trials with models fitted on the other folds
  // (docs/planner.md): a wider neighbourhood blends more people and keeps more of their counts;
  // beyond 1.5 the error does not change (within 1 mm) and the search reads more exemplars.
  float exemplar_scale_bh = 0.2f;
  float exemplar_scale_deg = 45.0f;
  float exemplar_max_distance = 1.5f;
  int exemplar_blend_count = 8;  // at most 8
  bool mirror_exemplars = true;

  // A move is a pivot when its reference point travels less than pivot_max_move_bh (the model's
  // step-kind rule: the seed's micro-step distance, so a pivot is mostly rotation); it turns about
  // the heel or the toe, whichever moves less.
  float pivot_max_move_bh = 0.07f;

  // Pelvis curve (pelvis_keys.h): in the middle of each swing the pelvis is weight_shift_fraction
  // of the way (across its front) from the stance pelvis toward the stance foot. Its heading needs
  // no lead of its own: the curve turns smoothly from one stance to the next, so it has begun to
  // turn before each foot leaves (top-down order).
  float weight_shift_fraction = 0.3f;

  // A goal this close to the start needs no move (auto step count 0).
  float rest_tolerance_m = 0.001f;
  float rest_tolerance_deg = 0.1f;

  // The default start's distance between the feet without a model (with one: the median of its
  // rest_foot_gap_bh): the median of the EPFL development takes' first stances.
  float prior_rest_gap_bh = 0.136f;

  // Timing without a model: medians of the EPFL subject-12 development takes (docs/planner.md).
  float prior_first_lift_s = 0.70f;
  float prior_swing_s = 0.55f;
  float prior_double_support_s = 0.15f;
  float prior_settle_s = 0.70f;
};

}  // namespace holostep::runtime
