// Voronoi cells of targets, clipped to a plot rectangle (the seed's step-count and strategy maps).
// Boost.Polygon's sweep-line Voronoi gives the diagram; each cell's polygon is then the
// rectangle cut by the bisector between its site and each neighbour the diagram names (the
// other side of each of its edges). That is exactly the clipped cell, and it needs no special
// case for infinite edges (a hull site's cell is unbounded), for all-collinear sites (no
// Voronoi vertex at all) or for a lone site (the whole rectangle).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/figures/geometry.h"

namespace holostep::figures {

struct VoronoiCell {
  Point2 site;                       // as used (snapped to the integer lattice, see below)
  std::vector<std::size_t> members;  // indices of the input sites at this place, increasing
  std::vector<Point2> polygon;       // counter-clockwise; empty only for a site outside `clip`
                                     // whose cell misses it
};

struct VoronoiResult {
  bool ok = false;
  std::string error;               // why not ok
  std::vector<VoronoiCell> cells;  // one per distinct site, in order of first appearance
  std::size_t vertex_count = 0;    // Voronoi vertices Boost found (informational, for tests)
};

// Boost.Polygon works on integers: sites are snapped to a lattice of `lattice_steps` steps
// across the larger side of `clip`, and sites that land on the same lattice point are one cell
// (duplicates: repeated trials of the same target). Non-finite sites and an empty rectangle
// are errors.
VoronoiResult voronoi_cells(std::span<const Point2> sites, const Rect& clip,
                            double lattice_steps = 1.0e8);

}  // namespace holostep::figures
