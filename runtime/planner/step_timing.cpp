#include "runtime/planner/step_timing.h"

#include <algorithm>
#include <cmath>

#include "runtime/core/support_pose.h"
#include "runtime/planner/choice_draws.h"

namespace holostep::runtime::detail {
namespace {

float draw_or(const Quantiles* q, float prior, const TimingSource& timing, std::uint32_t stream) {
  if (q == nullptr) return prior;
  const float v = draw_quantile(*q, timing.variability, uniform01(timing.seed, stream));
  return std::isfinite(v) ? v : prior;
}

// A residual drawn from a fitted spread at uniform u: its median at variability 0.
float residual_at(const Quantiles& q, const TimingSource& timing, float u) {
  if (q.count <= 0) return 0.0f;
  const float v = draw_quantile(q, timing.variability, u);
  return std::isfinite(v) ? v : 0.0f;
}
float residual(const Quantiles& q, const TimingSource& timing, std::uint32_t stream) {
  return residual_at(q, timing, uniform01(timing.seed, stream));
}

// v, or its reflection above `least` when below it.
float above(float v, float least) { return v >= least ? v : least + (least - v); }

}  // namespace

void move_times(const PlanContext& ctx, const MoveSequence& seq, const HumanLimits& limits,
                const TimingSource& timing, Plan& plan, float& settle_s) {
  const PlannerSettings& s = *ctx.settings;
  const StepStatistics* st = timing.stats;
  const TimingModel* tm = timing.timing;
  const bool fitted_swing = tm != nullptr && tm->swing_s.fitted;
  const bool fitted_ds = tm != nullptr && tm->double_support_s.fitted;
  float first_lift = seq.timed ? seq.first_lift_s
                               : draw_or(st ? &st->first_lift_s : nullptr, s.prior_first_lift_s,
                                         timing, kStreamFirstLift);
  settle_s = seq.timed
                 ? seq.settle_s
                 : draw_or(st ? &st->settle_s : nullptr, s.prior_settle_s, timing, kStreamSettle);
  if (!std::isfinite(first_lift)) first_lift = s.prior_first_lift_s;
  if (!(std::isfinite(settle_s) && settle_s > 0.0f)) settle_s = s.prior_settle_s;
  first_lift = std::max(first_lift, limits.min_first_lift_s);
  // One person's tempo in one trial: a part of every swing (and of every double support) that
  // the plan draws once; the two correlated as the model's episodes show (Gaussian copula).
  const float u_swing = uniform01(timing.seed, kStreamSwingTempo);
  float u_ds = uniform01(timing.seed, kStreamDoubleSupportTempo);
  if (fitted_swing && fitted_ds) {
    const double rho = std::clamp(tm->double_support_s.tempo_correlation, -1.0, 1.0);
    const double z =
        rho * normal_quantile(u_swing) + std::sqrt(1.0 - rho * rho) * normal_quantile(u_ds);
    u_ds = static_cast<float>(0.5 * std::erfc(-z / std::sqrt(2.0)));
  }
  const float swing_tempo =
      fitted_swing ? residual_at(tm->swing_s.episode_residual, timing, u_swing) : 0.0f;
  const float ds_tempo =
      fitted_ds ? residual_at(tm->double_support_s.episode_residual, timing, u_ds) : 0.0f;
  std::array<GroundPose, 2> feet = ctx.start;
  std::array<double, kMoveTermCount> previous{};
  float t = first_lift;
  for (int j = 0; j < seq.count; ++j) {
    const int i = index(foot_of_move(seq.first, j));
    const MoveMeasures m = measure_move(feet[i], seq.pose[j], feet[1 - i]);
    const std::array<double, kMoveTermCount> terms =
        move_terms(m.displacement / ctx.body_height_m, m.turn_rad);
    feet[i] = seq.pose[j];
    if (j > 0 && fitted_ds && !seq.timed) {
      // The pause before this move, from this move and the one before it.
      const float ds =
          static_cast<float>(mean_double_support_s(tm->double_support_s, terms, previous, j == 1,
                                                   j == seq.count - 1)) +
          ds_tempo +
          residual(tm->double_support_s.move_residual[place_in_plan(j == 1, j == seq.count - 1)],
                   timing, kStreamDoubleSupport + 2 * static_cast<std::uint32_t>(j - 1));
      t = plan.footprints[j - 1].land_s +
          above(std::isfinite(ds) ? ds : s.prior_double_support_s, limits.min_double_support_s);
    }
    previous = terms;
    float lift = 0.0f;
    float land = 0.0f;
    if (seq.timed) {
      lift = first_lift + (seq.lift_s[j] - seq.lift_s[0]);
      land = first_lift + (seq.land_s[j] - seq.lift_s[0]);
    } else {
      const std::uint32_t stream = kStreamSwing + 2 * static_cast<std::uint32_t>(j);
      const float swing =
          fitted_swing
              ? static_cast<float>(mean_swing_s(tm->swing_s, terms, j == 0, j == seq.count - 1)) +
                    swing_tempo +
                    residual(tm->swing_s.move_residual[place_in_plan(j == 0, j == seq.count - 1)],
                             timing, stream)
              : draw_or(st ? &st->swing_s : nullptr, s.prior_swing_s, timing, stream);
      lift = t;
      // A modelled swing shorter than the limit is reflected above it (no pile-up of plans at
      // the limit, which people's durations do not show); the statistics' draws are clamped.
      land = t + (fitted_swing ? above(swing, limits.min_swing_s) : swing);
    }
    // Alternation: a foot lifts only once the other has landed, after some double support.
    if (j > 0) lift = std::max(lift, plan.footprints[j - 1].land_s + limits.min_double_support_s);
    if (!std::isfinite(lift)) lift = t;
    if (!(std::isfinite(land) && land >= lift + limits.min_swing_s)) {
      land = lift + limits.min_swing_s;
    }
    plan.footprints[j].lift_s = lift;
    plan.footprints[j].land_s = land;
    if (!fitted_ds || seq.timed) {
      const float ds = draw_or(st ? &st->double_support_s : nullptr, s.prior_double_support_s,
                               timing, kStreamDoubleSupport + 2 * static_cast<std::uint32_t>(j));
      t = land + std::max(ds, limits.min_double_support_s);
    }
  }
}

}  // namespace holostep::runtime::detail
