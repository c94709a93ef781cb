#include "analysis/figures/contour_lines.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace holostep::figures {
namespace {

// A crossing is named by the grid edge it lies on: the edge from corner (i, j) to its right
// neighbour (horizontal) or to the one above (vertical). Two cells sharing an edge name its
// crossing the same, which is how segments join.
std::uint64_t edge_key(std::size_t i, std::size_t j, bool vertical) {
  return (static_cast<std::uint64_t>(j) << 33) | (static_cast<std::uint64_t>(i) << 1) |
         (vertical ? 1U : 0U);
}

struct Segment {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
};

}  // namespace

std::vector<ContourLine> contour_lines(const ScalarGrid& grid, double level) {
  std::vector<ContourLine> lines;
  if (grid.nx < 2 || grid.ny < 2 || grid.values.size() != grid.nx * grid.ny) return lines;

  std::unordered_map<std::uint64_t, Point2> where;  // crossing point of each edge key
  std::vector<Segment> segments;
  const auto crossing = [&](std::size_t i, std::size_t j, bool vertical) {
    const std::uint64_t key = edge_key(i, j, vertical);
    if (where.find(key) == where.end()) {
      const std::size_t i2 = vertical ? i : i + 1;
      const std::size_t j2 = vertical ? j + 1 : j;
      const double f1 = grid.at(i, j);
      const double f2 = grid.at(i2, j2);
      const double t = (level - f1) / (f2 - f1);  // f1 and f2 lie on either side: f1 != f2
      const double x = grid.x0 + (static_cast<double>(i) + (vertical ? 0.0 : t)) * grid.dx;
      const double y = grid.y0 + (static_cast<double>(j) + (vertical ? t : 0.0)) * grid.dy;
      where.emplace(key, Point2{x, y});
    }
    return key;
  };

  for (std::size_t j = 0; j + 1 < grid.ny; ++j) {
    for (std::size_t i = 0; i + 1 < grid.nx; ++i) {
      const double f00 = grid.at(i, j);
      const double f10 = grid.at(i + 1, j);
      const double f11 = grid.at(i + 1, j + 1);
      const double f01 = grid.at(i, j + 1);
      if (std::isnan(f00) || std::isnan(f10) || std::isnan(f11) || std::isnan(f01)) continue;
      const int code = (f00 > level ? 1 : 0) | (f10 > level ? 2 : 0) | (f11 > level ? 4 : 0) |
                       (f01 > level ? 8 : 0);
      if (code == 0 || code == 15) continue;
      // The cell's edges: bottom (00-10), right (10-11), top (01-11), left (00-01).
      const auto bottom = [&] { return crossing(i, j, false); };
      const auto right = [&] { return crossing(i + 1, j, true); };
      const auto top = [&] { return crossing(i, j + 1, false); };
      const auto left = [&] { return crossing(i, j, true); };
      const auto add = [&](std::uint64_t a, std::uint64_t b) { segments.push_back({a, b}); };
      const bool centre_above = 0.25 * (f00 + f10 + f11 + f01) > level;
      switch (code) {
        case 1:
        case 14:
          add(left(), bottom());
          break;
        case 2:
        case 13:
          add(bottom(), right());
          break;
        case 3:
        case 12:
          add(left(), right());
          break;
        case 4:
        case 11:
          add(right(), top());
          break;
        case 6:
        case 9:
          add(bottom(), top());
          break;
        case 7:
        case 8:
          add(left(), top());
          break;
        case 5:  // 00 and 11 above: joined through the centre when it is above too
          if (centre_above) {
            add(left(), top());
            add(bottom(), right());
          } else {
            add(left(), bottom());
            add(right(), top());
          }
          break;
        case 10:  // 10 and 01 above
          if (centre_above) {
            add(left(), bottom());
            add(right(), top());
          } else {
            add(left(), top());
            add(bottom(), right());
          }
          break;
        default:
          break;
      }
    }
  }

  // Each crossing joins at most two segments (one per cell beside its edge).
  std::unordered_map<std::uint64_t, std::array<std::size_t, 2>> touching;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (std::uint64_t k : {segments[s].a, segments[s].b}) {
      auto [it, inserted] = touching.emplace(k, std::array<std::size_t, 2>{s, kNone});
      if (!inserted) it->second[1] = s;
    }
  }
  std::vector<bool> used(segments.size(), false);
  // Walks from crossing `start` through unused segments; returns the keys visited.
  const auto walk = [&](std::uint64_t start, std::size_t first_segment) {
    std::vector<std::uint64_t> keys = {start};
    std::size_t s = first_segment;
    std::uint64_t at = start;
    while (s != kNone && !used[s]) {
      used[s] = true;
      at = segments[s].a == at ? segments[s].b : segments[s].a;
      keys.push_back(at);
      const auto& t = touching[at];
      s = t[0] == s ? t[1] : t[0];
    }
    return keys;
  };
  const auto to_line = [&](const std::vector<std::uint64_t>& keys) {
    ContourLine line;
    line.points.reserve(keys.size());
    for (std::uint64_t k : keys) line.points.push_back(where[k]);
    line.closed = keys.size() > 2 && keys.front() == keys.back();
    return line;
  };
  // Open lines first: they start at a crossing that only one segment touches.
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (used[s]) continue;
    for (std::uint64_t k : {segments[s].a, segments[s].b}) {
      if (!used[s] && touching[k][1] == kNone) lines.push_back(to_line(walk(k, s)));
    }
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (!used[s]) lines.push_back(to_line(walk(segments[s].a, s)));
  }
  return lines;
}

}  // namespace holostep::figures
