#include "runtime/planner/exemplar_placement.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

// Heading change counts as this much travel when a foot's progress along its own path is
// measured (body heights per radian: the stance criterion's rotation weight).
constexpr float kTurnTravelBhPerRad = 0.11f;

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
  // Both plans turn about the centre of their feet (the midpoint of the rest feet, facing the
  // start pelvis's heading), which moves on a straight line to its place at the goal while its
  // heading turns evenly: the footprints are carried over in that moving frame.
  const GroundPose centre_e{0.5f * (start_e[0].position + start_e[1].position), 0.0f};
  const GroundPose centre_r{0.5f * (offset[0].position + offset[1].position), 0.0f};
  const glm::vec2 centre_e_end = compose(goal_e, centre_e).position;
  const glm::vec2 centre_r_end = compose({goal_r, ctx.goal.heading_rad}, centre_r).position;
  const auto along_e = [&](float w) {
    return GroundPose{centre_e.position + (centre_e_end - centre_e.position) * w,
                      goal_e.heading_rad * w};
  };
  const auto along_r = [&](float w) {
    return GroundPose{centre_r.position + (centre_r_end - centre_r.position) * w, turn_r * w};
  };

  // Each foot's relation to the centre at the start and at the goal, in the exemplar and in the
  // request (where the goal relation is the start's, carried), and each foot's path length.
  std::array<GroundPose, 2> last_e = start_e;
  std::array<float, 2> total = {0.0f, 0.0f};
  std::array<GroundPose, 2> prev = start_e;
  std::array<int, 2> moves_of = {0, 0};
  for (int k = 0; k < n; ++k) {
    const int f = index(moves[k].foot);
    const GroundPose p = pose_bh(moves[k]);
    total[f] += glm::length(p.position - prev[f].position) +
                kTurnTravelBhPerRad * std::abs(wrap_angle(p.heading_rad - prev[f].heading_rad));
    prev[f] = p;
    last_e[f] = p;
    ++moves_of[f];
  }
  std::array<GroundPose, 2> start_rel_e{}, final_rel_e{}, rel_r{};
  for (int f = 0; f < 2; ++f) {
    start_rel_e[f] = relative(along_e(0.0f), start_e[f]);
    final_rel_e[f] = relative(along_e(1.0f), last_e[f]);
    rel_r[f] = relative(centre_r, offset[f]);
  }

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
    GroundPose local = relative(along_e(w), p);
    local.position += (1.0f - w) * (rel_r[f].position - start_rel_e[f].position) +
                      w * (rel_r[f].position - final_rel_e[f].position);
    local.heading_rad +=
        (1.0f - w) * wrap_angle(rel_r[f].heading_rad - start_rel_e[f].heading_rad) +
        w * wrap_angle(rel_r[f].heading_rad - final_rel_e[f].heading_rad);
    const GroundPose r = compose(along_r(w), local);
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
  return std::sqrt(exemplar_distance2(settings, request, e, mirrored));
}

float exemplar_distance2(const PlannerSettings& settings, const ModelTarget& request,
                         const Exemplar& e, bool mirrored) {
  const double sign = mirrored ? -1.0 : 1.0;
  const double dx = request.dx_bh - sign * e.target.dx_bh;
  const double dy = request.dy_bh - e.target.dy_bh;
  double dg = request.gamma_deg - sign * e.target.gamma_deg;  // both in (-180, 180]
  if (dg > 180.0) dg -= 360.0;
  if (dg < -180.0) dg += 360.0;
  const double p2 = (dx * dx + dy * dy) / (settings.exemplar_scale_bh * settings.exemplar_scale_bh);
  return static_cast<float>(p2 +
                            dg * dg / (settings.exemplar_scale_deg * settings.exemplar_scale_deg));
}

void Nearest::offer(int want, int index, bool mirrored, float d2) {
  if (kept == want && !(d2 < best[want - 1].distance)) return;
  int at = kept < want ? kept : want - 1;
  while (at > 0 && best[at - 1].distance > d2) {
    best[at] = best[at - 1];
    --at;
  }
  best[at] = {index, mirrored, d2};
  if (kept < want) ++kept;
}

