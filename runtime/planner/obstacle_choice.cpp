#include "runtime/planner/obstacle_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"
#include "runtime/planner/obstacle_clearance.h"
#include "runtime/planner/obstacle_detour.h"
#include "runtime/planner/obstacle_fields.h"
#include "runtime/planner/obstacle_nudge.h"

namespace holostep::runtime::detail {
namespace {

// The planner keeps this far inside every clearance (as inside every limit, limit_check.cpp),
// so that a check in the world frame or in double precision after a JSON round trip passes.
constexpr float kInsideM = 1e-4f;
// A detour passes this much (body heights) beyond the margin it aims for, and grows by its
// deficit plus this when it still comes too near; at most kMaxDetourTries shifts a side.
constexpr float kDetourSlackBh = 0.01f;
constexpr int kMaxDetourTries = 5;
// The first shift of a detour, as a multiple of the one that would take the way itself clear:
// the pelvis between the stances follows the feet only part of the way out.
constexpr float kDetourFirstShiftGain = 1.5f;
// How far (body heights) the pelvis of a plan as placed strays from the straight line between
// the start and goal pelvis at most: the weight shift toward the stance foot (0.3 of half the
// feet's distance is 0.02 bh), with room to spare.
constexpr float kStraightWaySwayBh = 0.04f;
// Nudges one repair makes at most, and the trials (a changed sequence checked) the detours and
// repairs of one plan make at most, so a scene with no way through costs a bounded time.
constexpr int kMaxNudges = 6;
constexpr int kMaxTrials = 96;
// Of which one variant takes at most kMaxVariantTrials (so the next ones get their turn), and
// the nudges of another obstacle met on a detour kMaxDetourNudges.
constexpr int kMaxVariantTrials = 24;
constexpr int kMaxDetourNudges = 4;

double probability(const ModelAnswers& a, const Variant& v) {
  const double pf = v.foot == Foot::kLeft ? a.p_left : 1.0 - a.p_left;
  const double ps = a.p_strategy[static_cast<int>(v.strategy)];
  const double pc = a.p_count[v.count];
  const auto usable = [](double p) { return std::isfinite(p) && p > 0.0 ? p : 0.0; };
  return usable(pf) * usable(ps) * usable(pc);
}

struct OrderKey {
  int not_chosen;
  int forced_changed;
  double minus_p;
  int changed;
  int added;
  int foot;
  int strategy;
};

bool before(const OrderKey& a, const OrderKey& b) {
  if (a.not_chosen != b.not_chosen) return a.not_chosen < b.not_chosen;
  if (a.forced_changed != b.forced_changed) return a.forced_changed < b.forced_changed;
  if (a.minus_p != b.minus_p) return a.minus_p < b.minus_p;
  if (a.changed != b.changed) return a.changed < b.changed;
  if (a.added != b.added) return a.added < b.added;
  if (a.foot != b.foot) return a.foot < b.foot;
  return a.strategy < b.strategy;
}

// Footprints and swing segments of a sequence (start pelvis frame).
ClearanceBreach moves_breach(const PreparedObstacles& local, const PlanContext& ctx,
                             const MoveSequence& seq) {
  ClearanceBreach worst;
  glm::vec2 place[2] = {ctx.start[0].position, ctx.start[1].position};
  for (int j = 0; j < seq.count; ++j) {
    const int i = index(foot_of_move(seq.first, j));
    check_footprint(local, seq.pose[j].position, j, worst);
    check_swing(local, place[i], seq.pose[j].position, j, worst);
    place[i] = seq.pose[j].position;
  }
  return worst;
}

const char* breach_field(const ClearanceBreach& b) {
  return obstacle_field(b.obstacle, to_string(b.part));
}

void note(Plan& plan, Override what, int requested, int used, const char* limit) {
  if (plan.override_count >= kMaxOverrides) return;
  plan.overrides[plan.override_count++] = {what, requested, used, limit};
}

// A variant placed as the planner places it, kept for the detours.
struct Placed {
  Variant variant;
  int pass = 0;
  MoveSequence seq;
  Placement placement = Placement::kNone;
  Strategy label = Strategy::kShortestPath;
  ClearanceBreach breach;  // as placed
};

struct Search {
  const ObstacleProblem& p;
  const PlanContext& ctx;
  PreparedObstacles local;  // start pelvis frame: the moves
  PreparedObstacles world;  // the request's frame: the assembled pelvis curve
  Plan& plan;
  Plan trial;
  const char* why = nullptr;  // why the chosen variant was not taken

