// Marching squares: the level set of a known field lies where it should (a circle's radius, a
// straight line), closes when it should, and saddles and holes are handled.
#include "analysis/figures/contour_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace holostep::figures {
namespace {

ScalarGrid sample(double lo, double hi, std::size_t n,
                  const std::function<double(double, double)>& f) {
  ScalarGrid g;
  g.x0 = lo;
  g.y0 = lo;
  g.dx = (hi - lo) / static_cast<double>(n - 1);
  g.dy = g.dx;
  g.nx = n;
  g.ny = n;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      g.values.push_back(f(lo + static_cast<double>(i) * g.dx, lo + static_cast<double>(j) * g.dy));
    }
  }
  return g;
}

TEST(ContourLines, ACircleIsOneClosedLineAtItsRadius) {
  const ScalarGrid g = sample(-1.0, 1.0, 101, [](double x, double y) { return std::hypot(x, y); });
  for (double r : {0.3, 0.55, 0.8}) {
    const auto lines = contour_lines(g, r);
    ASSERT_EQ(lines.size(), 1u) << "r " << r;
    const ContourLine& c = lines[0];
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.points.front().x, c.points.back().x);
    EXPECT_EQ(c.points.front().y, c.points.back().y);
    // Linear interpolation of |p| along a grid edge of h = 0.02 errs by at most h^2 / (8 r).
    for (const Point2& p : c.points)
      EXPECT_NEAR(std::hypot(p.x, p.y), r, 0.02 * 0.02 / (8 * r) + 1e-12);
    std::vector<Point2> ring(c.points.begin(), c.points.end() - 1);
    // An inscribed polygon of ~0.02-long chords: a little less than the disc, never more.
    const double disc = 3.14159265358979323846 * r * r;
    EXPECT_LT(std::abs(signed_area(ring)), disc);
    EXPECT_GT(std::abs(signed_area(ring)), 0.996 * disc);
    EXPECT_GT(ring.size(), 40u);
  }
}

TEST(ContourLines, ALinearFieldGivesOneOpenStraightLineAcrossTheGrid) {
  const ScalarGrid g = sample(0.0, 1.0, 11, [](double x, double) { return x; });
  const auto lines = contour_lines(g, 0.33);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  ASSERT_EQ(lines[0].points.size(), 11u);  // one crossing per row of the grid
  for (const Point2& p : lines[0].points) EXPECT_NEAR(p.x, 0.33, 1e-12);
  const double y0 = lines[0].points.front().y;
  const double y1 = lines[0].points.back().y;
  EXPECT_NEAR(std::min(y0, y1), 0.0, 1e-12);
  EXPECT_NEAR(std::max(y0, y1), 1.0, 1e-12);
}

TEST(ContourLines, TwoBumpsGiveTwoLoopsAndLevelsOutsideTheRangeNone) {
  const auto f = [](double x, double y) {
    return std::exp(-((x + 0.5) * (x + 0.5) + y * y) / 0.05) +
           std::exp(-((x - 0.5) * (x - 0.5) + y * y) / 0.05);
  };
  const ScalarGrid g = sample(-1.0, 1.0, 81, f);
  const auto lines = contour_lines(g, 0.5);
  ASSERT_EQ(lines.size(), 2u);
  for (const ContourLine& c : lines) {
    EXPECT_TRUE(c.closed);
    for (const Point2& p : c.points) EXPECT_NEAR(f(p.x, p.y), 0.5, 0.02);
  }
  EXPECT_TRUE(contour_lines(g, 5.0).empty());
  EXPECT_TRUE(contour_lines(g, -1.0).empty());
}

TEST(ContourLines, SaddleCellsFollowTheCentreValue) {
  // f = x * y on a 2 x 2 grid: corners (-1,-1) and (1,1) above 0.5 ... the centre (0) is below.
  ScalarGrid g;
  g.x0 = -1;
  g.y0 = -1;
  g.dx = 2;
  g.dy = 2;
  g.nx = 2;
  g.ny = 2;
  g.values = {1.0, -1.0, -1.0, 1.0};         // (0,0) (1,0) / (0,1) (1,1)
  const auto below = contour_lines(g, 0.5);  // centre 0 < 0.5: the two high corners are cut off
  ASSERT_EQ(below.size(), 2u);
  for (const ContourLine& c : below) {
    ASSERT_EQ(c.points.size(), 2u);
    // Each segment separates one high corner: both ends near the same corner.
    const double mx = 0.5 * (c.points[0].x + c.points[1].x);
    const double my = 0.5 * (c.points[0].y + c.points[1].y);
    EXPECT_GT(mx * my, 0.0);
  }
  const auto above = contour_lines(g, -0.5);  // centre 0 > -0.5: the low corners are cut off
  ASSERT_EQ(above.size(), 2u);
  for (const ContourLine& c : above) {
    const double mx = 0.5 * (c.points[0].x + c.points[1].x);
    const double my = 0.5 * (c.points[0].y + c.points[1].y);
    EXPECT_LT(mx * my, 0.0);
  }
}

TEST(ContourLines, MissingValuesOpenTheLineAndTinyGridsGiveNothing) {
  ScalarGrid g = sample(-1.0, 1.0, 41, [](double x, double y) { return std::hypot(x, y); });
  g.values[20 * 41 + 32] = std::nan("");  // a hole on the circle of radius 0.6
  const auto lines = contour_lines(g, 0.6);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  ScalarGrid tiny;
  tiny.nx = 1;
  tiny.ny = 5;
  tiny.values.assign(5, 1.0);
  EXPECT_TRUE(contour_lines(tiny, 0.5).empty());
}

}  // namespace
}  // namespace holostep::figures
