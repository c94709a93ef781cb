// One take (Boulic et al. CASA 2016, Figs. 4-5): the footprints in the order they were set down,
// with the pelvis start and goal, beside both feet's stance criterion over time, the threshold
// the automaton compares it with, and the stance intervals of each foot.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/figures/figure_style.h"
#include "analysis/figures/figures.h"

namespace holostep::figures {
namespace {

using stance::Foot;

// A left sole in its own frame (u to the foot's right, v forward), metres, centred on the
// stance position; the right sole is its mirror image. About a 27 cm foot.
constexpr std::array<Point2, 13> kLeftSole = {{{0.000, -0.120},
                                               {0.030, -0.110},
                                               {0.038, -0.060},
                                               {0.042, 0.020},
                                               {0.050, 0.080},
                                               {0.045, 0.120},
                                               {0.020, 0.145},
                                               {-0.015, 0.138},
                                               {-0.040, 0.100},
                                               {-0.048, 0.040},
                                               {-0.040, -0.040},
                                               {-0.035, -0.100},
                                               {-0.020, -0.118}}};

// A pose's point (u right, v forward of it) in the take frame, body heights.
Point2 at_pose(const stance::GroundPose& pose, double u_m, double v_m, double bh) {
  const double c = std::cos(pose.heading_rad);
  const double s = std::sin(pose.heading_rad);
  return {(pose.x_m + u_m * c - v_m * s) / bh, (pose.y_m + u_m * s + v_m * c) / bh};
}

std::vector<Point2> sole(const stance::Stance& s, double bh) {
  std::vector<Point2> pts;
  pts.reserve(kLeftSole.size());
  const double mirror = s.foot == Foot::kLeft ? 1.0 : -1.0;
  for (const Point2& p : kLeftSole) pts.push_back(at_pose(s.pose, mirror * p.x, p.y, bh));
  // Counter-clockwise in the plot whichever foot (the mirror flips the winding).
  if (signed_area(pts) < 0) std::reverse(pts.begin(), pts.end());
  return pts;
}

std::string fixed(double v, int decimals) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The square data rectangle of the plan: every stance and both pelvis poses, with a margin.
Rect plan_extent(const stance::Take& t, double bh) {
  double x_lo = std::min(t.initial_pelvis.x_m, t.final_pelvis.x_m) / bh;
  double x_hi = std::max(t.initial_pelvis.x_m, t.final_pelvis.x_m) / bh;
  double y_lo = std::min(t.initial_pelvis.y_m, t.final_pelvis.y_m) / bh;
  double y_hi = std::max(t.initial_pelvis.y_m, t.final_pelvis.y_m) / bh;
  for (const stance::Stance& s : t.stances) {
    for (const Point2& p : sole(s, bh)) {
      x_lo = std::min(x_lo, p.x);
      x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y);
      y_hi = std::max(y_hi, p.y);
    }
  }
  const double half = std::max({x_hi - x_lo, y_hi - y_lo, 0.3}) / 2.0 + 0.06;
  const double cx = 0.5 * (x_lo + x_hi);
  const double cy = 0.5 * (y_lo + y_hi);
  return {cx - half, cy - half, cx + half, cy + half};
}

void draw_pelvis(SvgWriter& svg, const PlotArea& a, const stance::GroundPose& p, double bh,
                 std::string_view colour, const char* role) {
  const Point2 c = at_pose(p, 0.0, 0.0, bh);
  const Point2 tip = at_pose(p, 0.0, 0.16, bh);
  svg.open("g", {{"class", "pelvis"}, {"data-role", role}});
  svg.leaf("line", {{"x1", svg_number(a.px(c.x))},
                    {"y1", svg_number(a.py(c.y))},
                    {"x2", svg_number(a.px(tip.x))},
                    {"y2", svg_number(a.py(tip.y))},
                    {"stroke", std::string(colour)},
                    {"stroke-width", "2"}});
  svg.leaf("circle", {{"cx", svg_number(a.px(c.x))},
                      {"cy", svg_number(a.py(c.y))},
                      {"r", "4.5"},
                      {"fill", "#FFFFFF"},
                      {"stroke", std::string(colour)},
                      {"stroke-width", "2"}});
  svg.text(a.px(c.x) + 7, a.py(c.y) + 12, std::string(role) + " pelvis", "start", 9,
           {{"fill", std::string(colour)}});
  svg.close();
}

// A criterion's polyline in the time panel; with more than kMaxPoints samples, each pixel
// column keeps its first, lowest, highest and last sample (the shape, including every
// threshold crossing's extremes, survives). NaN splits the line.
constexpr std::size_t kMaxPoints = 6000;
void draw_criterion(SvgWriter& svg, const PlotArea& a, const std::vector<double>& t,
                    const std::vector<double>& c, double offset_s, Foot foot) {
  std::vector<std::vector<Point2>> runs(1);
  const bool decimate = t.size() > kMaxPoints;
  const Rect& d = a.data();
  const auto clamp_y = [&](double v) { return std::clamp(v, d.y_lo, d.y_hi); };
  if (!decimate) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (std::isnan(c[i])) {
        if (!runs.back().empty()) runs.emplace_back();
        continue;
      }
      runs.back().push_back({t[i] + offset_s, clamp_y(c[i])});
    }
  } else {
    std::size_t i = 0;
    while (i < t.size()) {
      const double column = std::floor(a.px(t[i] + offset_s));
      std::size_t j = i;
      std::size_t lo = i;
      std::size_t hi = i;
      bool gap = false;
      while (j < t.size() && std::floor(a.px(t[j] + offset_s)) == column) {
        if (std::isnan(c[j]))
          gap = true;
        else {
          if (std::isnan(c[lo]) || c[j] < c[lo]) lo = j;
          if (std::isnan(c[hi]) || c[j] > c[hi]) hi = j;
        }
        ++j;
      }
      std::vector<std::size_t> keep = {i, std::min(lo, hi), std::max(lo, hi), j - 1};
      keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
      for (std::size_t k : keep) {
        if (!std::isnan(c[k])) runs.back().push_back({t[k] + offset_s, clamp_y(c[k])});
      }
      if (gap && !runs.back().empty()) runs.emplace_back();
      i = j;
    }
  }
  for (const std::vector<Point2>& run : runs) {
    if (run.size() < 2) continue;
    svg.leaf("polyline", {{"class", "criterion"},
                          {"data-foot", stance::to_string(foot)},
                          {"data-samples", std::to_string(run.size())},
                          {"data-decimated", decimate ? "yes" : "no"},
                          {"points", svg_points(a, run)},
                          {"fill", "none"},
                          {"stroke", std::string(foot_colour(foot))},
                          {"stroke-width", "1"}});
  }
}

}  // namespace