  Search(const ObstacleProblem& problem, Plan& out)
      : p(problem), ctx(*problem.ctx), plan(out), trial(out) {
    const PlanRequest& r = *p.request;
    const float foot_length_m = ctx.limits.foot_length_m;
    prepare_obstacles(r.obstacles, r.start, r.clearances, r.body_height_m, foot_length_m,
                      r.start.pelvis, kInsideM, local);
    prepare_obstacles(r.obstacles, r.start, r.clearances, r.body_height_m, foot_length_m,
                      GroundPose{}, kInsideM, world);
  }

  // Assembles `seq` into `trial` and adds the pelvis curve's breach to `breach`.
  void assemble(const MoveSequence& seq, ClearanceBreach& breach) {
    assemble_plan(ctx, seq, p.request->start, p.goal_world, *p.limits, p.timing, trial);
    check_pelvis(world, trial.pelvis, breach);
  }

  // The largest distance a footprint of `seq` lies from where the placement put it.
  static float moved_m(const MoveSequence& placed, const MoveSequence& seq) {
    float m = 0.0f;
    for (int j = 0; j < seq.count; ++j) {
      m = std::max(m, glm::length(seq.pose[j].position - placed.pose[j].position));
    }
    return m;
  }

  // One changed sequence of `placed`: the limits, then the clearances. True when it is the plan.
  bool trial_of(const Placed& placed, const MoveSequence& seq, ClearanceBreach& b,
                const char*& limit) {
    ++trials;
    const PlanContext& limits_ctx = placed.pass == 0 ? ctx : relaxed();
    limit = check_sequence(limits_ctx, seq);
    if (limit != nullptr) return false;
    b = moves_breach(local, ctx, seq);
    if (b.clear()) assemble(seq, b);
    if (!b.clear()) return false;
    accept(placed.variant, placed.placement, placed.label, moved_m(placed.seq, seq), placed.breach);
    return true;
  }

  // Nudges `seq` (obstacle_nudge.h) from breach `b` on until it is clear, a limit breaks,
  // nothing can move, or kMaxNudges.
  bool repair(const Placed& placed, MoveSequence seq, ClearanceBreach b,
              int max_nudges = kMaxNudges) {
    const float slack = kDetourSlackBh * ctx.body_height_m;
    for (int k = 0; k < max_nudges && can_try(); ++k) {
      if (!nudge(ctx, local, b, slack, seq)) return false;
      const char* limit = nullptr;
      if (trial_of(placed, seq, b, limit)) return true;
      if (limit != nullptr) return false;
    }
    return false;
  }

  void accept(const Variant& v, Placement placement, Strategy label, float detour_m,
              const ClearanceBreach& detoured) {
    const Variant& c = p.chosen;
    trial.override_count = 0;
    if (v.foot != c.foot) {
      note(trial, Override::kStartingFootChanged, static_cast<int>(c.foot),
           static_cast<int>(v.foot), why);
    }
    if (v.strategy != c.strategy) {
      note(trial, Override::kStrategyChanged, static_cast<int>(c.strategy),
           static_cast<int>(v.strategy), why);
    }
    if (v.count > c.count) note(trial, Override::kStepCountRaised, c.count, v.count, why);
    if (detour_m != 0.0f) {
      note(trial, Override::kObstacleDetour, 0,
           static_cast<int>(std::lround(std::abs(detour_m) * 1000.0f)), breach_field(detoured));
    }
    trial.starting_foot = v.foot;
    trial.step_count = v.count;
    trial.strategy = v.count == 0 ? v.strategy : label;
    trial.strategy_from_exemplar = placement == Placement::kExemplar && label == Strategy::kOther;
    trial.placement = placement;
    plan = trial;
  }

  // The straight line from the start pelvis to the goal pelvis, when it passes nearer an obstacle
  // than its pelvis margin less kStraightWaySwayBh (the obstacle nearest it, as a pelvis
  // breach), else clear: the pelvis of a plan as placed follows that line within the weight
  // shift's sway, so none of them could then be clear.
  ClearanceBreach straight_way_breach() const {
    const float sway = kStraightWaySwayBh * ctx.body_height_m;
    ClearanceBreach worst;
    for (int i = 0; i < local.count; ++i) {
      const float d = obstacle_segment_distance_m(local.items[i], {0.0f, 0.0f}, ctx.goal.position);
      const float required = local.margins[i].pelvis_m + local.pad_m;
      if (d < required - sway && (worst.clear() || required - d > worst.deficit_m())) {
        worst = {i, ClearancePart::kPelvis, -1, d, required};
      }
    }
    return worst;
  }

