// What the population figures draw: one entry per usable episode (a take that starts and ends
// at rest, within the stepping range), and an honest count of what was left out and why, which
// every figure prints under its title.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/model/take_reader.h"
#include "analysis/stance/take.h"

namespace holostep::figures {

struct FigureEpisode {
  std::string take;  // the take's own name
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  double gamma_deg = 0.0;
  int bin = 0;  // runtime::gamma_bin(gamma_deg)
  int step_count = 0;
  stance::Foot starting_foot = stance::Foot::kLeft;
  stance::Strategy strategy = stance::Strategy::kOther;
};

struct FigureSettings {
  // Episodes with a target farther than this are left out: beyond short-range repositioning
  // (the seed's design reaches 0.39 bh; its measured targets 0.57 bh).
  double max_reach_bh = 1.0;
  std::string label;  // names the data in titles ("" = "the takes given")
};

struct FigureData {
  std::string label;
  int takes_read = 0;  // take files read
  std::vector<FigureEpisode> episodes;
  std::map<std::string, int> left_out;  // reason -> takes
  int left_out_total() const;
  // "N episodes of M takes read (K left out: 3 not rest-to-rest, ...)"
  std::string counts_line() const;
};

FigureData collect_episodes(const std::vector<model::TakeRecord>& takes,
                            const FigureSettings& settings);

// The target side of an episode for the left-foot shares: dx within +-kSideCentreBh of 0 is
// "ahead/behind", else "left" (dx < 0) or "right".
inline constexpr double kSideCentreBh = 0.025;
enum class TargetSide { kLeft = 0, kCentre = 1, kRight = 2 };
TargetSide target_side(double dx_bh);

// Distance rings: the seed's design radii (0, 14, 31, 50, 72 cm at its 1.86 m normalisation
// height: 0, 0.075, 0.167, 0.269, 0.387 bh) split halfway, so each ring holds one design radius.
inline constexpr double kRingEdgesBh[] = {0.0, 0.038, 0.121, 0.218, 0.328};
inline constexpr int kRingCount = 5;  // the last ring is open: [0.328, inf)
int distance_ring(double dx_bh, double dy_bh);
std::string ring_label(int ring);

// The bin's centre as a label: "0°", "+45°", "180°".
std::string gamma_bin_label(int bin);
// Bins in the order the panels show them: -135, -90, -45, 0, 45, 90, 135, 180.
inline constexpr int kBinsInPanelOrder[] = {5, 6, 7, 0, 1, 2, 3, 4};

}  // namespace holostep::figures