void find_exemplars(const PlanContext& ctx, Foot first, const ExemplarChoice& choice,
                    ExemplarPool& pool) {
  for (int c = 0; c <= kMaxFootprints; ++c) pool.labelled[c].kept = pool.any[c].kept = 0;
  const PlannerSettings& settings = *ctx.settings;
  const float bh = ctx.body_height_m;
  const int want = std::clamp(settings.exemplar_blend_count, 1, kMaxBlend);
  const float max_d2 = settings.exemplar_max_distance * settings.exemplar_max_distance;
  // exemplar_distance2, inline and in float.
  const float tx = ctx.goal.position.x / bh;
  const float ty = ctx.goal.position.y / bh;
  const float tg = ctx.goal.heading_rad * kDegPerRad;
  const float inv_bh2 = 1.0f / (settings.exemplar_scale_bh * settings.exemplar_scale_bh);
  const float inv_deg2 = 1.0f / (settings.exemplar_scale_deg * settings.exemplar_scale_deg);
  const int n = static_cast<int>(choice.exemplars.size());
  const bool keyed = choice.keys.size() == choice.exemplars.size();
  for (int i = 0; i < n; ++i) {
    // Target and count from the compact keys when there are some: the exemplar itself is read
    // only once it is near.
    float ex = 0.0f, ey = 0.0f, eg = 0.0f;
    int count = 0;
    if (keyed) {
      const KnnPoint& k = choice.keys[i];
      count = k.count;
      ex = static_cast<float>(k.dx_bh);
      ey = static_cast<float>(k.dy_bh);
      eg = static_cast<float>(k.gamma_rad) * kDegPerRad;
    } else {
      const Exemplar& e = choice.exemplars[i];
      count = e.step_count;
      ex = static_cast<float>(e.target.dx_bh);
      ey = static_cast<float>(e.target.dy_bh);
      eg = static_cast<float>(e.target.gamma_deg);
    }
    if (count < 2 || count > kMaxFootprints) continue;
    std::array<float, 2> d2{};
    for (int m = 0; m < 2; ++m) {
      const float sign = m == 1 ? -1.0f : 1.0f;
      const float dx = tx - sign * ex;
      const float dy = ty - ey;
      float dg = tg - sign * eg;  // both in (-180, 180]
      if (dg > 180.0f) dg -= 360.0f;
      if (dg < -180.0f) dg += 360.0f;
      d2[m] = (dx * dx + dy * dy) * inv_bh2 + dg * dg * inv_deg2;
    }
    if (!(d2[0] <= max_d2) && !(d2[1] <= max_d2 && settings.mirror_exemplars)) continue;
    const Exemplar& e = choice.exemplars[i];
    if (static_cast<int>(e.strategy) >= kStrategyCount || e.step_count != count) continue;
    const bool label_ok = choice.any_strategy || e.strategy == choice.strategy;
    if (!label_ok && !choice.fall_back_to_any) continue;
    // Exactly one of the two is a plan that starts with `first`.
    const bool mirrored = e.starting_foot != first;
    if (mirrored && !settings.mirror_exemplars) continue;
    const float d = d2[mirrored ? 1 : 0];
    if (!(d <= max_d2)) continue;
    if (label_ok) pool.labelled[count].offer(want, i, mirrored, d);
    if (choice.fall_back_to_any) pool.any[count].offer(want, i, mirrored, d);
  }
}

const char* place_from_exemplars(const PlanContext& ctx, Foot first, int count,
                                 const ExemplarChoice& choice, const ExemplarPool& pool,
                                 MoveSequence& seq) {
  if (count < 2 || count > kMaxFootprints) return "no_exemplar_near";
  const Nearest& labelled = pool.labelled[count];
  const Nearest& any = pool.any[count];
  const Nearest& found = labelled.kept > 0 || !choice.fall_back_to_any ? labelled : any;
  // Exemplars whose moves do not alternate from their starting foot are not plans of ours.
  Nearest near;
  for (int c = 0; c < found.kept; ++c) {
    if (alternates(choice.exemplars[found.best[c].index])) near.best[near.kept++] = found.best[c];
  }
  const int kept = near.kept;
  if (kept == 0) return "no_exemplar_near";
  const std::array<Candidate, kMaxBlend>& best = near.best;

  // Weighted blend of the warped candidates; with variability, toward one drawn by weight.
  std::array<float, kMaxBlend> weight{};
  std::array<float, kStrategyCount> label_weight{};
  for (int c = 0; c < kept; ++c) {
    weight[c] = std::exp(-0.5f * best[c].distance);  // distance holds the squared distance
    label_weight[static_cast<int>(choice.exemplars[best[c].index].strategy)] += weight[c];
  }
  std::array<MoveSequence, kMaxBlend> warped;
  float acc = 0.0f;
  for (int c = 0; c < kept; ++c) {
    warped[c].first = first;
    warped[c].count = count;
    warp(ctx, choice.exemplars[best[c].index], best[c].mirrored, warped[c]);
    acc += weight[c];
    if (c == 0) {
      seq = warped[c];
    } else {
      mix(seq, warped[c], weight[c] / acc);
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
    mix(seq, warped[pick], choice.variability);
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
  // A blend can break a limit none of its members breaks (or the reverse): try each alone,
  // nearest first (this keeps the person's count in more plans than giving up on the blend).
  for (int c = 0; c < kept; ++c) {
    restore_finals(ctx, warped[c]);
    if (check_sequence(ctx, warped[c]) == nullptr) {
      seq = warped[c];
      seq.exemplars_used = 1;
      seq.label = choice.exemplars[best[c].index].strategy;
      return nullptr;
    }
  }
  return broken;
}

}  // namespace holostep::runtime::detail
