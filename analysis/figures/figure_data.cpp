#include "analysis/figures/figure_data.h"

#include <cmath>
#include <cstdio>

#include "runtime/model/gamma_bins.h"

namespace holostep::figures {

int FigureData::left_out_total() const {
  int n = 0;
  for (const auto& [reason, count] : left_out) n += count;
  return n;
}

std::string FigureData::counts_line() const {
  std::string s = std::to_string(episodes.size()) + " episodes of " + std::to_string(takes_read) +
                  " takes read";
  if (!left_out.empty()) {
    s += " (" + std::to_string(left_out_total()) + " left out:";
    bool first = true;
    for (const auto& [reason, count] : left_out) {
      s += (first ? " " : "; ") + std::to_string(count) + " " + reason;
      first = false;
    }
    s += ")";
  }
  return s;
}

FigureData collect_episodes(const std::vector<model::TakeRecord>& takes,
                            const FigureSettings& settings) {
  FigureData data;
  data.label = settings.label.empty() ? "the takes given" : settings.label;
  for (const model::TakeRecord& r : takes) {
    ++data.takes_read;
    const stance::Take& t = r.take;
    std::string reason;
    if (r.episode.present && !r.episode.in_range) {
      reason = "out of range (" + r.episode.out_of_range_reason + ")";
    } else if (!t.starts_at_rest || !t.starting_foot) {
      reason = "not starting at rest";
    } else if (!t.ends_at_rest) {
      reason = "not ending at rest";
    } else if (std::hypot(t.dx_bh, t.dy_bh) > settings.max_reach_bh) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "target beyond %.2f bh", settings.max_reach_bh);
      reason = buf;
    }
    if (!reason.empty()) {
      ++data.left_out[reason];
      continue;
    }
    FigureEpisode e;
    e.take = t.name;
    e.dx_bh = t.dx_bh;
    e.dy_bh = t.dy_bh;
    e.gamma_deg = t.gamma_deg;
    e.bin = runtime::gamma_bin(t.gamma_deg);
    e.step_count = t.step_count;
    e.starting_foot = *t.starting_foot;
    e.strategy = t.strategy;
    data.episodes.push_back(e);
  }
  return data;
}

TargetSide target_side(double dx_bh) {
  if (dx_bh < -kSideCentreBh) return TargetSide::kLeft;
  if (dx_bh > kSideCentreBh) return TargetSide::kRight;
  return TargetSide::kCentre;
}

int distance_ring(double dx_bh, double dy_bh) {
  const double r = std::hypot(dx_bh, dy_bh);
  int ring = 0;
  while (ring + 1 < kRingCount && r >= kRingEdgesBh[ring + 1]) ++ring;
  return ring;
}

std::string ring_label(int ring) {
  char buf[64];
  if (ring + 1 < kRingCount) {
    std::snprintf(buf, sizeof buf, "%.3f-%.3f", kRingEdgesBh[ring], kRingEdgesBh[ring + 1]);
  } else {
    std::snprintf(buf, sizeof buf, "\xE2\x89\xA5 %.3f", kRingEdgesBh[ring]);  // ≥
  }
  return buf;
}

std::string gamma_bin_label(int bin) {
  const int c = static_cast<int>(runtime::kGammaBinCentreDeg[bin]);
  std::string s;
  if (c > 0 && c < 180) s += '+';
  s += std::to_string(c);
  s += "\xC2\xB0";  // °
  return s;
}

}  // namespace holostep::figures
