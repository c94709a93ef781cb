#include "runtime/planner/exemplar_placement.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

constexpr int kMaxBlend = 4;
// Heading change counts as this much travel when a foot's progress along its own path is
// measured (body heights per radian: the stance criterion's rotation weight).
constexpr float kTurnTravelBhPerRad = 0.11f;

struct Candidate {
  int index = -1;
  bool mirrored = false;
  float distance = 0.0f;
};

ExemplarFootprint mirror(const ExemplarFootprint& f) {
  ExemplarFootprint m = f;
  m.foot = other(f.foot);
  m.x_bh = -f.x_bh;
  m.heading_rad = -f.heading_rad;
  return m;
}

GroundPose pose_bh(const ExemplarFootprint& f) { return {{f.x_bh, f.y_bh}, f.heading_rad}; }

// The exemplar's moves alternate from its starting foot (the planner's structure).
bool alternates(const Exemplar& e) {
  if (e.footprint_count != e.step_count || e.footprint_count < 2 ||
      e.footprint_count > kMaxFootprints) {
    return false;
  }
  for (int k = 0; k < e.footprint_count; ++k) {
    if (e.footprints[k].foot != foot_of_move(e.starting_foot, k)) return false;
  }
  return true;
}

// One exemplar warped to the request: poses in the start pelvis frame (metres) and its times.
void warp(const PlanContext& ctx, const Exemplar& e, bool mirrored, MoveSequence& seq) {
  const float bh = ctx.body_height_m;
  const int n = e.footprint_count;
  std::array<ExemplarFootprint, kMaxFootprints> moves{};
  for (int k = 0; k < n; ++k) moves[k] = mirrored ? mirror(e.footprints[k]) : e.footprints[k];
  std::array<GroundPose, 2> start_e = {pose_bh(mirrored ? mirror(e.start_right) : e.start_left),
                                       pose_bh(mirrored ? mirror(e.start_left) : e.start_right)};
  const float sign = mirrored ? -1.0f : 1.0f;
  const GroundPose goal_e{
      {sign * static_cast<float>(e.target.dx_bh), static_cast<float>(e.target.dy_bh)},
      sign * static_cast<float>(e.target.gamma_deg) / kDegPerRad};
  const glm::vec2 goal_r = ctx.goal.position / bh;
  // The request turns the same way round as the exemplar (a 179 degree exemplar for a -179
  // degree goal turns 181 degrees).
  const float turn_r = goal_e.heading_rad + wrap_angle(ctx.goal.heading_rad - goal_e.heading_rad);
  std::array<GroundPose, 2> offset{};
  for (int f = 0; f < 2; ++f) {
    offset[f] = {ctx.offset[f].position / bh, ctx.offset[f].heading_rad};
  }

  // Each foot's final relation to the goal in the exemplar, and its path length.
  std::array<GroundPose, 2> final_e = start_e;
  std::array<float, 2> total = {0.0f, 0.0f};
  std::array<GroundPose, 2> prev = start_e;
  std::array<int, 2> moves_of = {0, 0};
  for (int k = 0; k < n; ++k) {
    const int f = index(moves[k].foot);
    const GroundPose p = pose_bh(moves[k]);
    total[f] += glm::length(p.position - prev[f].position) +
                kTurnTravelBhPerRad * std::abs(wrap_angle(p.heading_rad - prev[f].heading_rad));
    prev[f] = p;
    final_e[f] = p;
    ++moves_of[f];
  }
  for (int f = 0; f < 2; ++f) final_e[f] = relative(goal_e, final_e[f]);

  std::array<float, 2> done = {0.0f, 0.0f};
  std::array<int, 2> seen = {0, 0};
  prev = start_e;
  for (int k = 0; k < n; ++k) {
    const int f = index(moves[k].foot);
    const GroundPose p = pose_bh(moves[k]);
    done[f] += glm::length(p.position - prev[f].position) +
               kTurnTravelBhPerRad * std::abs(wrap_angle(p.heading_rad - prev[f].heading_rad));
    prev[f] = p;
    ++seen[f];
    seq.lift_s[k] = moves[k].lift_s;
    seq.land_s[k] = moves[k].land_s;
    if (seen[f] == moves_of[f]) {  // the foot's last move: exactly its goal pose
      seq.pose[k] = ctx.final_pose[f];
      continue;
    }
    const float w = total[f] > 1e-6f
                        ? done[f] / total[f]
                        : static_cast<float>(seen[f]) / static_cast<float>(moves_of[f]);
    const GroundPose along_e{goal_e.position * w, goal_e.heading_rad * w};
    const GroundPose along_r{goal_r * w, turn_r * w};
    GroundPose local = relative(along_e, p);
    local.position += (1.0f - w) * (offset[f].position - start_e[f].position) +
                      w * (offset[f].position - final_e[f].position);
    local.heading_rad += (1.0f - w) * wrap_angle(offset[f].heading_rad - start_e[f].heading_rad) +
                         w * wrap_angle(offset[f].heading_rad - final_e[f].heading_rad);
    const GroundPose r = compose(along_r, local);
    seq.pose[k] = {r.position * bh, r.heading_rad};
  }
  seq.timed = true;
  seq.first_lift_s = e.first_lift_s;
  seq.settle_s = e.settle_s;
}

