// `holostep analyze --episodes`: a long session split at its rests into episodes, each a movement
// from one rest to the next, with the fields of a take (docs/formats.md §6.1).
//
// A rest: both feet in stance and the pelvis still (its speed below rest_speed_bh_per_s and its
// turn rate below rest_turn_deg_per_s, over a centred window of speed_window_s) for at least
// rest_min_s. Where it touches the start or end of the analysed range, rest_edge_min_s with the
// pelvis below edge_factor times those bounds suffices: a recording starts and stops at an
// arbitrary moment of a rest, while the body is still settling after its last step. Two rests with
// no foot lifted between them are one rest. The movement between two rests is an episode; movement
// before the first rest or after the last is not rest to rest, and is reported, not written.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"
#include "analysis/stance/strategy.h"
#include "analysis/stance/take.h"
#include "analysis/stance/take_settings.h"

namespace holostep::model {

struct EpisodeSettings {
  double rest_min_s = 0.3;
  double rest_edge_min_s = 0.15;
  double rest_speed_bh_per_s = 0.05;  // 9 cm/s for a 1.86 m body
  double rest_turn_deg_per_s = 15.0;
  // At the take's start and end the pelvis may move up to this many times faster.
  double edge_factor = 4.0;
  double speed_window_s = 0.1;
  double max_reach_bh = 0.4;  // farther targets are out of range
  stance::StrategySettings strategy;
};

struct RestInterval {
  std::size_t first = 0;  // analysed-range frames, inclusive
  std::size_t last = 0;
};

struct SessionSplit {
  std::vector<RestInterval> rests;
  // Rest-to-rest episodes, each as a take named <take>.ep<N> (N from 1) with its episode block;
  // out-of-range ones are kept with in_range false and the reason.
  std::vector<TakeRecord> episodes;
  // Movements that are not rest to rest (before the first or after the last rest): reasons.
  std::vector<std::string> not_rest_to_rest;
  // True when the take is exactly one rest-to-rest episode: it keeps its own fields and file
  // name; `episodes` then holds the take itself with its episode block.
  bool single = false;
};

// `path` as AnalyzeTakeJob::pelvis_path gives it (index 0 = take.analysed_first_frame).
SessionSplit split_session(const stance::Take& take, const stance::PelvisPath& path,
                           const EpisodeSettings& settings);

// The episode block of a take file (docs/formats.md §6.1).
void add_episode_block(nlohmann::json& take_json, const EpisodeInfo& info);

}  // namespace holostep::model
