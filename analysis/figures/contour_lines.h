// Level sets of a scalar field sampled on a regular grid, by marching squares: the QDA
// probability contours of the starting-foot figure. Each grid cell's corners are classified
// above / not above the level, crossings are placed by linear interpolation along the cell's
// edges, ambiguous (saddle) cells are resolved by the mean of the four corners, and the
// segments are joined into polylines through the grid edges they share.
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/figures/geometry.h"

namespace holostep::figures {

// values[j * nx + i] is the field at (x0 + i * dx, y0 + j * dy); NaN marks "no value" and the
// cells touching it are skipped.
struct ScalarGrid {
  double x0 = 0.0;
  double y0 = 0.0;
  double dx = 1.0;
  double dy = 1.0;
  std::size_t nx = 0;
  std::size_t ny = 0;
  std::vector<double> values;
  double at(std::size_t i, std::size_t j) const { return values[j * nx + i]; }
};

struct ContourLine {
  std::vector<Point2> points;
  bool closed = false;  // the last point equals the first
};

// Every polyline where the field equals `level`. Open lines end on the grid's border or at a
// skipped cell. A grid smaller than 2 x 2 gives none.
std::vector<ContourLine> contour_lines(const ScalarGrid& grid, double level);

}  // namespace holostep::figures