// seq = (1 - t) * seq + t * other, poses and times; headings the short way round.
void mix(MoveSequence& seq, const MoveSequence& with, float t) {
  for (int k = 0; k < seq.count; ++k) {
    seq.pose[k].position += t * (with.pose[k].position - seq.pose[k].position);
    seq.pose[k].heading_rad =
        wrap_angle(seq.pose[k].heading_rad +
                   t * wrap_angle(with.pose[k].heading_rad - seq.pose[k].heading_rad));
    seq.lift_s[k] += t * (with.lift_s[k] - seq.lift_s[k]);
    seq.land_s[k] += t * (with.land_s[k] - seq.land_s[k]);
  }
  seq.first_lift_s += t * (with.first_lift_s - seq.first_lift_s);
  seq.settle_s += t * (with.settle_s - seq.settle_s);
}

void restore_finals(const PlanContext& ctx, MoveSequence& seq) {
  // The last move of each foot (the final two) is exactly its goal pose, whatever the blend.
  for (int k = std::max(seq.count - 2, 0); k < seq.count; ++k) {
    seq.pose[k] = ctx.final_pose[index(foot_of_move(seq.first, k))];
  }
}

}  // namespace

float exemplar_distance(const PlannerSettings& settings, const ModelTarget& request,
                        const Exemplar& e, bool mirrored) {
  const double sign = mirrored ? -1.0 : 1.0;
  const double dx = request.dx_bh - sign * e.target.dx_bh;
  const double dy = request.dy_bh - e.target.dy_bh;
  double dg = std::remainder(request.gamma_deg - sign * e.target.gamma_deg, 360.0);
  const double p = std::hypot(dx, dy) / settings.exemplar_scale_bh;
  dg /= settings.exemplar_scale_deg;
  return static_cast<float>(std::hypot(p, dg));
}

