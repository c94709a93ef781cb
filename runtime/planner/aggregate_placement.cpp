#include "runtime/planner/aggregate_placement.h"

#include <algorithm>
#include <cmath>

#include "runtime/planner/choice_draws.h"
#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"

namespace holostep::runtime::detail {
namespace {

GroundPose mirror(const GroundPose& p) { return {{-p.position.x, p.position.y}, -p.heading_rad}; }

GroundPose scaled(const GroundPose& p, float s) { return {p.position * s, p.heading_rad}; }

// The canonical (left-footed) request in body heights.
struct Canonical {
  bool mirrored = false;
  GroundPose start_left, start_right, goal;
  float turn_rad = 0.0f;
  TermValues terms{};
};

Canonical canonical(const PlanContext& ctx, Foot first, const PlacementModel& model) {
  const float bh = ctx.body_height_m;
  Canonical c;
  c.mirrored = first == Foot::kRight;
  c.start_left = scaled(ctx.start[0], 1.0f / bh);
  c.start_right = scaled(ctx.start[1], 1.0f / bh);
  c.goal = scaled(ctx.goal, 1.0f / bh);
  if (c.mirrored) {
    const GroundPose l = c.start_left;
    c.start_left = mirror(c.start_right);
    c.start_right = mirror(l);
    c.goal = mirror(c.goal);
  }
  c.turn_rad = canonical_turn_rad(model, c.goal.heading_rad);
  c.terms = compute_terms(c.goal.position.x, c.goal.position.y, c.goal.heading_rad);
  return c;
}

// Move j where the model puts it, v times a draw from its spread away, in the request's frame
// (metres); `share` of the way from the nominal frame's own pose (0) to there (1), the frame
// `advance` farther along from the start to the goal than the model's.
GroundPose modelled(const PlanContext& ctx, const Canonical& c, const MovePlacement& mv, int j,
                    float v, std::uint64_t seed, float share, float advance) {
  const Foot foot = j % 2 == 0 ? Foot::kLeft : Foot::kRight;
  const GroundPose frame = nominal_footprint(c.start_left, c.start_right, c.goal, c.turn_rad, foot,
                                             std::min(mv.progress + advance, 1.0f));
  float r[3] = {static_cast<float>(mv.mean[0](c.terms)), static_cast<float>(mv.mean[1](c.terms)),
                static_cast<float>(mv.mean[2](c.terms))};
  if (v > 0.0f) {
    float z[3];
    for (int k = 0; k < 3; ++k) {
      z[k] = normal_quantile(uniform01(seed, kStreamPlacement + 3 * static_cast<std::uint32_t>(j) +
                                                 static_cast<std::uint32_t>(k)));
    }
    const std::array<float, 6>& l = mv.spread;
    r[0] += v * (l[0] * z[0]);
    r[1] += v * (l[1] * z[0] + l[2] * z[1]);
    r[2] += v * (l[3] * z[0] + l[4] * z[1] + l[5] * z[2]);
  }
  GroundPose p = compose(frame, {{share * r[0], share * r[1]}, share * r[2] / kDegPerRad});
  if (c.mirrored) p = mirror(p);
  return scaled(p, ctx.body_height_m);
}

// What is tried for a move, in order, when the modelled pose breaks a limit: a share of the way
// from the nominal frame's pose to the modelled one, moved away from the standing foot (or, before
// the closing moves, from where it ends) by this many of the rules' outward distances.
struct Candidate {
  float share;
  float outward;
  bool from_end;
  float advance;  // of the frame's progress: a longer step, nearer where the foot ends
};
constexpr Candidate kTried[] = {
    {1.0f, 0.0f, false, 0.0f},  {1.0f, 1.0f, false, 0.0f}, {1.0f, 1.0f, true, 0.0f},
    {1.0f, 2.0f, false, 0.0f},  {1.0f, 2.0f, true, 0.0f},  {0.5f, 0.0f, false, 0.0f},
    {0.5f, 1.0f, false, 0.0f},  {0.5f, 1.0f, true, 0.0f},  {0.0f, 0.0f, false, 0.0f},
    {0.0f, 1.0f, false, 0.0f},  {0.0f, 1.0f, true, 0.0f},  {0.0f, 2.0f, false, 0.0f},
    {1.0f, 0.0f, false, 0.25f}, {1.0f, 1.0f, true, 0.25f}, {1.0f, 0.0f, false, 0.5f},
    {0.5f, 0.0f, false, 0.5f}};
constexpr int kCandidates = static_cast<int>(sizeof(kTried) / sizeof(kTried[0]));

// The moves at variability v: each intermediate move the first candidate above that keeps this
// move's limits and, when the closing moves come next, theirs. The first limit broken, or
// nullptr.
const char* place(const PlanContext& ctx, Foot first, int count, const PlacementModel& model,
                  float v, std::uint64_t seed, MoveSequence& seq) {
  const Canonical c = canonical(ctx, first, model);
  std::array<GroundPose, 2> feet = ctx.start;
  const float outward_m = ctx.settings->rule_outward_bh * ctx.body_height_m;
  for (int j = 0; j + 2 < count; ++j) {
    const Foot f = foot_of_move(first, j);
    const int i = index(f);
    const GroundPose& partner = feet[1 - i];
    const MovePlacement& mv = *find_move(model, count, j);
    // Away from where the standing foot is, and (before the closing moves) from where it ends.
    const glm::vec2 from[2] = {partner.position, ctx.final_pose[1 - i].position};
    const char* first_broken = nullptr;
    bool placed = false;
    for (int k = 0; k < kCandidates && !placed; ++k) {
      const Candidate& how = kTried[k];
      if (how.from_end && j != count - 3) continue;
      GroundPose candidate = modelled(ctx, c, mv, j, v, seed, how.share, how.advance);
      const glm::vec2 away = candidate.position - from[how.from_end ? 1 : 0];
      const float d = std::sqrt(away.x * away.x + away.y * away.y);
      if (how.outward > 0.0f && d > 1e-6f)
        candidate.position += away * (how.outward * outward_m / d);
      const char* broken = check_move(ctx.limits, f, feet[i], candidate, partner);
      if (broken == nullptr && j == count - 3) {
        // Look ahead: the partner's closing move, then this foot's.
        std::array<GroundPose, 2> next = feet;
        next[i] = candidate;
        broken = check_move(ctx.limits, other(f), next[1 - i], ctx.final_pose[1 - i], next[i]);
        if (broken == nullptr) {
          next[1 - i] = ctx.final_pose[1 - i];
          broken = check_move(ctx.limits, f, next[i], ctx.final_pose[i], next[1 - i]);
        }
      }
      if (broken == nullptr) {
        seq.pose[j] = candidate;
        feet[i] = candidate;
        placed = true;
      } else if (first_broken == nullptr) {
        first_broken = broken;
      }
    }
    if (!placed) return first_broken;
  }
  for (int j = count - 2; j < count; ++j) {
    seq.pose[j] = ctx.final_pose[index(foot_of_move(first, j))];
  }
  return check_sequence(ctx, seq);
}

}  // namespace

bool vary_final_stance(PlanContext& ctx, const PlacementModel& model, float variability,
                       std::uint64_t seed) {
  if (!model.final_fitted || !(variability > 0.0f)) return false;
  std::array<float, 6> z{};
  for (int k = 0; k < 6; ++k) {
    z[k] = normal_quantile(uniform01(seed, kStreamFinalStance + static_cast<std::uint32_t>(k)));
  }
  std::array<float, 6> r{};
  int at = 0;
  for (int i = 0; i < 6; ++i) {
    r[i] = model.final_mean[i];
    for (int c = 0; c <= i; ++c) r[i] += model.final_spread[at++] * z[c];
  }
  std::array<GroundPose, 2> moved = ctx.final_pose;
  for (int f = 0; f < 2; ++f) {
    const GroundPose offset{{variability * r[3 * f] * ctx.body_height_m,
                             variability * r[3 * f + 1] * ctx.body_height_m},
                            variability * r[3 * f + 2] / kDegPerRad};
    moved[f] = compose(ctx.final_pose[f], offset);
  }
  if (check_stance(ctx.limits, moved[0], moved[1]) != nullptr) return false;
  ctx.final_pose = moved;
  return true;
}

const char* place_from_aggregate(const PlanContext& ctx, Foot first, int count,
                                 const PlacementModel& model, float variability, std::uint64_t seed,
                                 MoveSequence& seq) {
  if (count < 3 || count > kMaxFootprints) return "no_placement_model";
  for (int j = 0; j + 2 < count; ++j) {
    if (find_move(model, count, j) == nullptr) return "no_placement_model";
  }
  seq = MoveSequence{};
  seq.first = first;
  seq.count = count;
  const char* broken = place(ctx, first, count, model, variability, seed, seq);
  if (broken == nullptr || !(variability > 0.0f)) return broken;
  // A drawn placement that breaks a limit gives way to the mean one.
  return place(ctx, first, count, model, 0.0f, seed, seq);
}

}  // namespace holostep::runtime::detail