std::string take_figure(const TakeFigureInput& in) {
  const stance::Take& t = in.record->take;
  const double bh = t.body_height_m > 0.0 ? t.body_height_m : 1.0;
  const double rate = t.rate_hz > 0.0 ? t.rate_hz : 1.0;
  const double duration_s = t.frames > 1 ? static_cast<double>(t.frames - 1) / rate : 1.0;

  // Stances in the order they were set down (the take lists them by start time already).
  std::vector<const stance::Stance*> order;
  for (const stance::Stance& s : t.stances) order.push_back(&s);
  std::stable_sort(
      order.begin(), order.end(),
      [](const stance::Stance* a, const stance::Stance* b) { return a->start_s < b->start_s; });
  int n_left = 0;
  for (const stance::Stance* s : order) n_left += s->foot == Foot::kLeft ? 1 : 0;

  const double width = 1100;
  const double list_top = 512;
  const double height =
      std::max(580.0, list_top + 30.0 + 15.0 * static_cast<double>(order.size()) + 16.0);
  const std::string title = "Take " + t.name + ": footprints and stance criteria";
  const std::string facts =
      std::to_string(order.size()) + " stances (left " + std::to_string(n_left) + ", right " +
      std::to_string(order.size() - n_left) + "), step count " + std::to_string(t.step_count) +
      ", starting foot " + (t.starting_foot ? stance::to_string(*t.starting_foot) : "none") +
      ", target (" + fixed(t.dx_bh, 3) + ", " + fixed(t.dy_bh, 3) + ") bh, \xCE\xB3 " +
      fixed(t.gamma_deg, 1) + "\xC2\xB0, " + strategy_label(t.strategy);
  SvgWriter svg(width, height, title,
                "Footprints of take " + t.name + " (" + in.record->path +
                    ") and both feet's stance "
                    "criterion over time. " +
                    facts);
  draw_title_block(svg, 20, title,
                   {facts,
                    "Source " + t.source_path + ", " + fixed(rate, 0) + " Hz, " +
                        std::to_string(t.frames) + " frames, body height " + fixed(bh, 2) + " m" +
                        (t.body_height_source.empty() ? "" : " (" + t.body_height_source + ")") +
                        "; take file " + in.record->path,
                    "Plan: take frame (origin: pelvis at calibration, +y its front), body "
                    "heights; outlines: a 27 cm sole centred on each stance's mean position and "
                    "heading, numbered in order of landing."});

  // ---- plan ----
  const PlotArea plan(70, 118, 400, 400, plan_extent(t, bh));
  AxesStyle plan_style;
  plan_style.x_label = "x (body heights, + right of the start)";
  plan_style.y_label = "y (body heights, + forward)";
  SvgAttributes plan_tags = area_tags(plan);
  plan_tags.push_back({"class", "plan"});
  plan_tags.push_back({"data-body-height-m", svg_number(bh, 4)});
  svg.open("g", plan_tags);
  draw_axes(svg, plan, plan_style);
  svg.text(plan.left(), plan.top() - 8, "Footprints", "start", 12, {{"font-weight", "bold"}});
  define_clip(svg, plan, "clip-plan");
  svg.open("g", {{"clip-path", "url(#clip-plan)"}});
  // Each foot's path from stance to stance.
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    std::vector<Point2> path;
    for (const stance::Stance* s : order) {
      if (s->foot == foot) path.push_back({s->pose.x_m / bh, s->pose.y_m / bh});
    }
    if (path.size() > 1) {
      svg.leaf("polyline", {{"class", "foot-path"},
                            {"data-foot", stance::to_string(foot)},
                            {"points", svg_points(plan, path)},
                            {"fill", "none"},
                            {"stroke", std::string(foot_colour(foot))},
                            {"stroke-width", "0.8"},
                            {"stroke-dasharray", "3 2"}});
    }
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const stance::Stance& s = *order[k];
    const std::string colour(foot_colour(s.foot));
    svg.leaf("polygon",
             {{"class", "footprint"},
              {"data-index", std::to_string(k + 1)},
              {"data-foot", stance::to_string(s.foot)},
              {"data-x-m", svg_number(s.pose.x_m, 4)},
              {"data-y-m", svg_number(s.pose.y_m, 4)},
              {"data-heading-deg", svg_number(s.pose.heading_rad * 180.0 / std::numbers::pi, 2)},
              {"data-start-s", svg_number(s.start_s, 4)},
              {"data-end-s", svg_number(s.end_s, 4)},
              {"points", svg_points(plan, sole(s, bh))},
              {"fill", colour},
              {"fill-opacity", "0.22"},
              {"stroke", colour},
              {"stroke-width", "1.2"}});
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const stance::Stance& s = *order[k];
    svg.text(plan.px(s.pose.x_m / bh), plan.py(s.pose.y_m / bh) + 4, std::to_string(k + 1),
             "middle", 11,
             {{"class", "footprint-number"},
              {"data-index", std::to_string(k + 1)},
              {"fill", std::string(foot_colour(s.foot))},
              {"font-weight", "bold"}});
  }
  draw_pelvis(svg, plan, t.initial_pelvis, bh, "#777777", "start");
  draw_pelvis(svg, plan, t.final_pelvis, bh, "#000000", "goal");
  svg.close();
  svg.close();

  // ---- criteria over time ----
  const double threshold = in.threshold_per480;
  double c_lo = -2.0 * threshold;
  double c_hi = 10.0 * threshold;
  if (in.criteria != nullptr) {
    for (const std::vector<double>* c : {&in.criteria->c_left, &in.criteria->c_right}) {
      for (double v : *c) {
        if (std::isnan(v)) continue;
        c_lo = std::min(c_lo, v);
        c_hi = std::max(c_hi, v);
      }
    }
  }
  c_hi += 0.05 * (c_hi - c_lo);
  const PlotArea crit(560, 118, 510, 240, {0.0, c_lo, duration_s, c_hi});
  AxesStyle crit_style;
  crit_style.x_label = "time (s from the file's first frame)";
  crit_style.y_label = "C (body heights per 480 Hz frame)";
  crit_style.x_ticks = 8;
  crit_style.y_ticks = 6;
  const double offset_s = static_cast<double>(t.analysed_first_frame) / rate;
  SvgAttributes crit_tags = area_tags(crit);
  crit_tags.push_back({"class", "criteria"});
  crit_tags.push_back({"data-available", in.criteria != nullptr ? "yes" : "no"});
  crit_tags.push_back({"data-time-offset-s", svg_number(offset_s, 6)});
  svg.open("g", crit_tags);
  svg.text(crit.left(), crit.top() - 22, "Stance criterion C = V \xE2\x88\x92 0.5 V(other foot)",
           "start", 12, {{"font-weight", "bold"}});
  svg.text(
      crit.left(), crit.top() - 8,
      in.criteria != nullptr ? "from " + in.criteria_path : "not available: " + in.criteria_note,
      "start", 9,
      {{"class", in.criteria != nullptr ? "criteria-source" : "criteria-missing"},
       {"fill", in.criteria != nullptr ? "#333333" : "#8A0000"}});
  draw_axes(svg, crit, crit_style);
  define_clip(svg, crit, "clip-criteria");
  svg.open("g", {{"clip-path", "url(#clip-criteria)"}});
  if (in.criteria != nullptr) {
    draw_criterion(svg, crit, in.criteria->time_s, in.criteria->c_left, offset_s, Foot::kLeft);
    draw_criterion(svg, crit, in.criteria->time_s, in.criteria->c_right, offset_s, Foot::kRight);
  }
  svg.leaf("line", {{"class", "threshold"},
                    {"data-value", svg_number(threshold, 8)},
                    {"x1", svg_number(crit.left())},
                    {"y1", svg_number(crit.py(threshold))},
                    {"x2", svg_number(crit.right())},
                    {"y2", svg_number(crit.py(threshold))},
                    {"stroke", "#000000"},
                    {"stroke-width", "1"},
                    {"stroke-dasharray", "6 3"}});
  svg.close();
  svg.text(crit.right() - 4, crit.py(threshold) - 4,
           "threshold " + svg_number(threshold, 6) + " (stance below)", "end", 9,
           {{"class", "threshold-label"}});
  if (in.criteria == nullptr) {
    svg.text(crit.left() + 0.5 * crit.width(), crit.top() + 0.45 * crit.height(),
             "no per-frame criteria: run holostep analyze --dump-criteria", "middle", 11,
             {{"fill", "#8A0000"}});
  }
  svg.close();
  double lx = crit.left();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    lx = draw_swatch(svg, lx, crit.bottom() + 48, foot_colour(foot),
                     std::string(stance::to_string(foot)) + " foot");
  }

  // ---- stance intervals (take) and the automaton's per-frame state (criteria file) ----
  const PlotArea band(560, 430, 510, 64, {0.0, 0.0, duration_s, 2.0});
  svg.open("g", {{"class", "stance-timeline"}});
  svg.text(band.left(), band.top() - 8,
           "Stance bars (numbered as the footprints); strip: automaton state (dark stance, light "
           "swing, grey unknown)",
           "start", 9);
  for (int row = 0; row < 2; ++row) {
    const Foot foot = row == 0 ? Foot::kLeft : Foot::kRight;
    const double y0 = band.py(2.0 - row);
    svg.text(band.left() - 6, y0 + 20, stance::to_string(foot), "end", 10);
    if (in.criteria != nullptr) {
      const std::vector<stance::FootState>& st =
          foot == Foot::kLeft ? in.criteria->state_left : in.criteria->state_right;
      std::size_t i = 0;
      while (i < st.size()) {
        std::size_t j = i;
        while (j < st.size() && st[j] == st[i]) ++j;
        const double ta = in.criteria->time_s[i] + offset_s;
        const double tb =
            (j < st.size() ? in.criteria->time_s[j] : in.criteria->time_s[j - 1] + 1.0 / rate) +
            offset_s;
        const char* fill = st[i] == stance::FootState::kStance
                               ? (foot == Foot::kLeft ? "#0072B2" : "#D55E00")
                           : st[i] == stance::FootState::kSwing ? "#F2F2F2"
                                                                : "#BBBBBB";
        const char* name = st[i] == stance::FootState::kStance  ? "stance"
                           : st[i] == stance::FootState::kSwing ? "swing"
                                                                : "unknown";
        svg.leaf("rect", {{"class", "state-run"},
                          {"data-foot", stance::to_string(foot)},
                          {"data-state", name},
                          {"x", svg_number(band.px(ta))},
                          {"y", svg_number(y0 + 2)},
                          {"width", svg_number(std::max(0.3, band.px(tb) - band.px(ta)))},
                          {"height", "5"},
                          {"fill", fill}});
        i = j;
      }
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
      const stance::Stance& s = *order[k];
      if (s.foot != foot) continue;
      const double xa = band.px(s.start_s);
      const double xb = band.px(s.end_s);
      svg.leaf("rect", {{"class", "stance-bar"},
                        {"data-index", std::to_string(k + 1)},
                        {"data-foot", stance::to_string(foot)},
                        {"x", svg_number(xa)},
                        {"y", svg_number(y0 + 9)},
                        {"width", svg_number(std::max(0.5, xb - xa))},
                        {"height", "18"},
                        {"fill", std::string(foot_colour(foot))},
                        {"fill-opacity", "0.35"},
                        {"stroke", std::string(foot_colour(foot))},
                        {"stroke-width", "0.8"}});
      svg.text(0.5 * (xa + xb), y0 + 22, std::to_string(k + 1), "middle", 9);
    }
  }
  AxesStyle band_style;
  band_style.grid = false;
  band_style.x_ticks = 8;
  band_style.y_tick_labels = false;
  band_style.y_ticks = 1;
  draw_axes(svg, band, band_style);
  svg.close();

  // ---- the stances as a list ----
  svg.open("g", {{"class", "stance-list"}});
  char header[160];
  std::snprintf(header, sizeof header, "%-2s %-5s %-11s  %-16s %7s", "#", "foot", "stance (s)",
                "position (m)", "heading");
  svg.text(560, list_top + 14, header, "start", 9,
           {{"font-family", "DejaVu Sans Mono, monospace"}, {"xml:space", "preserve"}});
  for (std::size_t k = 0; k < order.size(); ++k) {
    const stance::Stance& s = *order[k];
    char line[160];
    // Rounded to what is printed first, so that no value prints as "-0.0".
    const auto shown = [](double v, double unit) {
      const double r = std::round(v / unit) * unit;
      return r == 0.0 ? 0.0 : r;
    };
    std::snprintf(line, sizeof line, "%-2zu %-5s %5.2f-%5.2f  (%6.3f, %6.3f) %6.1f\xC2\xB0%s",
                  k + 1, s.foot == Foot::kLeft ? "L" : "R", s.start_s, s.end_s,
                  shown(s.pose.x_m, 0.001), shown(s.pose.y_m, 0.001),
                  shown(s.pose.heading_rad * 180.0 / std::numbers::pi, 0.1),
                  s.merged > 0 ? (" +" + std::to_string(s.merged) + " merged").c_str() : "");
    svg.text(560, list_top + 30 + 15 * static_cast<double>(k), line, "start", 9,
             {{"class", "stance-row"},
              {"data-index", std::to_string(k + 1)},
              {"xml:space", "preserve"},
              {"font-family", "DejaVu Sans Mono, monospace"},
              {"fill", std::string(foot_colour(s.foot))}});
  }
  svg.close();
  return svg.finish();
}

}  // namespace holostep::figures
