#include "analysis/figures/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holostep::figures {

PlotArea::PlotArea(double left_px, double top_px, double width_px, double height_px, Rect data)
    : left_(left_px), top_(top_px), width_(width_px), height_(height_px), data_(data) {}

namespace {

double nice_step(double span, int target_count) {
  const double raw = span / std::max(1, target_count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * power;
}

}  // namespace

std::vector<double> nice_ticks(Range range, int target_count) {
  std::vector<double> ticks;
  const double span = range.hi - range.lo;
  if (!(span > 0.0) || !std::isfinite(span)) return ticks;
  const double step = nice_step(span, target_count);
  const double eps = 1e-9 * step;
  for (double k = std::ceil((range.lo - eps) / step); k * step <= range.hi + eps; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  }
  return svg_number(value, std::min(decimals, 6));
}

void draw_axes(SvgWriter& svg, const PlotArea& area, const AxesStyle& style) {
  svg.open("g", {{"class", "axes"}});
  const Rect& d = area.data();
  const std::vector<double> xt =
      style.x_numeric ? nice_ticks({d.x_lo, d.x_hi}, style.x_ticks) : std::vector<double>{};
  const std::vector<double> yt = nice_ticks({d.y_lo, d.y_hi}, style.y_ticks);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  if (style.grid) {
    for (double x : xt) {
      svg.leaf("line", {{"x1", svg_number(area.px(x))},
                        {"y1", svg_number(area.top())},
                        {"x2", svg_number(area.px(x))},
                        {"y2", svg_number(area.bottom())},
                        {"stroke", "#e4e4e4"},
                        {"stroke-width", "0.6"}});
    }
    for (double y : yt) {
      svg.leaf("line", {{"x1", svg_number(area.left())},
                        {"y1", svg_number(area.py(y))},
                        {"x2", svg_number(area.right())},
                        {"y2", svg_number(area.py(y))},
                        {"stroke", "#e4e4e4"},
                        {"stroke-width", "0.6"}});
    }
  }
  svg.leaf("rect", {{"x", svg_number(area.left())},
                    {"y", svg_number(area.top())},
                    {"width", svg_number(area.width())},
                    {"height", svg_number(area.height())},
                    {"fill", "none"},
                    {"stroke", "#333333"},
                    {"stroke-width", "0.8"}});
  for (double x : xt) {
    const double px = area.px(x);
    svg.leaf("line", {{"x1", svg_number(px)},
                      {"y1", svg_number(area.bottom())},
                      {"x2", svg_number(px)},
                      {"y2", svg_number(area.bottom() + 4)},
                      {"stroke", "#333333"},
                      {"stroke-width", "0.8"}});
    if (style.x_tick_labels) {
      svg.text(px, area.bottom() + 14, tick_label(x, xs), "middle", 9,
               {{"class", "tick-label"}, {"fill", "#333333"}});
    }
  }
  for (double y : yt) {
    const double py = area.py(y);
    svg.leaf("line", {{"x1", svg_number(area.left() - 4)},
                      {"y1", svg_number(py)},
                      {"x2", svg_number(area.left())},
                      {"y2", svg_number(py)},
                      {"stroke", "#333333"},
                      {"stroke-width", "0.8"}});
    if (style.y_tick_labels) {
      svg.text(area.left() - 6, py + 3, tick_label(y, ys), "end", 9,
               {{"class", "tick-label"}, {"fill", "#333333"}});
    }
  }
  if (!style.x_label.empty()) {
    svg.text(area.left() + 0.5 * area.width(), area.bottom() + 28, style.x_label, "middle", 10,
             {{"class", "axis-label"}});
  }
  if (!style.y_label.empty()) {
    const double x = area.left() - 34;
    const double y = area.top() + 0.5 * area.height();
    svg.text(x, y, style.y_label, "middle", 10,
             {{"class", "axis-label"},
              {"transform", "rotate(-90 " + svg_number(x) + " " + svg_number(y) + ")"}});
  }
  svg.close();
}

void define_clip(SvgWriter& svg, const PlotArea& area, const std::string& id) {
  svg.open("clipPath", {{"id", id}});
  svg.leaf("rect", {{"x", svg_number(area.left())},
                    {"y", svg_number(area.top())},
                    {"width", svg_number(area.width())},
                    {"height", svg_number(area.height())}});
  svg.close();
}

SvgAttributes area_tags(const PlotArea& area) {
  const Rect& d = area.data();
  return {{"data-extent", svg_number(d.x_lo, 6) + " " + svg_number(d.y_lo, 9) + " " +
                              svg_number(d.x_hi, 6) + " " + svg_number(d.y_hi, 9)},
          {"data-box", svg_number(area.left()) + " " + svg_number(area.top()) + " " +
                           svg_number(area.width()) + " " + svg_number(area.height())}};
}

std::string svg_points(const PlotArea& area, const std::vector<Point2>& points) {
  std::string s;
  s.reserve(points.size() * 14);
  for (const Point2& p : points) {
    if (!s.empty()) s += ' ';
    s += svg_number(area.px(p.x));
    s += ',';
    s += svg_number(area.py(p.y));
  }
  return s;
}

}  // namespace holostep::figures
