// Which stepping strategy a take followed, from the pelvis path in the take frame.
//   line_of_sight: face the target's bearing β first, translate, then turn to the final heading γ;
//   shortest_path: turn toward γ from the start while translating (no detour through β);
//   other: neither (e.g. a turn in place, or a heading path matching neither).
// Rule, at the moment the pelvis has covered half the translation: its heading h½ either faces β
// (within align_tolerance_deg) or lies on the arc from 0 to γ (within the tolerance). When both
// hold (β lies on that arc), the early heading decides: line of sight already faces β at a fifth of
// the translation, shortest path has turned only a fifth of γ.
#pragma once

#include <string>
#include <vector>

#include "analysis/stance/take.h"
#include "analysis/stance/take_settings.h"

namespace holostep::stance {

struct PelvisPath {
  std::vector<double> x, y;     // take frame, metres
  std::vector<double> heading;  // take frame, radians, unwrapped (0 at calibration)
};

// `first` and `last` bound the movement (frames); dx, dy the final displacement; gamma_rad the
// final re-orientation (unwrapped along the path).
Strategy classify_strategy(const PelvisPath& path, std::size_t first, std::size_t last,
                           double body_height_m, const StrategySettings& settings,
                           std::string& reason);

}  // namespace holostep::stance
