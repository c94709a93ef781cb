// Percentage of left starting foot (Pisupati et al. 2014; Boulic et al. CASA 2016): per
// re-orientation bin, and per target distance ring and side.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/figures/figure_style.h"
#include "analysis/figures/figures.h"
#include "runtime/model/gamma_bins.h"

namespace holostep::figures {
namespace {

struct Share {
  int left = 0;
  int n = 0;
};

// Wilson score interval at 95% (z = 1.96), in percent.
void wilson_percent(const Share& s, double& lo, double& hi) {
  constexpr double z = 1.959963984540054;
  const double n = s.n;
  const double p = s.left / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
  lo = 100.0 * std::max(0.0, centre - half);
  hi = 100.0 * std::min(1.0, centre + half);
}

// One bar (share of left starts) with its interval and its "k/n" label; nothing but the label
// when n is 0.
void draw_bar(SvgWriter& svg, const PlotArea& a, double x_centre, double width, const Share& s,
              std::string_view fill, const SvgAttributes& tags) {
  if (s.n == 0) {
    svg.text(a.px(x_centre), a.py(0) - 4, "n=0", "middle", 8, {{"fill", "#777777"}});
    return;
  }
  const double pct = 100.0 * s.left / s.n;
  SvgAttributes bar = {
      {"class", "bar"},
      {"x", svg_number(a.px(x_centre - 0.5 * width))},
      {"y", svg_number(a.py(pct))},
      {"width", svg_number(a.px(x_centre + 0.5 * width) - a.px(x_centre - 0.5 * width))},
      {"height", svg_number(a.py(0) - a.py(pct))},
      {"fill", std::string(fill)},
      {"data-left", std::to_string(s.left)},
      {"data-n", std::to_string(s.n)},
      {"data-percent", svg_number(pct, 4)}};
  bar.insert(bar.end(), tags.begin(), tags.end());
  svg.leaf("rect", bar);
  double lo = 0.0;
  double hi = 0.0;
  wilson_percent(s, lo, hi);
  const double x = a.px(x_centre);
  svg.leaf("line", {{"class", "interval"},
                    {"x1", svg_number(x)},
                    {"y1", svg_number(a.py(lo))},
                    {"x2", svg_number(x)},
                    {"y2", svg_number(a.py(hi))},
                    {"stroke", "#222222"},
                    {"stroke-width", "1"}});
  for (double v : {lo, hi}) {
    svg.leaf("line", {{"x1", svg_number(x - 3)},
                      {"y1", svg_number(a.py(v))},
                      {"x2", svg_number(x + 3)},
                      {"y2", svg_number(a.py(v))},
                      {"stroke", "#222222"},
                      {"stroke-width", "1"}});
  }
  svg.text(x, a.py(hi) - 4, std::to_string(s.left) + "/" + std::to_string(s.n), "middle", 8,
           {{"class", "bar-label"}});
}

void draw_half_line(SvgWriter& svg, const PlotArea& a) {
  svg.leaf("line", {{"x1", svg_number(a.left())},
                    {"y1", svg_number(a.py(50))},
                    {"x2", svg_number(a.right())},
                    {"y2", svg_number(a.py(50))},
                    {"stroke", "#777777"},
                    {"stroke-dasharray", "4 3"},
                    {"stroke-width", "0.8"}});
}

constexpr std::array<const char*, 3> kSideNames = {"left of the start", "ahead / behind",
                                                   "right of the start"};
constexpr std::array<std::string_view, 3> kSideColours = {"#0072B2", "#9A9A9A", "#D55E00"};

}  // namespace

std::string left_foot_figure(const FigureData& data) {
  std::array<Share, runtime::kGammaBinCount> by_bin{};
  std::array<std::array<Share, 3>, kRingCount> by_ring_side{};
  Share all;
  for (const FigureEpisode& e : data.episodes) {
    const int left = e.starting_foot == stance::Foot::kLeft ? 1 : 0;
    by_bin[e.bin].left += left;
    ++by_bin[e.bin].n;
    Share& s =
        by_ring_side[distance_ring(e.dx_bh, e.dy_bh)][static_cast<int>(target_side(e.dx_bh))];
    s.left += left;
    ++s.n;
    all.left += left;
    ++all.n;
  }
  const double width = 1000;
  const double height = 470;
  const std::string title = "Left starting foot, " + data.label;
  SvgWriter svg(width, height, title,
                "Percentage of episodes that start with the left foot, per re-orientation bin "
                "and per target ring and side. " +
                    data.counts_line());
  char overall[128];
  std::snprintf(overall, sizeof overall,
                "Overall %d of %d episodes start with the left foot (%.1f%%).", all.left, all.n,
                all.n > 0 ? 100.0 * all.left / all.n : 0.0);
  draw_title_block(svg, 20, title,
                   {data.counts_line(), overall,
                    "Bars: share of left-foot starts; whiskers: Wilson 95% interval; labels: "
                    "left starts / episodes. Dashed: 50%."});

  // (a) per re-orientation bin
  const PlotArea a(70, 120, 380, 260, {0, 0, 8, 112});  // headroom for the labels
  AxesStyle style;
  style.x_numeric = false;
  style.y_label = "left starting foot (% of episodes)";
  style.x_label = "re-orientation \xCE\xB3 (bin centre)";
  svg.open("g", {{"class", "panel"}, {"id", "by-bin"}});
  draw_axes(svg, a, style);
  svg.text(a.left(), a.top() - 10, "(a) per re-orientation bin", "start", 12,
           {{"font-weight", "bold"}});
  draw_half_line(svg, a);
  for (int k = 0; k < runtime::kGammaBinCount; ++k) {
    const int bin = kBinsInPanelOrder[k];
    draw_bar(svg, a, k + 0.5, 0.6, by_bin[bin], "#5B8DB8",
             {{"data-bin", std::to_string(bin)},
              {"data-gamma", svg_number(runtime::kGammaBinCentreDeg[bin], 0)}});
    svg.text(a.px(k + 0.5), a.bottom() + 14, gamma_bin_label(bin), "middle", 9,
             {{"class", "tick-label"}});
  }
  svg.close();

  // (b) per distance ring and side
  const PlotArea b(540, 120, 430, 260, {0, 0, static_cast<double>(kRingCount), 112});
  style.x_label = "target distance ring (body heights)";
  style.y_label = "left starting foot (% of episodes)";
  svg.open("g", {{"class", "panel"}, {"id", "by-ring-side"}});
  draw_axes(svg, b, style);
  svg.text(b.left(), b.top() - 10, "(b) per target distance and side", "start", 12,
           {{"font-weight", "bold"}});
  draw_half_line(svg, b);
  for (int ring = 0; ring < kRingCount; ++ring) {
    for (int side = 0; side < 3; ++side) {
      draw_bar(svg, b, ring + 0.2 + 0.3 * side, 0.26, by_ring_side[ring][side], kSideColours[side],
               {{"data-ring", std::to_string(ring)}, {"data-side", std::to_string(side)}});
    }
    svg.text(b.px(ring + 0.5), b.bottom() + 14, ring_label(ring), "middle", 9,
             {{"class", "tick-label"}});
  }
  svg.close();
  double x = 540;
  const double y = 440;
  for (int side = 0; side < 3; ++side) {
    x = draw_swatch(svg, x, y, kSideColours[side], kSideNames[side]);
  }
  char side_note[160];
  std::snprintf(side_note, sizeof side_note,
                "side: dx < -%.3f bh left, dx > %.3f bh right, else ahead / behind", kSideCentreBh,
                kSideCentreBh);
  svg.text(540, y + 18, side_note, "start", 9, {{"fill", "#555555"}});
  return svg.finish();
}

}  // namespace holostep::figures
