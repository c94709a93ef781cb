// Plane geometry shared by the figure maths: points, axis-aligned rectangles, polygon area and
// the clipping of a convex polygon by a half-plane.
#pragma once

#include <vector>

namespace holostep::figures {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct Rect {
  double x_lo = 0.0;
  double y_lo = 0.0;
  double x_hi = 0.0;
  double y_hi = 0.0;
  double width() const { return x_hi - x_lo; }
  double height() const { return y_hi - y_lo; }
  bool contains(Point2 p) const { return p.x >= x_lo && p.x <= x_hi && p.y >= y_lo && p.y <= y_hi; }
};

// Signed area (shoelace): positive for counter-clockwise vertices.
double signed_area(const std::vector<Point2>& polygon);

// The part of `polygon` (convex) where a·x + b·y <= c (Sutherland-Hodgman against one line).
std::vector<Point2> clip_half_plane(const std::vector<Point2>& polygon, double a, double b,
                                    double c);

// Whether `p` lies inside or on the convex counter-clockwise polygon, within `tolerance`
// (distance to each edge line).
bool convex_contains(const std::vector<Point2>& polygon, Point2 p, double tolerance);

}  // namespace holostep::figures
