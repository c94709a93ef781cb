// Step timing and geometry as quantiles, over all episodes and per step kind; and the coverage
// grid of the fitted targets.
#include <algorithm>
#include <cmath>

#include "analysis/model/head_fits.h"

namespace holostep::model {

QuantileSummary summarise(std::vector<double> values, int min_count) {
  QuantileSummary q;
  if (values.empty() || static_cast<int>(values.size()) < std::max(1, min_count)) return q;
  std::sort(values.begin(), values.end());
  constexpr std::array<double, 9> kLevels = {0.0, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 1.0};
  const double last = static_cast<double>(values.size() - 1);
  for (int i = 0; i < 9; ++i) {
    const double h = last * kLevels[i];
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(values.size() - 1, lo + 1);
    q.q[i] = values[lo] + (h - std::floor(h)) * (values[hi] - values[lo]);
  }
  q.count = static_cast<int>(values.size());
  return q;
}

StatisticsFit fit_statistics(const Samples& s, const FitSettings& settings, bool aggregate_only) {
  const int need = aggregate_only ? settings.min_aggregate_count : 1;
  std::vector<double> swing, ds, first, settle, gap;
  std::array<std::vector<double>, kMoveKindCount> len, wid, turn;
  StatisticsFit st;
  for (const EpisodeSample* e : s) {
    for (const FootMove& m : e->moves) {
      swing.push_back(m.land_s - m.lift_s);
      const int k = static_cast<int>(m.kind);
      ++st.kind_count[k];
      len[k].push_back(m.length_bh);
      wid[k].push_back(m.width_bh);
      turn[k].push_back(m.heading_change_deg);
    }
    ds.insert(ds.end(), e->double_support_s.begin(), e->double_support_s.end());
    if (e->first_lift_s) first.push_back(*e->first_lift_s);
    if (e->settle_s) settle.push_back(*e->settle_s);
    gap.push_back(e->rest_foot_gap_bh);
  }
  st.swing_s = summarise(swing, need);
  st.double_support_s = summarise(ds, need);
  st.first_lift_s = summarise(first, need);
  st.settle_s = summarise(settle, need);
  st.rest_foot_gap_bh = summarise(gap, need);
  for (int k = 0; k < kMoveKindCount; ++k) {
    st.length_bh[k] = summarise(len[k], need);
    st.width_bh[k] = summarise(wid[k], need);
    st.heading_change_deg[k] = summarise(turn[k], need);
  }
  return st;
}

CoverageFit fit_coverage(const Samples& s, const FitSettings& settings) {
  CoverageFit c;
  // The reach: the farthest fitted target rounded up to 0.05 bh (at most --max-reach when it is
  // set), so the model covers the range its data does and no farther.
  double farthest = 0.0;
  for (const EpisodeSample* e : s) farthest = std::max(farthest, std::hypot(e->dx_bh, e->dy_bh));
  double reach = std::max(0.1, std::ceil(farthest / 0.05 - 1e-9) * 0.05 + 1e-9);
  reach = std::round(reach * 1000.0) / 1000.0;
  if (reach <= farthest) reach += 0.05;
  if (settings.max_reach_bh > 0.0) reach = std::min(reach, settings.max_reach_bh);
  // 0.05 bh (in place), then rings of 0.1 bh (wider when 8 rings would not reach), the last at
  // the reach.
  const int kMaxRings = 8;
  double width = 0.1;
  if (0.05 + width * (kMaxRings - 1) < reach) {
    width = std::ceil((reach - 0.05) / (kMaxRings - 1) / 0.05) * 0.05;
  }
  c.ring_outer_bh.push_back(0.05);
  for (int i = 1; 0.05 + width * i < reach - 1e-9 && i < kMaxRings - 1; ++i) {
    c.ring_outer_bh.push_back(std::round((0.05 + width * i) * 1000.0) / 1000.0);
  }
  if (reach > c.ring_outer_bh.back() + 1e-9) c.ring_outer_bh.push_back(reach);
  c.sectors = settings.coverage_sectors;
  c.neighbourhood = settings.coverage_neighbourhood;
  c.min_count = settings.coverage_min_count;
  c.counts.assign(kBinCount * c.ring_outer_bh.size() * c.sectors, 0);
  for (const EpisodeSample* e : s) {
    const double dist = std::hypot(e->dx_bh, e->dy_bh);
    int ring = 0;
    while (ring < static_cast<int>(c.ring_outer_bh.size()) && dist >= c.ring_outer_bh[ring]) ++ring;
    if (ring == static_cast<int>(c.ring_outer_bh.size())) continue;
    const int bin = gamma_bin_of(e->gamma_deg);
    if (ring == 0) {
      for (int sec = 0; sec < c.sectors; ++sec) ++c.at(bin, 0, sec);
      continue;
    }
    const double bearing = std::atan2(-e->dx_bh, e->dy_bh) * 180.0 / 3.14159265358979323846;
    const double w = 360.0 / c.sectors;
    const double k = std::floor((bearing + 0.5 * w) / w);
    int sec = static_cast<int>(std::fmod(k, static_cast<double>(c.sectors)));
    if (sec < 0) sec += c.sectors;
    ++c.at(bin, ring, std::clamp(sec, 0, c.sectors - 1));
  }
  return c;
}

}  // namespace holostep::model
