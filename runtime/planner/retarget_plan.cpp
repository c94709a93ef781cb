#include "runtime/planner/retarget_plan.h"

#include <algorithm>
#include <cmath>

#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan_service.h"

namespace holostep::runtime {
namespace {

int clamped_count(int n, int cap) { return std::clamp(n, 0, cap); }

// Footprints of `plan` whose swing has begun by `now_s` (lift before now): they are committed.
int committed_moves(const Plan& plan, float now_s) {
  const int n = clamped_count(plan.footprint_count, kMaxFootprints);
  int k = 0;
  while (k < n && plan.footprints[k].lift_s < now_s) ++k;
  return k;
}

PlanResult fail(std::string& error, PlanStatus status, const char* field, const std::string& why) {
  error = std::string(to_string(status)) + ": " + why + " (" + field + ")";
  return {status, field};
}

// The executed plan's segments, with the implicit first one of a plan planned in one go.
int segments_of(const Plan& plan, std::array<PlanSegment, kMaxPlanSegments>& out) {
  const int n = clamped_count(plan.segment_count, kMaxPlanSegments);
  if (n > 0) {
    out = plan.segments;
    return n;
  }
  PlanSegment first;
  first.start_pelvis = plan.start.pelvis;
  first.goal = plan.final_pose.pelvis;
  out[0] = first;
  return 1;
}

}  // namespace

float retarget_switch_time(const Plan& executed, float now_s) {
  const float now = std::max(now_s, 0.0f);
  const int k = committed_moves(executed, now);
  // At most one foot is in the air at a time: only the last committed move can still be.
  if (k > 0 && executed.footprints[k - 1].land_s > now) return executed.footprints[k - 1].land_s;
  return now;
}

std::string RetargetPlanJob::Validate() const {
  if (executed == nullptr) return "no executed plan";
  if (output == nullptr) return "no output plan";
  if (output == executed) return "the output is the executed plan";
  if (!queued && !std::isfinite(now_s)) return "now_s is not a finite number";
  return "";
}

PlanResult RetargetPlanJob::Run(std::string& error) const {
  const std::string invalid = Validate();
  if (!invalid.empty()) {
    return fail(error, output == nullptr ? PlanStatus::kNoOutput : PlanStatus::kNonFiniteInput,
                "now_s", invalid);
  }
  const Plan& old = *executed;
  const int old_moves = clamped_count(old.footprint_count, kMaxFootprints);
  // The switch: a queued goal follows the last touch-down; a new goal waits for the swing in
  // the air to land (it is committed) or starts now.
  float cut = 0.0f;
  if (queued) {
    cut = old_moves > 0 ? old.footprints[old_moves - 1].land_s : 0.0f;
  } else {
    cut = retarget_switch_time(old, now_s);
  }
  // The support state at the switch must be a stance the planner can start from; a pivot or a
  // crossing stance of a turn may not be (feet too close, crossed): then the executed plan's
  // next move is committed too and the switch is its touch-down.
  int kept = 0;
  bool at_rest = false;
  PelvisSample pelvis;
  Plan part;
  for (;;) {
    kept = committed_moves(old, cut);
    at_rest = cut >= old.duration_s;
    RestPose start;
    start.left = old.start.left;
    start.right = old.start.right;
    for (int j = 0; j < kept; ++j) {
      (old.footprints[j].foot == Foot::kLeft ? start.left : start.right) = old.footprints[j].pose;
    }
    pelvis = evaluate_pelvis(old.pelvis, cut);
    start.pelvis = pelvis.pose;

    PlanRequestSpec spec = request;
    spec.request.start = start;
    spec.has_start = true;
    spec.request.goal = goal;
    spec.request.goal_frame = GoalFrame::kWorld;
    // In motion, the foot that has stood longest steps next (the other just landed); in the
    // lead-in, the foot the weight is already shifting off.
    if (!at_rest && spec.request.options.starting_foot == FootOption::kAuto) {
      if (kept > 0) {
        spec.request.options.starting_foot =
            old.footprints[kept - 1].foot == Foot::kLeft ? FootOption::kRight : FootOption::kLeft;
      } else if (old_moves > 0) {
        spec.request.options.starting_foot =
            old.footprints[0].foot == Foot::kLeft ? FootOption::kLeft : FootOption::kRight;
      }
    }
    const PlanResult planned = plan_from_spec(spec, model, settings, part, error);
    if (planned.ok()) break;
    const bool bad_stance = planned.status == PlanStatus::kFeetOverlapping ||
                            planned.status == PlanStatus::kFeetCrossed ||
                            planned.status == PlanStatus::kStartOutsideLimits;
    if (!bad_stance || kept >= old_moves) return planned;
    cut = old.footprints[kept].land_s;
  }

  const int part_moves = clamped_count(part.footprint_count, kMaxFootprints);
  if (kept + part_moves > kMaxFootprints) {
    return fail(error, PlanStatus::kNoFeasiblePlan, "goal_queue",
                "the executed plan's " + std::to_string(kept) + " moves and the new goal's " +
                    std::to_string(part_moves) + " exceed the " + std::to_string(kMaxFootprints) +
                    " footprints a plan holds; let the character stop, then plan from rest");
  }
  std::array<PlanSegment, kMaxPlanSegments> segments{};
  int segment_count = segments_of(old, segments);
  // Segments that had not started by the switch are replaced.
  while (segment_count > 1 && segments[segment_count - 1].start_s >= cut) --segment_count;
  if (segment_count >= kMaxPlanSegments) {
    return fail(error, PlanStatus::kNoFeasiblePlan, "goal_queue",
                "more than " + std::to_string(kMaxPlanSegments) + " goals in one chain");
  }

  // The new part's clock: from rest it keeps the planner's timing (its first lift after the
  // reaction the model gives); in motion its first lift follows the switch after the double
  // support the planner would leave between two moves (no stop in between).
  // Before the executed plan's first lift the character was already preparing to lift then:
  // the new part lifts no earlier (the motion's weight shift toward it has begun as it was).
  float shift = cut;
  if (!at_rest && part_moves > 0) {
    float first_lift = cut + settings.prior_double_support_s;
    if (kept == 0 && old_moves > 0) first_lift = std::max(first_lift, old.footprints[0].lift_s);
    shift = first_lift - part.footprints[0].lift_s;
  }

  Plan out = old;
  out.footprint_count = kept + part_moves;
  out.step_count = out.footprint_count;
  for (int j = 0; j < part_moves; ++j) {
    Footprint fp = part.footprints[j];
    fp.lift_s += shift;
    fp.land_s += shift;
    out.footprints[kept + j] = fp;
  }
  for (int j = kept + part_moves; j < kMaxFootprints; ++j) out.footprints[j] = Footprint{};

  // The pelvis: the executed curve up to the switch (the Hermite span cut at the switch is the
  // same cubic, its end value and slope being the curve's own there), a knot at the switch with
  // the curve's velocity, then the new part's knots after its start.
  PelvisCurve curve;
  int keys = 0;
  const int old_keys = clamped_count(old.pelvis.key_count, kMaxPelvisKeys);
  for (int k = 0; k < old_keys && old.pelvis.keys[k].t_s < cut; ++k) {
    curve.keys[keys++] = old.pelvis.keys[k];
  }
  curve.keys[keys++] = {cut, pelvis.pose, pelvis.velocity_mps, pelvis.yaw_rate_radps};
  const int new_keys = clamped_count(part.pelvis.key_count, kMaxPelvisKeys);
  const float duration = part_moves > 0 ? part.duration_s + shift : cut + settings.prior_settle_s;
  if (keys + std::max(new_keys - 1, 1) > kMaxPelvisKeys) {
    return fail(
        error, PlanStatus::kNoFeasiblePlan, "goal_queue",
        "the chained pelvis curve needs more than " + std::to_string(kMaxPelvisKeys) + " keys");
  }
  if (part_moves > 0) {
    for (int k = 1; k < new_keys; ++k) {
      PelvisKey key = part.pelvis.keys[k];
      key.t_s += shift;
      curve.keys[keys++] = key;
    }
  } else {
    // No move: the pelvis settles over the feet where they stand.
    PelvisKey last{duration, part.final_pose.pelvis, {0.0f, 0.0f}, 0.0f};
    last.pose.heading_rad =
        pelvis.pose.heading_rad + wrap_angle(last.pose.heading_rad - pelvis.pose.heading_rad);
    curve.keys[keys++] = last;
  }
  curve.key_count = keys;
  out.pelvis = curve;
  out.duration_s = duration;
  out.final_pose = part.final_pose;
  for (int i = 0; i < part.override_count && out.override_count < kMaxOverrides; ++i) {
    out.overrides[out.override_count++] = part.overrides[i];
  }

  PlanSegment seg;
  seg.start_s = cut;
  seg.first_footprint = kept;
  seg.at_rest = at_rest;
  seg.start_pelvis = pelvis.pose;
  seg.start_velocity_mps = at_rest ? glm::vec2{0.0f, 0.0f} : pelvis.velocity_mps;
  seg.start_yaw_rate_radps = at_rest ? 0.0f : pelvis.yaw_rate_radps;
  seg.goal = goal;
  segments[segment_count++] = seg;
  out.segment_count = segment_count;
  out.segments = segments;
  *output = out;
  error.clear();
  return {};
}

}  // namespace holostep::runtime
