// Voronoi cells clipped to the plot: they tile the rectangle (areas sum to its area), each holds
// its own site, and every point of the rectangle lies in the cell of its nearest site (checked by
// brute force, independently of Boost), with duplicate, collinear and far-away sites.
#include "analysis/figures/voronoi_cells.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace holostep::figures {
namespace {

constexpr Rect kPlot{-0.6, -0.5, 0.6, 0.7};

double total_area(const VoronoiResult& r) {
  double a = 0.0;
  for (const VoronoiCell& c : r.cells) a += signed_area(c.polygon);
  return a;
}

// The cell (index) of the nearest site to p, by brute force.
std::size_t nearest(const VoronoiResult& r, Point2 p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const double d = std::hypot(p.x - r.cells[i].site.x, p.y - r.cells[i].site.y);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void expect_tiling(const VoronoiResult& r, const Rect& rect, std::size_t probes,
                   std::uint32_t seed) {
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(total_area(r), rect.width() * rect.height(), 1e-9);
  for (const VoronoiCell& c : r.cells) {
    if (rect.contains(c.site)) {
      EXPECT_TRUE(convex_contains(c.polygon, c.site, 1e-12))
          << "cell of (" << c.site.x << ", " << c.site.y << ") misses its site";
    }
    if (!c.polygon.empty()) {
      EXPECT_GT(signed_area(c.polygon), 0.0) << "not counter-clockwise";
    }
    for (const Point2& v : c.polygon) EXPECT_TRUE(rect.contains({v.x, v.y})) << "vertex outside";
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(rect.x_lo, rect.x_hi);
  std::uniform_real_distribution<double> uy(rect.y_lo, rect.y_hi);
  for (std::size_t k = 0; k < probes; ++k) {
    const Point2 p{ux(rng), uy(rng)};
    const std::size_t want = nearest(r, p);
    EXPECT_TRUE(convex_contains(r.cells[want].polygon, p, 1e-9))
        << "(" << p.x << ", " << p.y << ") is nearest to site " << want << " but not in its cell";
  }
}

TEST(VoronoiCells, RandomSitesTileTheRectangle) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(kPlot.x_lo, kPlot.x_hi);
    std::uniform_real_distribution<double> uy(kPlot.y_lo, kPlot.y_hi);
    std::vector<Point2> sites;
    for (int i = 0; i < 60; ++i) sites.push_back({ux(rng), uy(rng)});
    const VoronoiResult r = voronoi_cells(sites, kPlot);
    ASSERT_EQ(r.cells.size(), sites.size());
    EXPECT_GT(r.vertex_count, 0u);
    expect_tiling(r, kPlot, 2000, seed + 100);
    for (std::size_t i = 0; i < sites.size(); ++i) {
      ASSERT_EQ(r.cells[i].members.size(), 1u);
      EXPECT_EQ(r.cells[i].members[0], i);
    }
  }
}

TEST(VoronoiCells, TheSeedDesignGridWithCocircularSites) {
  // Rings of 8 targets and the centre: many cocircular sites (degenerate Voronoi vertices).
  std::vector<Point2> sites = {{0.0, 0.0}};
  for (double r : {0.075, 0.167, 0.269, 0.387}) {
    for (int k = 0; k < 8; ++k) {
      const double b = k * 3.14159265358979323846 / 4.0;
      sites.push_back({-r * std::sin(b), r * std::cos(b)});
    }
  }
  const Rect rect{-0.45, -0.45, 0.45, 0.45};
  const VoronoiResult r = voronoi_cells(sites, rect);
  ASSERT_EQ(r.cells.size(), sites.size());
  expect_tiling(r, rect, 3000, 7);
  // By symmetry the centre's cell is a regular octagon with apothem 0.075 / 2.
  const double apothem = 0.0375;
  EXPECT_NEAR(signed_area(r.cells[0].polygon),
              8.0 * apothem * apothem * std::tan(3.14159265358979323846 / 8.0), 1e-9);
}

TEST(VoronoiCells, DuplicateSitesShareOneCell) {
  const std::vector<Point2> sites = {{0.1, 0.1},
                                     {-0.2, 0.3},
                                     {0.1, 0.1},
                                     {0.3, -0.2},
                                     {-0.2, 0.3 + 1e-12}};  // below the lattice step: the same
  const VoronoiResult r = voronoi_cells(sites, kPlot);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.cells.size(), 3u);
  EXPECT_EQ(r.cells[0].members, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(r.cells[1].members, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(r.cells[2].members, (std::vector<std::size_t>{3}));
  expect_tiling(r, kPlot, 1000, 9);
}

TEST(VoronoiCells, CollinearSitesGiveStrips) {
  // No Voronoi vertex at all: every edge is infinite at both ends.
  const std::vector<Point2> sites = {{-0.4, 0.0}, {0.0, 0.0}, {0.2, 0.0}};
  const VoronoiResult r = voronoi_cells(sites, kPlot);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.vertex_count, 0u);
  // Sites snap to a lattice of 1.2e-8 steps here, so a boundary may move by that much.
  const double h = kPlot.height();
  const double snap = 1.2e-8 * h;
  EXPECT_NEAR(signed_area(r.cells[0].polygon), (-0.2 - kPlot.x_lo) * h, snap);
  EXPECT_NEAR(signed_area(r.cells[1].polygon), (0.1 - -0.2) * h, snap);
  EXPECT_NEAR(signed_area(r.cells[2].polygon), (kPlot.x_hi - 0.1) * h, snap);
  expect_tiling(r, kPlot, 500, 11);
}

TEST(VoronoiCells, OneSiteOwnsTheWholeRectangleAndTwoSplitIt) {
  const std::vector<Point2> one = {{0.2, 0.1}};
  const VoronoiResult r1 = voronoi_cells(one, kPlot);
  ASSERT_TRUE(r1.ok);
  EXPECT_NEAR(signed_area(r1.cells[0].polygon), kPlot.width() * kPlot.height(), 1e-12);
  const std::vector<Point2> two = {{0.0, -0.1}, {0.0, 0.3}};
  const VoronoiResult r2 = voronoi_cells(two, kPlot);
  ASSERT_TRUE(r2.ok);
  EXPECT_NEAR(signed_area(r2.cells[0].polygon), kPlot.width() * (0.1 - kPlot.y_lo), 1e-12);
  EXPECT_NEAR(signed_area(r2.cells[1].polygon), kPlot.width() * (kPlot.y_hi - 0.1), 1e-12);
}

TEST(VoronoiCells, SitesOutsideThePlotStillTileIt) {
  const std::vector<Point2> sites = {{0.0, 0.0}, {2.0, 0.0}, {-3.0, 5.0}, {0.5, 0.65}};
  const VoronoiResult r = voronoi_cells(sites, kPlot);
  ASSERT_TRUE(r.ok) << r.error;
  expect_tiling(r, kPlot, 1000, 13);
  EXPECT_TRUE(r.cells[2].polygon.empty());  // (-3, 5) is nearest to no point of the plot
}

TEST(VoronoiCells, BadInputIsAnError) {
  const std::vector<Point2> nan_site = {{0.0, 0.0}, {std::nan(""), 0.1}};
  const VoronoiResult a = voronoi_cells(nan_site, kPlot);
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.error.find("site 1"), std::string::npos) << a.error;
  const VoronoiResult b = voronoi_cells(nan_site, Rect{0, 0, 0, 1});
  EXPECT_FALSE(b.ok);
  const std::vector<Point2> far = {{0.0, 0.0}, {1e12, 0.0}};
  EXPECT_FALSE(voronoi_cells(far, kPlot).ok);
  EXPECT_TRUE(voronoi_cells(std::vector<Point2>{}, kPlot).ok);
}

}  // namespace
}  // namespace holostep::figures
