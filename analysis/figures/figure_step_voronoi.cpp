// Voronoi maps of step counts per re-orientation bin (Boulic et al. CASA 2016, after Pisupati
// et al. 2014): each episode's target owns the part of the plane nearest to it, coloured by the
// number of steps the person took to reach it.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "analysis/figures/bin_cells.h"
#include "analysis/figures/figure_style.h"
#include "analysis/figures/figures.h"
#include "runtime/model/gamma_bins.h"

namespace holostep::figures {
namespace {

// The counts of a cell's episodes, increasing ("3" or, for a repeated target, "3,4").
std::vector<int> cell_counts(const BinCells& cells, const VoronoiCell& cell) {
  std::vector<int> counts;
  for (std::size_t m : cell.members) counts.push_back(cells.episodes[m]->step_count);
  std::sort(counts.begin(), counts.end());
  return counts;
}

std::string joined(const std::vector<int>& v, const char* sep) {
  std::string s;
  for (int c : v) {
    if (!s.empty()) s += sep;
    s += std::to_string(c);
  }
  return s;
}

}  // namespace

std::string step_count_voronoi_figure(const FigureData& data) {
  const Rect extent = map_extent(data);
  const MapPage page = map_page(extent);
  const std::string title = "Step counts per re-orientation, " + data.label;
  SvgWriter svg(page.width, page.height, title,
                "Voronoi cells of the episodes' targets, one map per re-orientation bin, coloured "
                "by step count. " +
                    data.counts_line());
  draw_title_block(
      svg, 20, title,
      {data.counts_line(),
       "Each cell is the part of the plot nearest to one target (dx, dy: the goal pelvis in the "
       "start body frame); colour and number: the steps taken to reach it.",
       "Start: the body at the origin facing +y (triangle). A repeated target shows both counts "
       "(\"3/4\") and is coloured by the lower. Cells clipped to the plot."});
  std::map<int, int> episodes_per_count;
  for (const FigureEpisode& e : data.episodes) ++episodes_per_count[e.step_count];

  for (int bin = 0; bin < runtime::kGammaBinCount; ++bin) {
    const PlotArea& area = page.panels[bin];
    const BinCells cells = bin_cells(data, bin, extent);
    std::string subtitle = "n = " + std::to_string(cells.episodes.size()) + " episodes";
    if (!cells.episodes.empty()) {
      std::vector<int> counts;
      for (const FigureEpisode* e : cells.episodes) counts.push_back(e->step_count);
      std::sort(counts.begin(), counts.end());
      subtitle += ", steps " + std::to_string(counts.front()) + "-" +
                  std::to_string(counts.back()) + ", median " +
                  std::to_string(counts[(counts.size() - 1) / 2]);
    }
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
        const std::vector<int> counts = cell_counts(cells, cell);
        draw_cell(svg, area, cell, step_count_colour(counts.front()),
                  {{"class", "voronoi-cell"},
                   {"data-steps", joined(counts, ",")},
                   {"data-takes", member_takes(cells, cell)},
                   {"data-dx", svg_number(cell.site.x, 4)},
                   {"data-dy", svg_number(cell.site.y, 4)}});
      }
      svg.close();
      svg.open("g", {{"class", "labels"}});
      for (const VoronoiCell& cell : cells.voronoi.cells) {
        const std::vector<int> counts = cell_counts(cells, cell);
        const double x = area.px(cell.site.x);
        const double y = area.py(cell.site.y);
        svg.leaf("circle", {{"class", "site"},
                            {"cx", svg_number(x)},
                            {"cy", svg_number(y)},
                            {"r", "1.3"},
                            {"fill", std::string(step_count_text_colour(counts.front()))}});
        svg.text(x, y - 3, joined(counts, "/"), "middle", 8,
                 {{"class", "cell-label"},
                  {"fill", std::string(step_count_text_colour(counts.front()))}});
      }
      svg.close();
    }
    draw_start_marker(svg, area);
    svg.close();
  }

  svg.open("g", {{"class", "legend"}});
  double x = 62;
  svg.text(x, page.legend_top + 1, "steps (episodes):", "start", 10);
  x += 100;
  for (const auto& [count, n] : episodes_per_count) {
    const std::string label = std::to_string(count) + " (" + std::to_string(n) + ")";
    x = draw_swatch(svg, x, page.legend_top, step_count_colour(count), label,
                    {{"class", "legend-swatch"}, {"data-steps", std::to_string(count)}});
  }
  if (!episodes_per_count.empty() && episodes_per_count.rbegin()->first > kMaxColouredCount) {
    svg.text(x, page.legend_top + 1,
             "(" + std::to_string(kMaxColouredCount) + " and more share the darkest colour)",
             "start", 9, {{"fill", "#555555"}});
  }
  svg.close();
  return svg.finish();
}

}  // namespace holostep::figures
