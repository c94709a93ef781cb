#include "analysis/figures/voronoi_cells.h"

#include <algorithm>
#include <boost/polygon/voronoi.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace holostep::figures {
namespace {

using LatticePoint = boost::polygon::point_data<std::int32_t>;

}  // namespace

VoronoiResult voronoi_cells(std::span<const Point2> sites, const Rect& clip, double lattice_steps) {
  VoronoiResult result;
  if (!(clip.width() > 0.0) || !(clip.height() > 0.0) || !std::isfinite(clip.width()) ||
      !std::isfinite(clip.height())) {
    result.error = "the clip rectangle is empty or not finite";
    return result;
  }
  // Boost's integer input must stay within 32 bits, with margin for its own arithmetic.
  if (!(lattice_steps >= 1.0 && lattice_steps <= 1.0e9)) {
    result.error = "lattice_steps must lie in [1, 1e9]";
    return result;
  }
  const double extent = std::max(clip.width(), clip.height());
  const double step = extent / lattice_steps;
  const double cx = 0.5 * (clip.x_lo + clip.x_hi);
  const double cy = 0.5 * (clip.y_lo + clip.y_hi);
  // Sites far outside the rectangle would overflow the lattice: they cannot own any of it
  // unless every site is far, so they are kept only up to a bound (and get no polygon).
  const double max_abs = 1.0e9;
  std::vector<LatticePoint> lattice;
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> cell_of;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Point2 p = sites[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      result.error = "site " + std::to_string(i) + " is not finite";
      return result;
    }
    const double gx = std::round((p.x - cx) / step);
    const double gy = std::round((p.y - cy) / step);
    if (std::abs(gx) > max_abs || std::abs(gy) > max_abs) {
      result.error = "site " + std::to_string(i) + " lies too far outside the clip rectangle";
      return result;
    }
    const auto key = std::make_pair(static_cast<std::int64_t>(gx), static_cast<std::int64_t>(gy));
    auto [it, inserted] = cell_of.emplace(key, result.cells.size());
    if (inserted) {
      VoronoiCell cell;
      cell.site = {cx + gx * step, cy + gy * step};
      result.cells.push_back(cell);
      lattice.emplace_back(static_cast<std::int32_t>(gx), static_cast<std::int32_t>(gy));
    }
    result.cells[it->second].members.push_back(i);
  }

  // Neighbours of each cell, from the edges around it (each edge's twin lies in the other cell).
  std::vector<std::vector<std::size_t>> neighbours(result.cells.size());
  if (lattice.size() > 1) {
    boost::polygon::voronoi_diagram<double> diagram;
    boost::polygon::construct_voronoi(lattice.begin(), lattice.end(), &diagram);
    result.vertex_count = diagram.num_vertices();
    for (const auto& cell : diagram.cells()) {
      const auto* edge = cell.incident_edge();
      if (edge == nullptr) continue;
      const std::size_t self = cell.source_index();
      do {
        neighbours[self].push_back(edge->twin()->cell()->source_index());
        edge = edge->next();
      } while (edge != cell.incident_edge());
    }
  }

  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    VoronoiCell& cell = result.cells[i];
    std::vector<Point2> poly = {{clip.x_lo, clip.y_lo},
                                {clip.x_hi, clip.y_lo},
                                {clip.x_hi, clip.y_hi},
                                {clip.x_lo, clip.y_hi}};
    // Bisector of site i and neighbour j, in lattice units about the rectangle's centre (exact
    // integers, so the line is as the diagram has it): keep |p - s_i| <= |p - s_j|, i.e.
    // (s_j - s_i) . p <= (|s_j|^2 - |s_i|^2) / 2.
    const double xi = lattice[i].x();
    const double yi = lattice[i].y();
    for (std::size_t j : neighbours[i]) {
      const double xj = lattice[j].x();
      const double yj = lattice[j].y();
      const double a = xj - xi;
      const double b = yj - yi;
      const double c = 0.5 * ((xj * xj + yj * yj) - (xi * xi + yi * yi));
      // The polygon is in data units: p = centre + step * g.
      poly = clip_half_plane(poly, a, b, c * step + a * cx + b * cy);
      if (poly.empty()) break;
    }
    cell.polygon = std::move(poly);
  }
  result.ok = true;
  return result;
}

}  // namespace holostep::figures
