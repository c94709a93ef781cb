// A coarse grid of values over repositioning targets (dx, dy in body heights, gamma): what the
// smoothing predictors of holostep.model/1 store (k nearest targets, kernel-weighted means;
// docs/model-format.md §Grids). The fit evaluates its smoother at the nodes only, so a model
// holds values at fixed nodes and never a fitted target. Read by trilinear interpolation, clamped
// at the planar edges and periodic in gamma; no allocation.
#pragma once

#include <span>
#include <vector>

namespace holostep::runtime {

// Values per node at most (a step count distribution over 0 .. kMaxStepCount).
inline constexpr int kMaxGridWidth = 17;
inline constexpr int kMaxGridNodesPerAxis = 64;
inline constexpr int kMaxGridGammaNodes = 36;

struct TargetGrid {
  double dx0_bh = 0.0;  // the first node's dx and dy
  double dy0_bh = 0.0;
  double step_bh = 0.1;  // node spacing along dx and dy
  int nx = 0;            // nodes along dx, dy
  int ny = 0;
  int gamma_nodes = 8;  // node i at gamma = i * 360 / gamma_nodes degrees (counter-clockwise)
  int width = 0;        // values per node
  // values[((g * ny + y) * nx + x) * width + v] (the file's integers times its `unit`).
  std::vector<double> values;

  std::size_t node_count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
           static_cast<std::size_t>(gamma_nodes);
  }
  // The target a node stands for.
  double node_dx(int x) const { return dx0_bh + step_bh * x; }
  double node_dy(int y) const { return dy0_bh + step_bh * y; }
  double node_gamma_deg(int g) const { return 360.0 * g / gamma_nodes; }
};

// The interpolated values at (dx_bh, dy_bh, gamma_deg) into out[0 .. width) (out.size() >=
// width); a non-finite target reads the first node.
void grid_values(const TargetGrid& grid, double dx_bh, double dy_bh, double gamma_deg,
                 std::span<double> out);

}  // namespace holostep::runtime
