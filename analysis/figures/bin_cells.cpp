#include "analysis/figures/bin_cells.h"

namespace holostep::figures {

BinCells bin_cells(const FigureData& data, int bin, const Rect& clip) {
  BinCells out;
  std::vector<Point2> sites;
  for (const FigureEpisode& e : data.episodes) {
    if (e.bin != bin) continue;
    out.episodes.push_back(&e);
    sites.push_back({e.dx_bh, e.dy_bh});
  }
  out.voronoi = voronoi_cells(sites, clip);
  return out;
}

void draw_cell(SvgWriter& svg, const PlotArea& area, const VoronoiCell& cell, std::string_view fill,
               const SvgAttributes& tags) {
  SvgAttributes a = {{"points", svg_points(area, cell.polygon)},
                     {"fill", std::string(fill)},
                     {"stroke", "#FFFFFF"},
                     {"stroke-width", "0.8"}};
  a.insert(a.end(), tags.begin(), tags.end());
  svg.leaf("polygon", a);
}

std::string member_takes(const BinCells& cells, const VoronoiCell& cell) {
  std::string s;
  for (std::size_t m : cell.members) {
    if (!s.empty()) s += ", ";
    s += cells.episodes[m]->take;
  }
  return s;
}

}  // namespace holostep::figures
