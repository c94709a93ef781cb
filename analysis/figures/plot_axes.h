// Axes of a figure panel: the mapping from data units to SVG pixels (y up in the data, down in
// SVG), "nice" tick values (1, 2, 5 times a power of ten), and the frame, ticks, grid and labels
// every panel draws the same way.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/figures/geometry.h"
#include "analysis/figures/svg_writer.h"

namespace holostep::figures {

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

class PlotArea {
 public:
  // The panel's data rectangle `data` drawn into the pixel box (left, top, width, height).
  PlotArea(double left_px, double top_px, double width_px, double height_px, Rect data);
  double px(double x) const { return left_ + (x - data_.x_lo) / data_.width() * width_; }
  double py(double y) const { return top_ + (data_.y_hi - y) / data_.height() * height_; }
  double left() const { return left_; }
  double top() const { return top_; }
  double width() const { return width_; }
  double height() const { return height_; }
  double right() const { return left_ + width_; }
  double bottom() const { return top_ + height_; }
  const Rect& data() const { return data_; }
  // Pixels per data unit along x (maps use equal scales on both axes).
  double scale_x() const { return width_ / data_.width(); }

 private:
  double left_;
  double top_;
  double width_;
  double height_;
  Rect data_;
};

// About `target_count` round values inside [lo, hi] (inclusive, to within rounding).
std::vector<double> nice_ticks(Range range, int target_count);
// A tick label: as few decimals as the tick step needs.
std::string tick_label(double value, double step);

struct AxesStyle {
  std::string x_label;
  std::string y_label;
  int x_ticks = 5;
  int y_ticks = 5;
  bool grid = true;
  bool x_tick_labels = true;
  bool x_numeric = true;  // false: a categorical x axis the figure labels itself (no x ticks)
  bool y_tick_labels = true;
};

// Frame, grid lines, ticks with labels and the axis labels of `area` (into a group of class
// "axes").
void draw_axes(SvgWriter& svg, const PlotArea& area, const AxesStyle& style);

// A <clipPath> with id `id` over the area's pixel box, for the panel's content.
void define_clip(SvgWriter& svg, const PlotArea& area, const std::string& id);

// data-extent ("x_lo y_lo x_hi y_hi", data units) and data-box ("left top width height", pixels)
// of an area, so a reader of the SVG (the figures test) can map pixels back to data.
SvgAttributes area_tags(const PlotArea& area);

// "x,y x,y ..." in pixels of data points (the `points` of a polyline or polygon).
std::string svg_points(const PlotArea& area, const std::vector<Point2>& points);

}  // namespace holostep::figures
