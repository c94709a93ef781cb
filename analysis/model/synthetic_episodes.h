// Synthetic episodes with known stepping rules, as analysed takes (stance::Take): what the fit's
// tests and benchmark use at volumes no capture reaches. Each has a random target within reach,
// a starting foot drawn from P(left) = sigmoid(-15 dx + 1.2 sin gamma), a count of 2 + 4 dist +
// 1.5 |sin(gamma/2)| (rounded, with noise), alternating foot moves from the rest to feet around
// the target, and regular timings. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/stance/take.h"

namespace holostep::model {

struct SyntheticEpisodeSettings {
  int count = 100;
  std::uint64_t seed = 1;
  double max_reach_bh = 0.4;
  double body_height_m = 1.80;
  std::string name_prefix = "syn";
  int extra_moves = 0;               // added to every count (a careful stepper)
  double left_bias = 0.0;            // added to the logit of P(left) (a footed stepper)
  double line_of_sight_share = 0.1;  // of the episodes that translate
};

// The generating rule's P(left), for tests that compare a fit with the truth.
double synthetic_p_left(double dx_bh, double gamma_deg, double left_bias = 0.0);

std::vector<stance::Take> synthetic_episodes(const SyntheticEpisodeSettings& settings);

}  // namespace holostep::model