  // The goal's own footprints and pelvis, which every plan shares: when they are too near an
  // obstacle no plan can be clear.
  ClearanceBreach goal_breach() const {
    ClearanceBreach worst;
    const float tol_m = ctx.settings->rest_tolerance_m;
    const float tol_rad = ctx.settings->rest_tolerance_deg / kDegPerRad;
    for (int f = 0; f < 2; ++f) {
      const bool moves =
          glm::length(ctx.final_pose[f].position - ctx.start[f].position) > tol_m ||
          std::abs(wrap_angle(ctx.final_pose[f].heading_rad - ctx.start[f].heading_rad)) > tol_rad;
      if (moves) check_footprint(local, ctx.final_pose[f].position, -1, worst);
    }
    for (int i = 0; i < local.count; ++i) {
      const float required = local.margins[i].pelvis_m + local.pad_m;
      const float d = obstacle_distance_m(local.items[i], ctx.goal.position);
      if (d < required && (worst.clear() || required - d > worst.deficit_m())) {
        worst = {i, ClearancePart::kPelvis, -1, d, required};
      }
    }
    return worst;
  }

  // True when a detour moves the place of breach `b` at all: the footprints before each foot's
  // last move, and the swings that start or end at one of them.
  static bool detour_moves(const MoveSequence& seq, const ClearanceBreach& b) {
    const int j = b.element;
    if (b.part == ClearancePart::kPelvis) return true;
    if (j < 0) return false;
    if (j < seq.count - 2) return true;
    if (b.part == ClearancePart::kFootprint) return false;
    // A closing swing starts at the foot's previous footprint, if it has one that can move.
    return j - 2 >= 0 && j - 2 < seq.count - 2;
  }

  // Tries the detours of one placed variant: first to the side of its starting foot (that foot
  // leads out, away from the other, so the feet need not cross), then to the other side; each
  // side's shift grows until nothing is in the way, a limit breaks or kMaxDetourTries.
  bool detour(const Placed& placed) {
    const DetourWay way = detour_way(ctx);
    const int o = placed.breach.obstacle;
    const float bh = ctx.body_height_m;
    const float slack = kDetourSlackBh * bh;
    const ObstacleMargins& m = local.margins[o];
    const float margin = std::max(m.pelvis_m, m.swing_m) + local.pad_m + slack;
    const ObstacleSpan span = obstacle_span(way, local.items[o]);
    // Shift to the left (+) or the right (-) so the way passes `margin` beyond the obstacle.
    float start_shift[2] = {kDetourFirstShiftGain * std::max(span.left_m + margin, slack),
                            -kDetourFirstShiftGain * std::max(-span.right_m + margin, slack)};
    if (placed.variant.foot == Foot::kRight) std::swap(start_shift[0], start_shift[1]);
    const int sides = way.has_way ? 2 : 1;
    const float inv = way.length_m > 0.0f ? 1.0f / way.length_m : 0.0f;
    MoveSequence seq;
    for (int side = 0; side < sides; ++side) {
      Detour d;
      if (way.has_way) {
        d.shift_m = start_shift[side];
        d.plateau_from_s = span.from_s - margin * inv;
        d.plateau_to_s = span.to_s + margin * inv;
      } else {
        // No way to go round: step away from the obstacle.
        const glm::vec2 centre = 0.5f * (ctx.start[0].position + ctx.start[1].position);
        const glm::vec2 away = centre - local.bounds[o].centre_m;
        const float len = glm::length(away);
        d.away = len > 1e-6f ? away / len : glm::vec2{0.0f, -1.0f};
        d.shift_m = std::max(placed.breach.deficit_m(), 0.0f) + slack;
      }
      const float sign = d.shift_m >= 0.0f ? 1.0f : -1.0f;
      float last_shift = 0.0f;
      float last_deficit = -1.0f;
      for (int k = 0; k < kMaxDetourTries; ++k) {
        if (!can_try()) return false;
        apply_detour(way, d, ctx.start, placed.seq, seq);
        ClearanceBreach b;
        const char* lb = nullptr;
        if (trial_of(placed, seq, b, lb)) return true;
        if (lb != nullptr && !d.ordered) {
          // The feet came too near each other: the same shift with the feet in order.
          d.ordered = true;
          --k;
          continue;
        }
        if (lb != nullptr) break;  // a larger shift breaks it too
        // Something other than the obstacle gone round is in the way: nudge it.
        if (b.obstacle != o && repair(placed, seq, b, kMaxDetourNudges)) return true;
        if (!detour_moves(seq, b)) break;
        // A larger shift helps only when what is in the way lies on the inner side.
        if (way.has_way) {
          const ObstacleSpan inner = obstacle_span(way, local.items[b.obstacle]);
          const float inner_edge = sign > 0.0f ? inner.right_m : -inner.left_m;
          if (inner_edge > std::abs(d.shift_m)) break;
        }
        // The next shift: where the deficit would vanish if it falls as it did from the last
        // try (secant), else by the deficit; at least the slack more.
        float step = b.deficit_m();
        if (last_deficit > b.deficit_m() && b.obstacle == o) {
          step = b.deficit_m() * std::abs(d.shift_m - last_shift) / (last_deficit - b.deficit_m());
        }
        last_shift = d.shift_m;
        last_deficit = b.obstacle == o ? b.deficit_m() : -1.0f;
        d.shift_m += sign * (std::min(step, 0.2f * bh) + slack);
      }
    }
    return false;
  }

