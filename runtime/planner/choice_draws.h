// The planner's randomness: uniform draws by (seed, stream), so that every choice and duration
// has its own stream and a plan does not depend on how many draws came before; and the way a
// variability in [0, 1] turns a distribution into a choice. Internal to the planner.
#pragma once

#include <cstdint>
#include <span>

#include "runtime/model/model_queries.h"

namespace holostep::runtime::detail {

// Streams of one plan.
enum Stream : std::uint32_t {
  kStreamFoot = 1,
  kStreamStrategy = 2,
  kStreamStepCount = 3,
  kStreamExemplar = 4,
  kStreamFirstLift = 5,
  kStreamSettle = 6,
  kStreamSwingTempo = 7,          // one per plan: the episode part of the swing durations
  kStreamDoubleSupportTempo = 8,  // and of the double supports
  kStreamSwing = 16,              // + 2 * move
  kStreamDoubleSupport = 17,      // + 2 * move
  kStreamPlacement = 64,          // + 3 * move + component (x, y, heading)
  kStreamFinalStance = 128,       // + component (left x, y, heading, right x, y, heading)
  kStreamRedraw = 256,            // the r-th redraw of the foot and the count: stream + r * this
};
// Redraws of a drawn foot and count that admit no placement (planner_core.cpp).
inline constexpr std::uint32_t kRedraws = 8;

// A uniform number in [0, 1) that depends only on (seed, stream): SplitMix64 of both.
float uniform01(std::uint64_t seed, std::uint32_t stream);

// Index drawn from probabilities p (need not sum to 1; negative or NaN entries count as 0) with
// the distribution sharpened as variability falls: p^(1/variability), so variability 1 draws from
// p and variability 0 takes the most likely (the lowest index among ties). -1 if all are 0.
int draw_index(std::span<const double> p, float variability, float u);

// The standard normal distribution's quantile at u in (0, 1) (Acklam's rational approximation,
// relative error below 1.2e-9; u is clamped to [1e-7, 1 - 1e-7]).
float normal_quantile(float u);

// A value drawn from quantiles: at cumulative probability 0.5 + variability (u - 0.5), so
// variability 0 gives the median and 1 the whole distribution.
float draw_quantile(const Quantiles& q, float variability, float u);

}  // namespace holostep::runtime::detail
