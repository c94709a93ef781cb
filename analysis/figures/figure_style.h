// The look every figure shares: colours (Okabe-Ito for categories, a viridis ramp for step
// counts, fixed so the same count has the same colour in every panel and every run), the page of
// eight re-orientation panels, the start marker and legend swatches.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/figures/figure_data.h"
#include "analysis/figures/plot_axes.h"
#include "analysis/figures/svg_writer.h"
#include "analysis/stance/take.h"

namespace holostep::figures {

inline constexpr std::string_view kLeftColour = "#0072B2";   // blue
inline constexpr std::string_view kRightColour = "#D55E00";  // vermillion
std::string_view foot_colour(stance::Foot foot);
std::string_view strategy_colour(stance::Strategy s);
std::string strategy_label(stance::Strategy s);  // "line of sight", "shortest path", "other"

// Counts 0..9 have their own colour, 10 and more share the darkest.
inline constexpr int kMaxColouredCount = 10;
std::string_view step_count_colour(int count);
// Black on the light end of the ramp, white on the dark end.
std::string_view step_count_text_colour(int count);

// Eight map panels (one per re-orientation bin, kBinsInPanelOrder) in two rows of four, all over
// the same square data rectangle, under a title block; `legend_top` is where the legend goes.
struct MapPage {
  double width = 0.0;
  double height = 0.0;
  std::vector<PlotArea> panels;  // indexed by bin
  double legend_top = 0.0;
};
MapPage map_page(const Rect& data);
// The square data rectangle of the maps: symmetric about the start, covering every episode's
// target with a margin, at least +-0.2 bh.
Rect map_extent(const FigureData& data);

// Title (bold) and lines of notes at the top of a page.
void draw_title_block(SvgWriter& svg, double x, const std::string& title,
                      const std::vector<std::string>& notes);
// Axes of a map panel (dx, dy in body heights) with its bin as title and `subtitle` under it.
void draw_map_axes(SvgWriter& svg, const PlotArea& area, int bin, const std::string& subtitle);
// The start: the body at the origin, facing +y (a triangle pointing forward).
void draw_start_marker(SvgWriter& svg, const PlotArea& area);
// A legend entry: a swatch (rect) in `fill`, then `label`; returns the x after it.
double draw_swatch(SvgWriter& svg, double x, double y, std::string_view fill,
                   const std::string& label, const SvgAttributes& extra = {});

}  // namespace holostep::figures