  const PlanContext& relaxed() {
    if (!relaxed_ready) {
      relaxed_ctx = ctx;
      relaxed_ctx.limits.min_move_m = 0.0f;
      relaxed_ctx.limits.min_move_turn_rad = -1.0f;
      relaxed_ready = true;
    }
    return relaxed_ctx;
  }
  PlanContext relaxed_ctx;
  bool relaxed_ready = false;
  int trials = 0;
  int variant_trials_end = kMaxTrials;  // set for each variant: begin_variant()

  void begin_variant() { variant_trials_end = std::min(trials + kMaxVariantTrials, kMaxTrials); }
  bool can_try() const { return trials < variant_trials_end; }
};

}  // namespace

int order_variants(const ObstacleProblem& p, std::array<Variant, kVariantCapacity>& order) {
  std::array<OrderKey, kVariantCapacity> keys{};
  std::array<Variant, kVariantCapacity> variants{};
  std::array<std::uint8_t, kVariantCapacity> at{};
  int n = 0;
  const Variant& c = p.chosen;
  const Strategy strategies[3] = {Strategy::kLineOfSight, Strategy::kShortestPath,
                                  Strategy::kOther};
  for (int f = 0; f < 2; ++f) {
    const Foot foot = f == 0 ? Foot::kLeft : Foot::kRight;
    for (const Strategy s : strategies) {
      if (s == Strategy::kOther && c.strategy != Strategy::kOther) continue;
      const int last = std::min(c.count + kMaxAddedMoves, kMaxFootprints);
      for (int count = c.count; count <= last; ++count) {
        const Variant v{foot, s, count};
        const int changed = (foot != c.foot) + (s != c.strategy) + (count != c.count);
        const int forced = (p.foot_forced && foot != c.foot) +
                           (p.strategy_forced && s != c.strategy) +
                           (p.count_forced && count != c.count);
        keys[n] = {changed > 0 ? 1 : 0, forced, -probability(*p.answers, v), changed,
                   count - c.count,     f,      static_cast<int>(s)};
        variants[n] = v;
        at[n] = static_cast<std::uint8_t>(n);
        ++n;
      }
    }
  }
  // The keys are a total order (no two variants share foot, strategy and count), so the sort's
  // result does not depend on how it sorts; std::sort works in place.
  std::sort(at.begin(), at.begin() + n,
            [&](std::uint8_t a, std::uint8_t b) { return before(keys[a], keys[b]); });
  for (int k = 0; k < n; ++k) order[k] = variants[at[k]];
  return n;
}

PlanResult plan_among_obstacles(const ObstacleProblem& p, Plan& plan) {
  Search search(p, plan);
  const ClearanceBreach at_goal = search.goal_breach();
  if (!at_goal.clear()) return {PlanStatus::kNoClearPlan, breach_field(at_goal)};

  std::array<Variant, kVariantCapacity> order{};
  const int n = order_variants(p, order);
  // Variants placed so far that a repair could change, by order index.
  std::array<Placed, kMaxVariantsDetoured> kept{};
  std::array<int, kMaxVariantsDetoured> kept_at{};
  int kept_count = 0;
  ClearanceBreach first_breach;
  const char* first_limit = nullptr;
  int pass = 0;
  int tried_to = 0;  // order indices below this have been placed (or failed to place)

  // Places order[k]; true when it is the plan as placed. `placed` says whether it placed.
  const auto as_placed = [&](int k, Placed& candidate, bool& placed) {
    const Variant& v = order[k];
    candidate.variant = v;
    candidate.pass = pass;
    const char* broken = p.placer->place(pass, v.foot, v.count, v.strategy, candidate.seq,
                                         candidate.placement, candidate.label);
    placed = broken == nullptr;
    if (!placed) {
      if (first_limit == nullptr) first_limit = broken;
      if (k == 0 && search.why == nullptr) search.why = broken;
      return false;
    }
    ClearanceBreach b = moves_breach(search.local, *p.ctx, candidate.seq);
    if (b.clear()) search.assemble(candidate.seq, b);
    if (b.clear()) {
      search.accept(v, candidate.placement, candidate.label, 0.0f, b);
      return true;
    }
    if (first_breach.clear()) first_breach = b;
    if (search.why == nullptr) search.why = breach_field(b);
    candidate.breach = b;
    return false;
  };

  // When the straight way is blocked a plan as placed can hardly pass: straight to the variants
  // that can go round it (each foot moving twice), each tried as placed, then led round.
  const ClearanceBreach way = search.straight_way_breach();
  if (!way.clear()) {
    int detoured = 0;
    for (int k = 0; k < n && detoured < kMaxVariantsDetoured; ++k) {
      if (order[k].count < 4) continue;
      Placed candidate;
      bool placed = false;
      if (as_placed(k, candidate, placed)) return {};
      if (!placed) continue;
      ++detoured;
      search.begin_variant();
      const ClearanceBreach as_placed_breach = candidate.breach;
      candidate.breach = way;
      if (search.detour(candidate)) return {};
      candidate.breach = as_placed_breach;
      if (as_placed_breach.obstacle != way.obstacle && search.detour(candidate)) return {};
      if (search.repair(candidate, candidate.seq, candidate.breach)) return {};
    }
    if (detoured > 0) return {PlanStatus::kNoClearPlan, breach_field(way)};
    // Nothing could go round: the search below, as for a clear way.
  }

  // 1. The variants as placed, kAsPlacedVariants of them.
  bool any_placed = false;
  for (; pass < 2; ++pass) {
    int placed_count = 0;
    int k = 0;
    for (; k < n && placed_count < kAsPlacedVariants; ++k) {
      Placed candidate;
      bool placed = false;
      if (as_placed(k, candidate, placed)) return {};
      if (!placed) continue;
      ++placed_count;
      any_placed = true;
      if (candidate.variant.count >= 3 && kept_count < kMaxVariantsDetoured) {
        kept_at[kept_count] = k;
        kept[kept_count++] = candidate;
      }
    }
    tried_to = k;
    if (any_placed) break;
    kept_count = 0;
  }
  if (!any_placed) return {PlanStatus::kNoFeasiblePlan, first_limit != nullptr ? first_limit : ""};

  // 2. Repairs and detours, the variants in order (those not placed yet tried as placed first).
  int detoured = 0;
  int next_kept = 0;
  for (int k = 0; k < n && detoured < kMaxVariantsDetoured; ++k) {
    if (order[k].count < 3) continue;  // a repair needs a footprint that can move
    Placed fresh;
    const Placed* candidate = nullptr;
    if (next_kept < kept_count && kept_at[next_kept] == k) {
      candidate = &kept[next_kept++];
    } else if (k >= tried_to) {
      bool placed = false;
      if (as_placed(k, fresh, placed)) return {};
      if (!placed) continue;
      candidate = &fresh;
    } else {
      continue;  // it did not place
    }
    ++detoured;
    search.begin_variant();
    // A detour needs each foot to move at least twice (its first move can go round). It comes
    // first when the pelvis is what came too near, the nudges first when only a foot did.
    const bool can_detour = candidate->variant.count >= 4;
    const bool way_first = can_detour && candidate->breach.part == ClearancePart::kPelvis;
    if (way_first && search.detour(*candidate)) return {};
    if (search.repair(*candidate, candidate->seq, candidate->breach)) return {};
    if (can_detour && !way_first && search.detour(*candidate)) return {};
  }
  return {PlanStatus::kNoClearPlan, breach_field(first_breach)};
}

}  // namespace holostep::runtime::detail
