#include "runtime/planner/planner_core.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/planner/aggregate_placement.h"
#include "runtime/planner/choice_draws.h"
#include "runtime/planner/exemplar_placement.h"
#include "runtime/planner/foot_geometry.h"
#include "runtime/planner/limit_check.h"
#include "runtime/planner/obstacle_choice.h"
#include "runtime/planner/obstacle_validation.h"
#include "runtime/planner/plan_assembly.h"
#include "runtime/planner/planner_context.h"
#include "runtime/planner/rule_placement.h"

namespace holostep::runtime::detail {
namespace {

PlanResult fail(PlanStatus s, const char* field) { return {s, field}; }

GroundPose goal_in_start_frame(const PlanRequest& r) {
  return r.goal_frame == GoalFrame::kWorld ? relative(r.start.pelvis, r.goal) : r.goal;
}
GroundPose goal_in_world(const PlanRequest& r) {
  return r.goal_frame == GoalFrame::kWorld
             ? GroundPose{r.goal.position, wrap_angle(r.goal.heading_rad)}
             : compose(r.start.pelvis, r.goal);
}

struct NamedValue {
  float value;
  const char* name;
};

PlanContext make_context(const PlanRequest& request, const HumanLimits& limits,
                         const PlannerSettings& settings) {
  PlanContext ctx;
  ctx.body_height_m = request.body_height_m;
  ctx.settings = &settings;
  ctx.offset[0] = relative(request.start.pelvis, request.start.left);
  ctx.offset[1] = relative(request.start.pelvis, request.start.right);
  ctx.start = ctx.offset;  // the start pelvis is the frame's origin
  ctx.goal = goal_in_start_frame(request);
  ctx.goal.heading_rad = wrap_angle(ctx.goal.heading_rad);
  for (int f = 0; f < 2; ++f) ctx.final_pose[f] = compose(ctx.goal, ctx.offset[f]);
  ctx.limits = step_limits(limits, request.body_height_m, ctx.start[0], ctx.start[1]);
  // A goal so near that a foot's own final footprint is within min_move of where it stands (a
  // turn of less than about half a degree): that foot's move is all of the repositioning there
  // is, null or not. Shuffling out and back instead would take two moves for nothing.
  for (int f = 0; f < 2; ++f) {
    const bool near =
        glm::length(ctx.final_pose[f].position - ctx.start[f].position) <= ctx.limits.min_move_m &&
        std::abs(wrap_angle(ctx.final_pose[f].heading_rad - ctx.start[f].heading_rad)) <=
            ctx.limits.min_move_turn_rad;
    if (near) {
      ctx.limits.min_move_m = 0.0f;
      ctx.limits.min_move_turn_rad = -1.0f;
    }
  }
  return ctx;
}

// The rule's choices (no model): all probability on them.
void rule_answers(const PlanContext& ctx, ModelAnswers& a) {
  const PlannerSettings& s = *ctx.settings;
  const float gamma_deg = ctx.goal.heading_rad * kDegPerRad;
  const float dx = ctx.goal.position.x;
  Foot foot = Foot::kLeft;
  if (std::abs(gamma_deg) >= s.rule_turn_side_deg) {
    foot = gamma_deg > 0.0f ? Foot::kLeft : Foot::kRight;
  } else if (std::abs(dx) >= 0.02f * ctx.body_height_m) {
    foot = dx < 0.0f ? Foot::kLeft : Foot::kRight;  // open toward the side it goes to
  }
  a.p_left = foot == Foot::kLeft ? 1.0 : 0.0;
  // The smallest count whose moves are all within the rule's fixed step and turn.
  int count = 2;
  if (goal_is_start(ctx)) {
    count = 0;
  } else {
    const float step = s.rule_step_bh * ctx.body_height_m;
    const float turn = s.rule_step_turn_deg / kDegPerRad;
    const float turn_rad = std::abs(planned_turn_rad(ctx, foot));
    for (; count < kMaxFootprints; ++count) {
      bool fits = true;
      for (int f = 0; f < 2; ++f) {
        const int moves = f == index(foot) ? (count + 1) / 2 : count / 2;
        const float d = glm::length(ctx.final_pose[f].position - ctx.start[f].position);
        if (d > step * static_cast<float>(moves) || turn_rad > turn * static_cast<float>(moves)) {
          fits = false;
        }
      }
      if (fits) break;
    }
  }
  a.p_count.fill(0.0);
  a.p_count[count] = 1.0;
  a.p_strategy = {0.0, 1.0, 0.0};
  a.covered = true;
  a.stats = nullptr;
  a.exemplars = {};
}

struct Attempt {
  MoveSequence seq;
  Placement placement = Placement::kNone;
  Strategy label = Strategy::kShortestPath;
};

// Which strategies' geometry the rule uses for a label (kOther has none of its own: the more
// likely of the two).
Strategy rule_geometry(Strategy s, const ModelAnswers& a) {
  if (s != Strategy::kOther) return s;
  return a.p_strategy[0] > a.p_strategy[1] ? Strategy::kLineOfSight : Strategy::kShortestPath;
}

struct Search {
  const PlanContext* ctx;
  const ModelAnswers* answers;
  const PlanOptions* options;
  bool strategy_forced;
  // The exemplars near the request for the foot and strategy last asked (one pass per pair).
  mutable ExemplarPool pool;
  mutable bool pool_ready = false;
  mutable Foot pool_foot = Foot::kLeft;
  mutable Strategy pool_strategy = Strategy::kShortestPath;