const char* place_from_exemplars(const PlanContext& ctx, Foot first, int count,
                                 const ExemplarChoice& choice, MoveSequence& seq) {
  const PlannerSettings& settings = *ctx.settings;
  const float bh = ctx.body_height_m;
  const ModelTarget target{ctx.goal.position.x / bh, ctx.goal.position.y / bh,
                           ctx.goal.heading_rad * kDegPerRad};
  // The nearest few, kept sorted (ties by index, then unmirrored first: deterministic).
  std::array<Candidate, kMaxBlend> best{};
  int kept = 0;
  const int want = std::clamp(settings.exemplar_blend_count, 1, kMaxBlend);
  const int n = static_cast<int>(choice.exemplars.size());
  for (int i = 0; i < n; ++i) {
    const Exemplar& e = choice.exemplars[i];
    if (e.step_count != count || !alternates(e)) continue;
    if (static_cast<int>(e.strategy) >= kStrategyCount) continue;
    if (!choice.any_strategy && e.strategy != choice.strategy) continue;
    for (const bool mirrored : {false, true}) {
      if (mirrored && !settings.mirror_exemplars) continue;
      const Foot starts = mirrored ? other(e.starting_foot) : e.starting_foot;
      if (starts != first) continue;
      const float d = exemplar_distance(settings, target, e, mirrored);
      if (!(d <= settings.exemplar_max_distance)) continue;
      if (kept == want && !(d < best[want - 1].distance)) continue;
      int at = kept < want ? kept : want - 1;
      while (at > 0 && best[at - 1].distance > d) {
        best[at] = best[at - 1];
        --at;
      }
      best[at] = {i, mirrored, d};
      if (kept < want) ++kept;
    }
  }
  if (kept == 0) return "no_exemplar_near";

  // Weighted blend of the warped candidates; with variability, toward one drawn by weight.
  std::array<float, kMaxBlend> weight{};
  std::array<float, kStrategyCount> label_weight{};
  for (int c = 0; c < kept; ++c) {
    weight[c] = std::exp(-0.5f * best[c].distance * best[c].distance);
    label_weight[static_cast<int>(choice.exemplars[best[c].index].strategy)] += weight[c];
  }
  MoveSequence warped;
  warped.first = first;
  warped.count = count;
  seq = MoveSequence{};
  seq.first = first;
  seq.count = count;
  float acc = 0.0f;
  for (int c = 0; c < kept; ++c) {
    warp(ctx, choice.exemplars[best[c].index], best[c].mirrored, warped);
    acc += weight[c];
    if (c == 0) {
      seq = warped;
    } else {
      mix(seq, warped, weight[c] / acc);
    }
  }
  if (choice.variability > 0.0f && kept > 1) {
    // Draw one candidate with probability weight^(1/variability) and move toward it.
    std::array<float, kMaxBlend> p{};
    float sum = 0.0f;
    for (int c = 0; c < kept; ++c) {
      p[c] = std::exp(std::log(weight[c] / weight[0]) / choice.variability);
      sum += p[c];
    }
    int pick = kept - 1;
    float cdf = 0.0f;
    for (int c = 0; c < kept; ++c) {
      cdf += p[c] / sum;
      if (choice.u_pick < cdf) {
        pick = c;
        break;
      }
    }
    warp(ctx, choice.exemplars[best[pick].index], best[pick].mirrored, warped);
    mix(seq, warped, choice.variability);
  }
  seq.exemplars_used = kept;
  // The label the blend follows: the one with the most weight (the first kept wins ties).
  int label = static_cast<int>(choice.exemplars[best[0].index].strategy);
  for (int s = 0; s < kStrategyCount; ++s) {
    if (label_weight[s] > label_weight[label]) label = s;
  }
  seq.label = static_cast<Strategy>(label);
  restore_finals(ctx, seq);
  const char* broken = check_sequence(ctx, seq);
  if (broken == nullptr) return nullptr;
  // A blend can break a limit none of its members breaks (or the reverse): try each alone.
  for (int c = 0; c < kept; ++c) {
    warped.first = first;
    warped.count = count;
    warp(ctx, choice.exemplars[best[c].index], best[c].mirrored, warped);
    restore_finals(ctx, warped);
    if (check_sequence(ctx, warped) == nullptr) {
      warped.exemplars_used = 1;
      warped.label = choice.exemplars[best[c].index].strategy;
      seq = warped;
      return nullptr;
    }
  }
  return broken;
}

}  // namespace holostep::runtime::detail
