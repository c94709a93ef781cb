#include "analysis/figures/figure_style.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "runtime/model/gamma_bins.h"

namespace holostep::figures {

std::string_view foot_colour(stance::Foot foot) {
  return foot == stance::Foot::kLeft ? kLeftColour : kRightColour;
}

std::string_view strategy_colour(stance::Strategy s) {
  switch (s) {
    case stance::Strategy::kLineOfSight:
      return "#009E73";  // bluish green
    case stance::Strategy::kShortestPath:
      return "#E69F00";  // orange
    case stance::Strategy::kOther:
      break;
  }
  return "#8C8C8C";
}

std::string strategy_label(stance::Strategy s) {
  switch (s) {
    case stance::Strategy::kLineOfSight:
      return "line of sight";
    case stance::Strategy::kShortestPath:
      return "shortest path";
    case stance::Strategy::kOther:
      break;
  }
  return "other";
}

namespace {
// viridis at even steps, light (few steps) to dark (many); count 0 (no foot moved) is pale grey.
constexpr std::array<std::string_view, kMaxColouredCount + 1> kCountColours = {
    "#F0F0F0", "#FDE725", "#B5DE2B", "#6ECE58", "#35B779", "#1F9E89",
    "#26828E", "#31688E", "#3E4989", "#482878", "#440154"};
}  // namespace

std::string_view step_count_colour(int count) {
  return kCountColours[std::clamp(count, 0, kMaxColouredCount)];
}

std::string_view step_count_text_colour(int count) { return count >= 6 ? "#FFFFFF" : "#000000"; }

namespace {
constexpr double kPanelPx = 240.0;
constexpr double kPanelGapX = 62.0;
constexpr double kPanelGapY = 66.0;
constexpr double kMarginLeftPx = 62.0;
constexpr double kTitleBlockPx = 106.0;
}  // namespace

MapPage map_page(const Rect& data) {
  MapPage page;
  page.width = kMarginLeftPx + 4 * kPanelPx + 3 * kPanelGapX + 30.0;
  page.panels.assign(runtime::kGammaBinCount, PlotArea(0, 0, 1, 1, data));
  for (int k = 0; k < runtime::kGammaBinCount; ++k) {
    const int bin = kBinsInPanelOrder[k];
    const int column = k % 4;
    const int row = k / 4;
    const double left = kMarginLeftPx + column * (kPanelPx + kPanelGapX);
    const double top = kTitleBlockPx + row * (kPanelPx + kPanelGapY) + 30.0;
    page.panels[bin] = PlotArea(left, top, kPanelPx, kPanelPx, data);
  }
  page.legend_top = kTitleBlockPx + 2 * (kPanelPx + kPanelGapY) + 30.0;
  page.height = page.legend_top + 56.0;
  return page;
}

Rect map_extent(const FigureData& data) {
  double r = 0.2;
  for (const FigureEpisode& e : data.episodes) {
    r = std::max({r, std::abs(e.dx_bh), std::abs(e.dy_bh)});
  }
  // A margin so the outermost targets' cells are visible, rounded up to 0.05 bh.
  r = std::ceil((r + 0.04) / 0.05 - 1e-9) * 0.05;
  return {-r, -r, r, r};
}

void draw_title_block(SvgWriter& svg, double x, const std::string& title,
                      const std::vector<std::string>& notes) {
  svg.text(x, 26, title, "start", 16, {{"class", "title"}, {"font-weight", "bold"}});
  double y = 46;
  for (const std::string& n : notes) {
    svg.text(x, y, n, "start", 11, {{"class", "note"}, {"fill", "#333333"}});
    y += 15;
  }
}

void draw_map_axes(SvgWriter& svg, const PlotArea& area, int bin, const std::string& subtitle) {
  AxesStyle style;
  style.x_label = "dx (body heights, + right)";
  style.y_label = "dy (body heights, + forward)";
  style.x_ticks = 4;
  style.y_ticks = 4;
  style.grid = false;
  draw_axes(svg, area, style);
  svg.text(area.left(), area.top() - 20, "\xCE\xB3 = " + gamma_bin_label(bin), "start", 12,
           {{"class", "panel-title"}, {"font-weight", "bold"}});  // γ
  svg.text(area.left(), area.top() - 6, subtitle, "start", 9.5,
           {{"class", "panel-subtitle"}, {"fill", "#333333"}});
}

void draw_start_marker(SvgWriter& svg, const PlotArea& area) {
  const double x = area.px(0.0);
  const double y = area.py(0.0);
  const std::string pts = svg_number(x) + "," + svg_number(y - 9) + " " + svg_number(x - 5) + "," +
                          svg_number(y + 5) + " " + svg_number(x + 5) + "," + svg_number(y + 5);
  svg.leaf("polygon", {{"class", "start"},
                       {"points", pts},
                       {"fill", "#000000"},
                       {"stroke", "#FFFFFF"},
                       {"stroke-width", "1"}});
}

double draw_swatch(SvgWriter& svg, double x, double y, std::string_view fill,
                   const std::string& label, const SvgAttributes& extra) {
  SvgAttributes a = {{"x", svg_number(x)},   {"y", svg_number(y - 9)},    {"width", "12"},
                     {"height", "12"},       {"fill", std::string(fill)}, {"stroke", "#555555"},
                     {"stroke-width", "0.6"}};
  a.insert(a.end(), extra.begin(), extra.end());
  svg.leaf("rect", a);
  svg.text(x + 16, y + 1, label, "start", 10, {{"class", "legend-label"}});
  // A rough width of the label at 10 px (the figures use plain sans-serif).
  return x + 16 + 6.0 * static_cast<double>(label.size()) + 14;
}

}  // namespace holostep::figures
