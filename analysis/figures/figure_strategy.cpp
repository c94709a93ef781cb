// The strategy map (Boulic et al. CASA 2016; Pisupati et al. 2014): per re-orientation bin, the
// Voronoi cells of the targets coloured by the strategy the analysis labelled (line of sight,
// shortest path, other; analysis/stance/strategy.h says how).
#include <array>
#include <string>

#include "analysis/figures/bin_cells.h"
#include "analysis/figures/figure_style.h"
#include "analysis/figures/figures.h"
#include "runtime/model/gamma_bins.h"

namespace holostep::figures {
namespace {

constexpr std::array<stance::Strategy, 3> kStrategies = {
    stance::Strategy::kLineOfSight, stance::Strategy::kShortestPath, stance::Strategy::kOther};

// Short letters for a cell's label: L(ine of sight), S(hortest path), O(ther).
char strategy_letter(stance::Strategy s) {
  return s == stance::Strategy::kLineOfSight    ? 'L'
         : s == stance::Strategy::kShortestPath ? 'S'
                                                : 'O';
}

}  // namespace

std::string strategy_map_figure(const FigureData& data) {
  const Rect extent = map_extent(data);
  const MapPage page = map_page(extent);
  const std::string title = "Stepping strategy per re-orientation, " + data.label;
  SvgWriter svg(page.width, page.height, title,
                "Voronoi cells of the episodes' targets, one map per re-orientation bin, coloured "
                "by the strategy label. " +
                    data.counts_line());
  draw_title_block(
      svg, 20, title,
      {data.counts_line(),
       "Line of sight: the body first turns to face the target, walks, then turns to the goal "
       "heading; shortest path: it turns while it translates; other: neither (or a turn in "
       "place).",
       "Cells: the part of the plot nearest to each target; letter L / S / O per episode (a "
       "repeated target shows each). Start at the origin facing +y."});
  std::array<int, 3> totals{};
  for (int bin = 0; bin < runtime::kGammaBinCount; ++bin) {
    const PlotArea& area = page.panels[bin];
    const BinCells cells = bin_cells(data, bin, extent);
    std::array<int, 3> counts{};
    for (const FigureEpisode* e : cells.episodes) ++counts[static_cast<int>(e->strategy)];
    for (int k = 0; k < 3; ++k) totals[k] += counts[k];
    const std::string subtitle = "n = " + std::to_string(cells.episodes.size()) + ": LoS " +
                                 std::to_string(counts[0]) + ", SP " + std::to_string(counts[1]) +
                                 ", other " + std::to_string(counts[2]);
    SvgAttributes panel_tags = {{"class", "panel"},
                                {"data-bin", std::to_string(bin)},
                                {"data-gamma", svg_number(runtime::kGammaBinCentreDeg[bin], 0)},
                                {"data-episodes", std::to_string(cells.episodes.size())}};
    const SvgAttributes extent_tags = area_tags(area);
    panel_tags.insert(panel_tags.end(), extent_tags.begin(), extent_tags.end());
    svg.open("g", panel_tags);
    draw_map_axes(svg, area, bin, subtitle);
    if (!cells.voronoi.ok) {
      svg.text(area.left() + 6, area.top() + 16, "no map: " + cells.voronoi.error, "start", 9,
               {{"class", "error"}, {"fill", "#B00000"}});
    } else {
      svg.open("g", {{"class", "cells"}});
      for (const VoronoiCell& cell : cells.voronoi.cells) {
        // A repeated target is coloured by its first episode's label; its letters show all.
        const stance::Strategy first = cells.episodes[cell.members.front()]->strategy;
        std::string labels;
        for (std::size_t m : cell.members) {
          if (!labels.empty()) labels += ',';
          labels += stance::to_string(cells.episodes[m]->strategy);
        }
        draw_cell(svg, area, cell, strategy_colour(first),
                  {{"class", "voronoi-cell"},
                   {"data-strategy", labels},
                   {"data-takes", member_takes(cells, cell)},
                   {"data-dx", svg_number(cell.site.x, 4)},
                   {"data-dy", svg_number(cell.site.y, 4)}});
      }
      svg.close();
      svg.open("g", {{"class", "labels"}});
      for (const VoronoiCell& cell : cells.voronoi.cells) {
        std::string letters;
        for (std::size_t m : cell.members) {
          if (!letters.empty()) letters += '/';
          letters += strategy_letter(cells.episodes[m]->strategy);
        }
        svg.text(area.px(cell.site.x), area.py(cell.site.y) + 3, letters, "middle", 8,
                 {{"class", "cell-label"}});
      }
      svg.close();
    }
    draw_start_marker(svg, area);
    svg.close();
  }
  svg.open("g", {{"class", "legend"}});
  double x = 62;
  for (int k = 0; k < 3; ++k) {
    x = draw_swatch(svg, x, page.legend_top, strategy_colour(kStrategies[k]),
                    std::string(1, strategy_letter(kStrategies[k])) + " " +
                        strategy_label(kStrategies[k]) + " (" + std::to_string(totals[k]) + ")",
                    {{"class", "legend-swatch"},
                     {"data-strategy", stance::to_string(kStrategies[k])},
                     {"data-count", std::to_string(totals[k])}});
  }
  svg.close();
  return svg.finish();
}

}  // namespace holostep::figures