  ExemplarChoice choice_for(Strategy strategy) const {
    ExemplarChoice choice;
    choice.exemplars = answers->exemplars;
    choice.keys = answers->exemplar_keys;
    choice.any_strategy = false;
    choice.strategy = strategy;
    choice.variability = options->variability;
    choice.u_pick = uniform01(options->seed, kStreamExemplar);
    // An auto strategy may follow the nearest exemplars whatever their label.
    choice.fall_back_to_any = !strategy_forced;
    return choice;
  }

  // One placement of `count` moves; the first limit it breaks, or nullptr with `out` filled.
  const char* place(Foot foot, int count, Strategy strategy, Attempt& out) const {
    const char* broken = nullptr;
    const bool exemplars_allowed =
        options->placement != PlacementOption::kRule && !answers->exemplars.empty() && count >= 2;
    if (exemplars_allowed) {
      const ExemplarChoice choice = choice_for(strategy);
      if (!pool_ready || pool_foot != foot || pool_strategy != strategy) {
        find_exemplars(*ctx, foot, choice, pool);
        pool_ready = true;
        pool_foot = foot;
        pool_strategy = strategy;
      }
      broken = place_from_exemplars(*ctx, foot, count, choice, pool, out.seq);
      if (broken == nullptr) {
        out.placement = Placement::kExemplar;
        out.label = out.seq.label;
        return nullptr;
      }
    }
    // The model's aggregate placement (no exemplar near, or none in the model): fitted over
    // every strategy the people used, so only for an auto strategy (a forced one gets the rules'
    // geometry); its label is the one chosen, as the rules'.
    if (options->placement != PlacementOption::kRule && !strategy_forced &&
        answers->placement != nullptr && answers->placement->fitted) {
      const char* aggregate_broken = place_from_aggregate(
          *ctx, foot, count, *answers->placement, options->variability, options->seed, out.seq);
      if (aggregate_broken == nullptr) {
        out.placement = Placement::kAggregate;
        out.label = strategy;
        return nullptr;
      }
      if (broken == nullptr || std::string_view(broken) == "no_exemplar_near") {
        broken = aggregate_broken;
      }
    }
    const Strategy geometry = rule_geometry(strategy, *answers);
    const char* rule_broken = place_by_rule(*ctx, foot, count, geometry, out.seq);
    if (rule_broken == nullptr) {
      out.placement = count == 0 ? Placement::kNone : Placement::kRule;
      // The label chosen (an "other" drawn from the model stays "other": its geometry is the
      // more likely of the two, as docs/planner.md says).
      out.label = strategy;
      return nullptr;
    }
    const bool placed_nothing = broken == nullptr ||
                                std::string_view(broken) == "no_exemplar_near" ||
                                std::string_view(broken) == "no_placement_model";
    return placed_nothing ? rule_broken : broken;
  }

