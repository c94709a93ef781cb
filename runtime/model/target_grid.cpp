#include "runtime/model/target_grid.h"

#include <algorithm>
#include <cmath>

namespace holostep::runtime {
namespace {

// Lower node index and weight of the upper node along a clamped axis of n nodes.
void axis_cell(double v, double v0, double step, int n, int& i, double& w) {
  if (n <= 1 || !std::isfinite(v)) {
    i = 0;
    w = 0.0;
    return;
  }
  const double u = std::clamp((v - v0) / step, 0.0, static_cast<double>(n - 1));
  i = std::min(static_cast<int>(std::floor(u)), n - 2);
  w = u - i;
}

}  // namespace

void grid_values(const TargetGrid& grid, double dx_bh, double dy_bh, double gamma_deg,
                 std::span<double> out) {
  const int width = grid.width;
  for (int v = 0; v < width; ++v) out[v] = 0.0;
  int ix = 0;
  int iy = 0;
  double wx = 0.0;
  double wy = 0.0;
  axis_cell(dx_bh, grid.dx0_bh, grid.step_bh, grid.nx, ix, wx);
  axis_cell(dy_bh, grid.dy0_bh, grid.step_bh, grid.ny, iy, wy);
  // Gamma is periodic: the cell between node g and g + 1 (mod gamma_nodes).
  int g0 = 0;
  double wg = 0.0;
  if (grid.gamma_nodes > 1 && std::isfinite(gamma_deg)) {
    const double per = 360.0 / grid.gamma_nodes;
    double u = std::fmod(gamma_deg, 360.0);
    if (u < 0.0) u += 360.0;
    u /= per;
    g0 = std::min(static_cast<int>(std::floor(u)), grid.gamma_nodes - 1);
    wg = std::clamp(u - g0, 0.0, 1.0);
  }
  const int g1 = grid.gamma_nodes > 1 ? (g0 + 1) % grid.gamma_nodes : g0;
  const int x1 = grid.nx > 1 ? ix + 1 : ix;
  const int y1 = grid.ny > 1 ? iy + 1 : iy;
  const int gs[2] = {g0, g1};
  const double gw[2] = {1.0 - wg, wg};
  const int ys[2] = {iy, y1};
  const double yw[2] = {1.0 - wy, wy};
  const int xs[2] = {ix, x1};
  const double xw[2] = {1.0 - wx, wx};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      for (int c = 0; c < 2; ++c) {
        const double w = gw[a] * yw[b] * xw[c];
        if (w == 0.0) continue;
        const std::size_t node =
            (static_cast<std::size_t>(gs[a]) * grid.ny + ys[b]) * grid.nx + xs[c];
        const double* p = grid.values.data() + node * width;
        for (int v = 0; v < width; ++v) out[v] += w * p[v];
      }
    }
  }
}

}  // namespace holostep::runtime
