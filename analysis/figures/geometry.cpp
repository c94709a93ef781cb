#include "analysis/figures/geometry.h"

#include <cmath>
#include <cstddef>

namespace holostep::figures {

double signed_area(const std::vector<Point2>& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % n];
    twice += p.x * q.y - q.x * p.y;
  }
  return 0.5 * twice;
}

std::vector<Point2> clip_half_plane(const std::vector<Point2>& polygon, double a, double b,
                                    double c) {
  std::vector<Point2> out;
  const std::size_t n = polygon.size();
  if (n == 0) return out;
  out.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % n];
    const double fp = a * p.x + b * p.y - c;
    const double fq = a * q.x + b * q.y - c;
    if (fp <= 0.0) out.push_back(p);
    // The edge crosses the line strictly: add the crossing point.
    if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0)) {
      const double t = fp / (fp - fq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out.size() < 3 ? std::vector<Point2>{} : out;
}

bool convex_contains(const std::vector<Point2>& polygon, Point2 p, double tolerance) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    const double ex = b.x - a.x;
    const double ey = b.y - a.y;
    const double len = std::hypot(ex, ey);
    if (len == 0.0) continue;
    // Left of each edge for a counter-clockwise polygon: cross >= 0.
    const double cross = (ex * (p.y - a.y) - ey * (p.x - a.x)) / len;
    if (cross < -tolerance) return false;
  }
  return true;
}

}  // namespace holostep::figures
