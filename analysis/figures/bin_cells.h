// The Voronoi cells of one re-orientation bin's targets, shared by the step-count and strategy
// maps: the episodes of the bin and a cell for each distinct target among them.
#pragma once

#include <string>
#include <vector>

#include "analysis/figures/figure_data.h"
#include "analysis/figures/plot_axes.h"
#include "analysis/figures/svg_writer.h"
#include "analysis/figures/voronoi_cells.h"

namespace holostep::figures {

struct BinCells {
  std::vector<const FigureEpisode*> episodes;  // of the bin, in data order
  VoronoiResult voronoi;                       // cells[k].members index `episodes`
};

BinCells bin_cells(const FigureData& data, int bin, const Rect& clip);

// A cell's polygon in pixels with `fill` and the given attributes (class, data-*).
void draw_cell(SvgWriter& svg, const PlotArea& area, const VoronoiCell& cell, std::string_view fill,
               const SvgAttributes& tags);

// Takes of a cell's episodes, joined by ", " (for the data-takes attribute).
std::string member_takes(const BinCells& cells, const VoronoiCell& cell);

}  // namespace holostep::figures
