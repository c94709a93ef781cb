// The starting foot per target with the plain per-bin QDA's probability contours (Boulic et al.
// CASA 2016, Fig. 7): each episode's target marked by the foot it started with, and the level
// sets P(left) = 0.2, 0.4, 0.5, 0.6, 0.8 of the model's quadratic discriminant analysis of that
// re-orientation bin, traced by marching squares on the QDA logit (ln(p / (1 - p)): -1.386,
// -0.405, 0, 0.405, 1.386).
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/figures/contour_lines.h"
#include "analysis/figures/figure_style.h"
#include "analysis/figures/figures.h"
#include "runtime/model/gamma_bins.h"

namespace holostep::figures {
namespace {

// Contour colours: the right foot's colour below 0.5, the left's above, black at 0.5; solid
// 0.5, dashed 0.4 / 0.6, dotted 0.2 / 0.8.
std::string_view level_colour(double p) {
  return p < 0.5 ? kRightColour : p > 0.5 ? kLeftColour : std::string_view("#000000");
}
std::string level_dash(double p) {
  const double d = std::abs(p - 0.5);
  return d < 1e-9 ? "none" : d < 0.2 ? "5 3" : "1.5 2.5";
}

void draw_episode_marker(SvgWriter& svg, const PlotArea& area, const FigureEpisode& e) {
  const double x = area.px(e.dx_bh);
  const double y = area.py(e.dy_bh);
  const std::string fill(foot_colour(e.starting_foot));
  const SvgAttributes tags = {{"class", "episode"},
                              {"data-foot", stance::to_string(e.starting_foot)},
                              {"data-take", e.take},
                              {"data-dx", svg_number(e.dx_bh, 4)},
                              {"data-dy", svg_number(e.dy_bh, 4)},
                              {"fill", fill},
                              {"stroke", "#FFFFFF"},
                              {"stroke-width", "0.7"}};
  SvgAttributes a;
  if (e.starting_foot == stance::Foot::kLeft) {
    a = {{"cx", svg_number(x)}, {"cy", svg_number(y)}, {"r", "3.6"}};
    a.insert(a.end(), tags.begin(), tags.end());
    svg.leaf("circle", a);
  } else {
    a = {{"x", svg_number(x - 3.2)},
         {"y", svg_number(y - 3.2)},
         {"width", "6.4"},
         {"height", "6.4"}};
    a.insert(a.end(), tags.begin(), tags.end());
    svg.leaf("rect", a);
  }
}

}  // namespace

std::string starting_foot_qda_figure(const FigureData& data, const ModelInfo& model) {
  const Rect extent = map_extent(data);
  const MapPage page = map_page(extent);
  const std::string title = "Starting foot and QDA contours per re-orientation, " + data.label;
  SvgWriter svg(page.width, page.height, title,
                "Each episode's target marked by its starting foot; lines: P(left) = 0.2, 0.4, "
                "0.5, 0.6, 0.8 of the plain per-bin QDA of model " +
                    model.source + ". " + data.counts_line());
  draw_title_block(
      svg, 20, title,
      {data.counts_line(),
       "Markers: the target of each episode (dx, dy: goal pelvis in the start body frame), circle "
       "= left foot first, square = right foot first. Start at the origin facing +y.",
       "Lines: where the plain quadratic discriminant analysis of the bin gives P(left) = 0.2, "
       "0.4, 0.5 (solid), 0.6, 0.8, traced by marching squares on a " +
           std::to_string(kQdaGridPoints) + "\xC2\xB2 grid.",
       "Model: " + model.source + (model.provenance.empty() ? "" : " (" + model.provenance + ")")});

  for (int bin = 0; bin < runtime::kGammaBinCount; ++bin) {
    const PlotArea& area = page.panels[bin];
    int left = 0;
    int right = 0;
    for (const FigureEpisode& e : data.episodes) {
      if (e.bin != bin) continue;
      (e.starting_foot == stance::Foot::kLeft ? left : right)++;
    }
    const runtime::QdaBin* qda =
        model.starting_foot != nullptr ? &model.starting_foot->qda[bin] : nullptr;
    const bool fitted = qda != nullptr && qda->fitted;
    std::string subtitle = "n = " + std::to_string(left + right) + " (left " +
                           std::to_string(left) + ", right " + std::to_string(right) + "); ";
    if (fitted) {
      subtitle += "QDA of " + std::to_string(qda->count) + " episodes";
    } else {
      subtitle += "no QDA";
    }
    SvgAttributes panel_tags = {{"class", "panel"},
                                {"data-bin", std::to_string(bin)},
                                {"data-gamma", svg_number(runtime::kGammaBinCentreDeg[bin], 0)},
                                {"data-episodes", std::to_string(left + right)},
                                {"data-qda", fitted ? "fitted" : "not fitted"}};
    const SvgAttributes extent_tags = area_tags(area);
    panel_tags.insert(panel_tags.end(), extent_tags.begin(), extent_tags.end());
    svg.open("g", panel_tags);
    draw_map_axes(svg, area, bin, subtitle);
    const std::string clip_id = "clip-bin-" + std::to_string(bin);
    define_clip(svg, area, clip_id);
    if (fitted) {
      ScalarGrid grid;
      grid.nx = kQdaGridPoints;
      grid.ny = kQdaGridPoints;
      grid.x0 = extent.x_lo;
      grid.y0 = extent.y_lo;
      grid.dx = extent.width() / static_cast<double>(kQdaGridPoints - 1);
      grid.dy = extent.height() / static_cast<double>(kQdaGridPoints - 1);
      grid.values.resize(grid.nx * grid.ny);
      for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
          const double x = grid.x0 + static_cast<double>(i) * grid.dx;
          const double y = grid.y0 + static_cast<double>(j) * grid.dy;
          const double v = runtime::qda_logit_left(*qda, x, y);
          grid.values[j * grid.nx + i] = std::isfinite(v) ? v : std::nan("");
        }
      }
      svg.open("g", {{"class", "contours"}, {"clip-path", "url(#" + clip_id + ")"}});
      for (std::size_t level = 0; level < kQdaContourLevels.size(); ++level) {
        const double p = kQdaContourLevels[level];
        const double logit = std::log(p / (1.0 - p));
        const std::vector<ContourLine> lines = contour_lines(grid, logit);
        const ContourLine* longest = nullptr;
        for (const ContourLine& line : lines) {
          if (line.points.size() < 2) continue;
          if (longest == nullptr || line.points.size() > longest->points.size()) longest = &line;
          svg.leaf(line.closed ? "polygon" : "polyline",
                   {{"class", "qda-contour"},
                    {"data-p", svg_number(p, 2)},
                    {"data-logit", svg_number(logit, 6)},
                    {"points", svg_points(area, line.points)},
                    {"fill", "none"},
                    {"stroke", std::string(level_colour(p))},
                    {"stroke-width", p == 0.5 ? "1.6" : "1.1"},
                    {"stroke-dasharray", level_dash(p)}});
        }
        if (longest != nullptr) {
          // The label sits on the longest line, each level at another fraction of its length
          // so that labels of nearby lines do not overlap (0.5 away from the start marker).
          constexpr std::array<double, 5> kLabelAt = {0.1, 0.28, 0.82, 0.64, 0.46};
          const double fraction = kLabelAt[level];
          const Point2 at = longest->points[static_cast<std::size_t>(
              fraction * static_cast<double>(longest->points.size() - 1))];
          svg.text(area.px(at.x), area.py(at.y) + 3, svg_number(p, 1), "middle", 8.5,
                   {{"class", "contour-label"},
                    {"data-p", svg_number(p, 2)},
                    {"fill", std::string(level_colour(p))},
                    {"stroke", "#FFFFFF"},
                    {"stroke-width", "2.5"},
                    {"paint-order", "stroke"}});
        }
      }
      svg.close();
    } else {
      const std::string why = model.bin_notes[bin].empty() ? "" : ": " + model.bin_notes[bin];
      svg.text(area.left() + 6, area.top() + 14, "QDA not fitted in the model" + why, "start", 9,
               {{"class", "qda-missing"}, {"fill", "#8A0000"}});
    }
    svg.open("g", {{"class", "episodes"}});
    for (const FigureEpisode& e : data.episodes) {
      if (e.bin == bin) draw_episode_marker(svg, area, e);
    }
    svg.close();
    draw_start_marker(svg, area);
    svg.close();
  }

  svg.open("g", {{"class", "legend"}});
  const double y = page.legend_top;
  svg.leaf(
      "circle",
      {{"cx", "68"}, {"cy", svg_number(y - 3)}, {"r", "3.6"}, {"fill", std::string(kLeftColour)}});
  svg.text(76, y + 1, "left foot first", "start", 10);
  svg.leaf("rect", {{"x", "164.8"},
                    {"y", svg_number(y - 6.2)},
                    {"width", "6.4"},
                    {"height", "6.4"},
                    {"fill", std::string(kRightColour)}});
  svg.text(176, y + 1, "right foot first", "start", 10);
  double x = 290;
  for (double p : kQdaContourLevels) {
    svg.leaf("line", {{"x1", svg_number(x)},
                      {"y1", svg_number(y - 3)},
                      {"x2", svg_number(x + 26)},
                      {"y2", svg_number(y - 3)},
                      {"stroke", std::string(level_colour(p))},
                      {"stroke-width", p == 0.5 ? "1.6" : "1.1"},
                      {"stroke-dasharray", level_dash(p)}});
    char label[48];
    std::snprintf(label, sizeof label, "P(left) = %.1f", p);
    svg.text(x + 30, y + 1, label, "start", 10);
    x += 120;
  }
  svg.close();
  return svg.finish();
}

}  // namespace holostep::figures
