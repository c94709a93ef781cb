#include "analysis/synth/target_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace holostep::synth {

StepScript target_script(const TargetRequest& r) {
  StepScript s;
  char name[96];
  std::snprintf(name, sizeof name, "target(%.3f,%.3f,%.1f)", r.dx_m, r.dy_m, r.gamma_deg);
  s.name = name;
  s.pelvis_start = r.pelvis_start;
  int moves = std::max(2, r.moves);
  if (r.gait == TargetGait::kPairs) moves += moves % 2;
  const double half = s.stance_width_m / 2.0;
  Foot foot = r.first_foot;
  for (int k = 1; k <= moves; ++k) {
    const int pair = (k + 1) / 2;  // whole pairs: ceil(k / 2) of moves / 2
    const int pairs = moves / 2;
    const double t = r.gait == TargetGait::kPairs
                         ? static_cast<double>(pair) / static_cast<double>(pairs)
                         : std::min(1.0, static_cast<double>(k) / static_cast<double>(moves - 1));
    // The pelvis pose at t in the initial body frame, and the foot beside it.
    const double heading = deg_to_rad(r.gamma_deg * t);
    const Vec2 side = rotate({foot == Foot::kLeft ? -half : half, 0.0}, heading);
    const double x = r.dx_m * t + side.x;
    const double y = r.dy_m * t + side.y;
    const double start = r.first_lift_s + (k - 1) * r.step_period_s;
    s.steps.push_back(step_to(foot, start, r.swing_s, x, y, r.gamma_deg * t));
    foot = other(foot);
  }
  return s;
}

bool parse_target(const std::string& text, TargetRequest& request) {
  std::istringstream in(text);
  double v[3] = {0.0, 0.0, 0.0};
  char comma = 0;
  if (!(in >> v[0] >> comma) || comma != ',' || !(in >> v[1] >> comma) || comma != ',' ||
      !(in >> v[2])) {
    return false;
  }
  in >> std::ws;
  if (!in.eof()) return false;
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  request.dx_m = v[0];
  request.dy_m = v[1];
  request.gamma_deg = v[2];
  return true;
}

}  // namespace holostep::synth