  // The smallest count from `from` up that places; kMaxFootprints + 1 if none. `first_broken`
  // is the limit the count `from` broke.
  int lowest_count(Foot foot, int from, Strategy strategy, Attempt& out,
                   const char*& first_broken) const {
    first_broken = nullptr;
    for (int c = from; c <= kMaxFootprints; ++c) {
      const char* broken = place(foot, c, strategy, out);
      if (broken == nullptr) return c;
      if (first_broken == nullptr) first_broken = broken;
    }
    return kMaxFootprints + 1;
  }
};

// The placements of Search for the obstacle search (obstacle_choice.h): pass 0 keeps every
// limit, pass 1 admits null moves.
class SearchPlacer final : public VariantPlacer {
 public:
  SearchPlacer(const Search& strict, const Search& relaxed) : search_{&strict, &relaxed} {}
  const char* place(int pass, Foot foot, int count, Strategy strategy, MoveSequence& seq,
                    Placement& placement, Strategy& label) const override {
    Attempt attempt;
    const char* broken = search_[pass == 0 ? 0 : 1]->place(foot, count, strategy, attempt);
    if (broken != nullptr) return broken;
    seq = attempt.seq;
    placement = attempt.placement;
    label = attempt.label;
    return nullptr;
  }

 private:
  const Search* search_[2];
};

void note(Plan& plan, Override what, int requested, int used, const char* limit) {
  if (plan.override_count >= kMaxOverrides) return;
  plan.overrides[plan.override_count++] = {what, requested, used, limit};
}

}  // namespace

ModelTarget request_target(const PlanRequest& request) {
  const GroundPose g = goal_in_start_frame(request);
  const double bh = request.body_height_m;
  return {g.position.x / bh, g.position.y / bh,
          static_cast<double>(wrap_angle(g.heading_rad)) * static_cast<double>(kDegPerRad)};
}

PlanResult validate_request(const PlanRequest& r, const HumanLimits& limits, int subject_count) {
  if (const char* bad = invalid_limit(limits)) return fail(PlanStatus::kBadLimits, bad);
  const NamedValue values[] = {
      {r.body_height_m, "body_height_m"},
      {r.start.pelvis.position.x, "start.pelvis.x_m"},
      {r.start.pelvis.position.y, "start.pelvis.y_m"},
      {r.start.pelvis.heading_rad, "start.pelvis.heading"},
      {r.start.left.position.x, "start.left.x_m"},
      {r.start.left.position.y, "start.left.y_m"},
      {r.start.left.heading_rad, "start.left.heading"},
      {r.start.right.position.x, "start.right.x_m"},
      {r.start.right.position.y, "start.right.y_m"},
      {r.start.right.heading_rad, "start.right.heading"},
      {r.goal.position.x, "goal.x_m"},
      {r.goal.position.y, "goal.y_m"},
      {r.goal.heading_rad, "goal.heading"},
      {r.options.variability, "options.variability"},
  };
  for (const NamedValue& v : values) {
    if (!std::isfinite(v.value)) return fail(PlanStatus::kNonFiniteInput, v.name);
  }
  if (!(r.body_height_m > 0.0f)) return fail(PlanStatus::kBodyHeightNotPositive, "body_height_m");
  if (r.body_height_m < limits.min_body_height_m || r.body_height_m > limits.max_body_height_m) {
    return fail(PlanStatus::kBodyHeightImplausible, "body_height_m");
  }
  for (int i = 1; i < 13; ++i) {
    if (std::abs(values[i].value) > limits.max_coordinate_m) {
      return fail(PlanStatus::kCoordinateOutOfRange, values[i].name);
    }
  }
  const PlanOptions& o = r.options;
  if (o.step_count != kAutoStepCount && (o.step_count < 0 || o.step_count > kMaxFootprints)) {
    return fail(PlanStatus::kBadOption, "options.step_count");
  }
  if (!(o.variability >= 0.0f && o.variability <= 1.0f)) {
    return fail(PlanStatus::kBadOption, "options.variability");
  }
  if (static_cast<int>(o.starting_foot) > 2) return fail(PlanStatus::kBadOption, "options.foot");
  if (static_cast<int>(o.strategy) > 2) return fail(PlanStatus::kBadOption, "options.strategy");
  if (static_cast<int>(o.placement) > 1) return fail(PlanStatus::kBadOption, "options.placement");
  if (static_cast<int>(r.goal_frame) > 1) return fail(PlanStatus::kBadOption, "goal_frame");
  if (o.subject != kPopulationSubject && (o.subject < 0 || o.subject >= subject_count)) {
    return fail(PlanStatus::kBadOption, "options.subject");
  }

  // The start stance, in the body frame of the feet.
  const float bh = r.body_height_m;
  const GroundPose& l = r.start.left;
  const GroundPose& rt = r.start.right;
  if (feet_gap_m(l, rt, limits.foot_length_bh * bh, limits.foot_width_bh * bh) < 0.0f) {
    return fail(PlanStatus::kFeetOverlapping, "start");
  }
  const float yaw = feet_yaw_rad(l, rt) * kDegPerRad;
  if (yaw > limits.max_feet_yaw_deg || -yaw > limits.max_feet_toe_in_deg) {
    return fail(PlanStatus::kStartOutsideLimits, "start.feet_yaw");
  }
  if (!(feet_lateral_m(l, rt) > 0.0f)) return fail(PlanStatus::kFeetCrossed, "start");
  if (glm::length(rt.position - l.position) > limits.max_feet_distance_bh * bh) {
    return fail(PlanStatus::kStartOutsideLimits, "start.feet_distance");
  }
  const float max_reach = limits.max_foot_pelvis_distance_bh * bh;
  if (glm::length(l.position - r.start.pelvis.position) > max_reach) {
    return fail(PlanStatus::kStartOutsideLimits, "start.left");
  }
  if (glm::length(rt.position - r.start.pelvis.position) > max_reach) {
    return fail(PlanStatus::kStartOutsideLimits, "start.right");
  }
  const GroundPose g = goal_in_start_frame(r);
  if (!(glm::length(g.position) <= limits.max_goal_distance_bh * bh)) {
    return fail(PlanStatus::kGoalTooFar, "goal");
  }
  return validate_obstacles(r, limits);
}

PlanResult plan_footsteps(const PlanRequest& request, const HumanLimits& limits,
                          const PlannerSettings& settings, const ModelAnswers* model_answers,
                          Plan& plan) {
  PlanContext ctx = make_context(request, limits, settings);
  ModelAnswers rule;
  if (model_answers == nullptr) rule_answers(ctx, rule);
  const ModelAnswers& a = model_answers != nullptr ? *model_answers : rule;
  const PlanOptions& o = request.options;
  const float v = o.variability;
  // People do not end exactly in their start relation; with variability neither does the plan.
  const PlanContext plain = ctx;
  const bool varied = a.placement != nullptr && !goal_is_start(ctx) &&
                      vary_final_stance(ctx, *a.placement, v, o.seed);

  Plan out;
  out.model_used = model_answers != nullptr;
  out.extrapolated = !a.covered;
  out.seed = o.seed;
  out.variability = v;
  out.p_left = static_cast<float>(a.p_left);
  for (int c = 0; c <= kMaxStepCount; ++c) out.p_step_count[c] = static_cast<float>(a.p_count[c]);
  for (int s = 0; s < kStrategyCount; ++s) out.p_strategy[s] = static_cast<float>(a.p_strategy[s]);

  // The choices: forced, or drawn from the model's probabilities at this variability.
  Foot foot = Foot::kLeft;
  if (o.starting_foot != FootOption::kAuto) {
    foot = o.starting_foot == FootOption::kLeft ? Foot::kLeft : Foot::kRight;
  } else {
    const double p[2] = {a.p_left, 1.0 - a.p_left};
    foot = draw_index(p, v, uniform01(o.seed, kStreamFoot)) == 1 ? Foot::kRight : Foot::kLeft;
  }
  Strategy strategy = Strategy::kShortestPath;
  const bool strategy_forced = o.strategy != StrategyOption::kAuto;
  if (strategy_forced) {
    strategy = o.strategy == StrategyOption::kLineOfSight ? Strategy::kLineOfSight
                                                          : Strategy::kShortestPath;
  } else {
    const int s = draw_index(a.p_strategy, v, uniform01(o.seed, kStreamStrategy));
    if (s >= 0) strategy = static_cast<Strategy>(s);
  }
  int count = 2;
  if (o.step_count != kAutoStepCount) {
    count = o.step_count;
  } else if (goal_is_start(ctx)) {
    count = 0;
  } else {
    count = std::max(draw_index(a.p_count, v, uniform01(o.seed, kStreamStepCount)), 0);
  }

  TimingSource timing;
  timing.stats = a.stats;
  timing.timing = a.timing;
  timing.variability = v;
  timing.seed = o.seed;

  if (request.obstacles.count > 0) {
    // Among obstacles the variants are tried in order of nearness to the choice
    // (obstacle_choice.h), each placed as below.
    PlanContext relaxed = ctx;
    relaxed.limits.min_move_m = 0.0f;
    relaxed.limits.min_move_turn_rad = -1.0f;
    const Search strict_search{&ctx, &a,    &o,          strategy_forced,
                               {},   false, Foot::kLeft, Strategy::kShortestPath};
    const Search relaxed_search{&relaxed, &a,    &o,          strategy_forced,
                                {},       false, Foot::kLeft, Strategy::kShortestPath};
    const SearchPlacer placer(strict_search, relaxed_search);
    ObstacleProblem problem;
    problem.ctx = &ctx;
    problem.request = &request;
    problem.goal_world = goal_in_world(request);
    problem.limits = &limits;
    problem.answers = &a;
    problem.timing = timing;
    problem.chosen = {foot, strategy, count};
    problem.foot_forced = o.starting_foot != FootOption::kAuto;
    problem.strategy_forced = strategy_forced;
    problem.count_forced = o.step_count != kAutoStepCount;
    problem.placer = &placer;
    const PlanResult r = plan_among_obstacles(problem, out);
    if (r.ok()) plan = out;
    return r;
  }

  // Drawn choices (variability > 0) are drawn again, up to kRedraws times, while the foot and
  // count drawn admit no placement: a draw from the model's distribution given that a plan
  // exists, as people's choices are (a raise below is then for a count that no draw reached).
  bool drawn_placed = false;
  Attempt attempt;
  const bool foot_drawn = o.starting_foot == FootOption::kAuto;
  const bool count_drawn = o.step_count == kAutoStepCount && count > 0;
  if (v > 0.0f && (foot_drawn || count_drawn)) {
    const Search search{&ctx, &a,    &o,          strategy_forced,
                        {},   false, Foot::kLeft, Strategy::kShortestPath};
    for (std::uint32_t r = 0; r < kRedraws && !drawn_placed; ++r) {
      Foot f = foot;
      int c = count;
      if (r > 0 && foot_drawn) {
        const double p[2] = {a.p_left, 1.0 - a.p_left};
        f = draw_index(p, v, uniform01(o.seed, kStreamFoot + kStreamRedraw * r)) == 1 ? Foot::kRight
                                                                                      : Foot::kLeft;
      }
      if (r > 0 && count_drawn) {
        c = std::max(
            draw_index(a.p_count, v, uniform01(o.seed, kStreamStepCount + kStreamRedraw * r)), 0);
      }
      if (search.place(f, c, strategy, attempt) == nullptr) {
        drawn_placed = true;
        foot = f;
        count = c;
      }
    }
  }

  // The lowest count from the chosen one that respects every limit; then the other foot, then
  // the other strategy, each change reported. Should nothing place (a goal whose own final
  // footprints lie within min_move of the start, or a forced count more than the goal has moves
  // for), the same search again admitting null moves: the one documented exception.
  int used = drawn_placed ? count : kMaxFootprints + 1;
  Foot used_foot = foot;
  Strategy used_strategy = strategy;
  const char* why = nullptr;
  PlanContext relaxed = ctx;
  relaxed.limits.min_move_m = 0.0f;
  relaxed.limits.min_move_turn_rad = -1.0f;
  const PlanContext* contexts[2] = {&ctx, &relaxed};
  for (int pass = drawn_placed ? 2 : 0; pass < 2 && used > kMaxFootprints; ++pass) {
    const Search search{contexts[pass],         &a, &o, strategy_forced, {}, false, Foot::kLeft,
                        Strategy::kShortestPath};
    const char* broken = nullptr;
    used = search.lowest_count(foot, count, strategy, attempt, broken);
    used_foot = foot;
    used_strategy = strategy;
    if (pass == 0) why = broken;
    if (used > kMaxFootprints) {
      const Strategy alt =
          strategy == Strategy::kLineOfSight ? Strategy::kShortestPath : Strategy::kLineOfSight;
      const Foot feet[3] = {other(foot), foot, other(foot)};
      const Strategy strategies[3] = {strategy, alt, alt};
      for (int k = 0; k < 3 && used > kMaxFootprints; ++k) {
        const char* ignored = nullptr;
        used = search.lowest_count(feet[k], count, strategies[k], attempt, ignored);
        used_foot = feet[k];
        used_strategy = strategies[k];
      }
    }
  }
  // A final stance varied away from the start relation may not cost a move that the start
  // relation would not.
  if (varied && used > count) {
    const Search search{&plain, &a,    &o,          strategy_forced,
                        {},     false, Foot::kLeft, Strategy::kShortestPath};
    Attempt retry;
    const char* broken = nullptr;
    const int lower = search.lowest_count(foot, count, strategy, retry, broken);
    if (lower < used) {
      used = lower;
      attempt = retry;
      used_foot = foot;
      used_strategy = strategy;
      why = broken;
      ctx = plain;
    }
  }
  if (used > kMaxFootprints) return fail(PlanStatus::kNoFeasiblePlan, why != nullptr ? why : "");

  if (used_foot != foot) {
    note(out, Override::kStartingFootChanged, static_cast<int>(foot), static_cast<int>(used_foot),
         why);
  }
  if (used_strategy != strategy) {
    note(out, Override::kStrategyChanged, static_cast<int>(strategy),
         static_cast<int>(used_strategy), why);
  }
  if (used > count) note(out, Override::kStepCountRaised, count, used, why);

  out.starting_foot = used_foot;
  out.step_count = used;
  out.strategy = used == 0 ? used_strategy : attempt.label;
  out.strategy_from_exemplar =
      attempt.placement == Placement::kExemplar && attempt.label == Strategy::kOther;
  out.placement = attempt.placement;

  assemble_plan(ctx, attempt.seq, request.start, goal_in_world(request), limits, timing, out);
  plan = out;
  return {};
}

}  // namespace holostep::runtime::detail
