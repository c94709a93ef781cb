#include "analysis/stance/strategy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/stance/take_frame.h"

namespace holostep::stance {
namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double r) { return r * 180.0 / kPi; }

// Distance (rad) of heading h from the arc that runs from 0 to g; both are unwrapped along the
// same path, so a +190 deg turn keeps its direction.
double distance_to_arc(double h, double g) {
  const double lo = std::min(0.0, g);
  const double hi = std::max(0.0, g);
  if (h >= lo && h <= hi) return 0.0;
  return std::min(std::fabs(h - lo), std::fabs(h - hi));
}

// First frame in [first, last] where the path's progress along (ux, uy) reaches `fraction`.
std::size_t frame_at_progress(const PelvisPath& p, std::size_t first, std::size_t last, double ux,
                              double uy, double distance, double fraction) {
  for (std::size_t f = first; f <= last; ++f) {
    const double s = (p.x[f] - p.x[first]) * ux + (p.y[f] - p.y[first]) * uy;
    if (s >= fraction * distance) return f;
  }
  return last;
}

}  // namespace

Strategy classify_strategy(const PelvisPath& path, std::size_t first, std::size_t last,
                           double body_height_m, const StrategySettings& settings,
                           std::string& reason) {
  const double dx = path.x[last] - path.x[first];
  const double dy = path.y[last] - path.y[first];
  const double distance = std::hypot(dx, dy);
  char buf[256];
  if (distance < settings.min_translation_bh * body_height_m) {
    std::snprintf(buf, sizeof buf, "translation %.3f m is below %.2f body heights: a turn in place",
                  distance, settings.min_translation_bh);
    reason = buf;
    return Strategy::kOther;
  }
  const double bearing = std::atan2(-dx, dy);  // heading that faces the target
  const double gamma = path.heading[last] - path.heading[first];
  const double ux = dx / distance;
  const double uy = dy / distance;
  const double tol = settings.align_tolerance_deg * kPi / 180.0;
  const std::size_t f_half = frame_at_progress(path, first, last, ux, uy, distance, 0.5);
  const double h_half = path.heading[f_half] - path.heading[first];
  const double e_los = std::fabs(wrap_rad_pi(h_half - bearing));
  const double e_sp = distance_to_arc(h_half, gamma);
  Strategy s = Strategy::kOther;
  if (e_los < tol && e_sp >= tol) {
    s = Strategy::kLineOfSight;
  } else if (e_sp < tol && e_los >= tol) {
    s = Strategy::kShortestPath;
  } else if (e_sp < tol && e_los < tol) {
    const std::size_t f_fifth = frame_at_progress(path, first, last, ux, uy, distance, 0.2);
    const double h_fifth = path.heading[f_fifth] - path.heading[first];
    const bool faces_early =
        std::fabs(wrap_rad_pi(h_fifth - bearing)) < tol && std::fabs(bearing) > tol;
    s = faces_early ? Strategy::kLineOfSight : Strategy::kShortestPath;
  }
  std::snprintf(buf, sizeof buf,
                "bearing %.1f deg, gamma %.1f deg, heading at half translation %.1f deg "
                "(%.1f deg from bearing, %.1f deg from the 0..gamma arc)",
                deg(bearing), deg(gamma), deg(h_half), deg(e_los), deg(e_sp));
  reason = buf;
  return s;
}

}  // namespace holostep::stance
