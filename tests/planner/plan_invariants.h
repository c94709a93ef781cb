// Independent checks of a Plan against the human limits and the request (double precision, own
// geometry: the foot outlines' clearance is found by dense sampling, not by the planner's segment
// distance). Each check returns "" or a description of the first violation.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "runtime/planner/human_limits.h"
#include "runtime/planner/pelvis_curve.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_request.h"

namespace holostep::test {

using runtime::Foot;
using runtime::GroundPose;
using runtime::HumanLimits;
using runtime::Plan;

constexpr double kPi = 3.14159265358979323846;

struct P2 {
  double x = 0.0, y = 0.0, h = 0.0;  // metres, radians
};

inline P2 p2(const GroundPose& g) { return {g.position.x, g.position.y, g.heading_rad}; }
inline double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
inline double deg(double rad) { return rad * 180.0 / kPi; }

// a expressed in frame f.
inline P2 rel(const P2& f, const P2& a) {
  const double c = std::cos(f.h), s = std::sin(f.h);
  const double dx = a.x - f.x, dy = a.y - f.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap(a.h - f.h)};
}

// Clearance between two capsule outlines (length L, width W): the distance between their axes
// by the closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9), less W.
inline double gap(const P2& a, const P2& b, double L, double W) {
  const double half = 0.5 * std::max(L - W, 0.0);
  const double p1x = a.x + std::sin(a.h) * half, p1y = a.y - std::cos(a.h) * half;
  const double q1x = a.x - std::sin(a.h) * half, q1y = a.y + std::cos(a.h) * half;
  const double p2x = b.x + std::sin(b.h) * half, p2y = b.y - std::cos(b.h) * half;
  const double q2x = b.x - std::sin(b.h) * half, q2y = b.y + std::cos(b.h) * half;
  const double d1x = q1x - p1x, d1y = q1y - p1y, d2x = q2x - p2x, d2y = q2y - p2y;
  const double rx = p1x - p2x, ry = p1y - p2y;
  const double aa = d1x * d1x + d1y * d1y, e = d2x * d2x + d2y * d2y, f = d2x * rx + d2y * ry;
  double s = 0.0, t = 0.0;
  if (aa <= 1e-18 && e <= 1e-18) {
    s = t = 0.0;
  } else if (aa <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1x * rx + d1y * ry;
    if (e <= 1e-18) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double bb = d1x * d2x + d1y * d2y, denom = aa * e - bb * bb;
      s = denom > 1e-18 ? std::clamp((bb * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (bb * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((bb - c) / aa, 0.0, 1.0);
      }
    }
  }
  const double cx = p1x + d1x * s - (p2x + d2x * t), cy = p1y + d1y * s - (p2y + d2y * t);
  return std::hypot(cx, cy) - W;
}

// Lateral position of right relative to left across the feet's mean heading.
inline double lateral(const P2& l, const P2& r) {
  const double mean = std::atan2(std::sin(l.h) + std::sin(r.h), std::cos(l.h) + std::cos(r.h));
  const double dx = r.x - l.x, dy = r.y - l.y;
  return dx * std::cos(mean) + dy * std::sin(mean);
}

// Every move and every double-support stance of `plan` within `lim` (the "both feet" limits
// widened to the start's own values, as documented), alternation, times, no NaN.
inline std::string check_limits(const Plan& plan, const HumanLimits& lim) {
  std::ostringstream why;
  const double bh = plan.body_height_m;
  // Metres or radians of float rounding: world coordinates up to 100 m carry ~1e-5 m each.
  const double tol = 1e-4;
  P2 feet[2] = {p2(plan.start.left), p2(plan.start.right)};
  const double L = lim.foot_length_bh * bh, W = lim.foot_width_bh * bh;
  const double start_gap = gap(feet[0], feet[1], L, W);
  const double start_yaw = wrap(feet[0].h - feet[1].h);
  const double start_dist = std::hypot(feet[1].x - feet[0].x, feet[1].y - feet[0].y);
  const double min_gap = std::min<double>(lim.min_feet_gap_bh * bh, start_gap) - tol;
  // The crossing limit: the right foot at least this far right of the left (negative: crossed by
  // as much as the model's people crossed), or the start's own relation.
  const double min_lateral =
      std::min<double>(-lim.max_feet_crossing_bh * bh, lateral(feet[0], feet[1])) - tol;
  const double max_yaw = std::max<double>(lim.max_feet_yaw_deg * kPi / 180.0, start_yaw);
  const double max_toe_in = std::max<double>(lim.max_feet_toe_in_deg * kPi / 180.0, -start_yaw);
  const double max_dist = std::max<double>(lim.max_feet_distance_bh * bh, start_dist);
  double prev_land = -1.0;
  for (int j = 0; j < plan.footprint_count; ++j) {
    const runtime::Footprint& fp = plan.footprints[j];
    const Foot expect = (j % 2 == 0) ? plan.starting_foot : runtime::other(plan.starting_foot);
    if (fp.foot != expect) return "move " + std::to_string(j) + " breaks alternation";
    const int i = fp.foot == Foot::kLeft ? 0 : 1;
    const P2 to = p2(fp.pose);
    if (!std::isfinite(to.x) || !std::isfinite(to.y) || !std::isfinite(to.h) ||
        !std::isfinite(fp.lift_s) || !std::isfinite(fp.land_s)) {
      return "move " + std::to_string(j) + " is not finite";
    }
    // The move in the frame of both feet before the lift (docs/model-format.md).
    const P2& o = feet[1 - i];
    const P2 frame{
        0.5 * (feet[i].x + o.x), 0.5 * (feet[i].y + o.y),
        std::atan2(std::sin(feet[i].h) + std::sin(o.h), std::cos(feet[i].h) + std::cos(o.h))};
    const P2 a = rel(frame, feet[i]), b = rel(frame, to);
    const double dx = b.x - a.x, dy = b.y - a.y;
    const std::string m = "move " + std::to_string(j) + ": ";
    if (std::hypot(dx, dy) > lim.max_step_bh * bh + tol) return m + "max_step_bh";
    if (dy > lim.max_step_length_bh * bh + tol) return m + "max_step_length_bh";
    if (-dy > lim.max_back_step_length_bh * bh + tol) return m + "max_back_step_length_bh";
    if (std::abs(dx) > lim.max_step_width_bh * bh + tol) return m + "max_step_width_bh";
    if (std::abs(wrap(to.h - feet[i].h)) > lim.max_step_turn_deg * kPi / 180.0 + tol) {
      return m + "max_step_turn_deg";
    }
    feet[i] = to;
    const double yaw = wrap(feet[0].h - feet[1].h);
    if (yaw > max_yaw + tol) return m + "max_feet_yaw_deg " + std::to_string(deg(yaw));
    if (-yaw > max_toe_in + tol) return m + "max_feet_toe_in_deg " + std::to_string(deg(yaw));
    if (std::hypot(feet[1].x - feet[0].x, feet[1].y - feet[0].y) > max_dist + tol) {
      return m + "max_feet_distance_bh";
    }
    if (!(lateral(feet[0], feet[1]) >= min_lateral)) return m + "feet crossed";
    const double g = gap(feet[0], feet[1], L, W);
    if (g < min_gap) return m + "feet gap " + std::to_string(g) + " m";
    // The outlines may overlap only as far as the limit admits (people's feet came within a
    // fraction of a millimetre; the limit is that less its margin).
    if (g < std::min(0.0, min_gap)) return m + "feet collide";
    // Times: weight shift first, a swing at least min_swing_s, the other foot still down.
    if (j == 0 && fp.lift_s < lim.min_first_lift_s - 1e-6) return m + "first lift too early";
    if (fp.land_s - fp.lift_s < lim.min_swing_s - 1e-6) return m + "swing too short";
    if (j > 0 && fp.lift_s < prev_land + lim.min_double_support_s - 1e-5) {
      return m + "lifts before the other foot has landed";
    }
    prev_land = fp.land_s;
  }
  return why.str();
}

// The plan ends at rest at the goal: the pelvis curve's end within 1 mm and 0.1 degree of it,
// the last two footprints each foot's start offset carried to it, side by side. A plan drawn at
// variability > 0 from a model with a final-stance spread ends in a varied stance (people do not
// end exactly in their start relation: docs/planner.md): `feet_at_start_offset` false then checks
// the pelvis only (check_limits bounds that stance).
inline std::string check_goal(const Plan& plan, const GroundPose& goal_world,
                              bool feet_at_start_offset = true) {
  const P2 g = p2(goal_world);
  const runtime::PelvisSample end = runtime::evaluate_pelvis(plan.pelvis, plan.duration_s + 1.0f);
  const P2 e = p2(end.pose);
  if (std::hypot(e.x - g.x, e.y - g.y) > 1e-3) return "pelvis ends away from the goal";
  if (std::abs(deg(wrap(e.h - g.h))) > 0.1) return "pelvis ends turned away from the goal";
  const P2 f = p2(plan.final_pose.pelvis);
  if (std::hypot(f.x - g.x, f.y - g.y) > 1e-3 || std::abs(deg(wrap(f.h - g.h))) > 0.1) {
    return "final pose pelvis is not the goal";
  }
  if (!feet_at_start_offset) return "";
  const P2 p0 = p2(plan.start.pelvis);
  const P2 start[2] = {p2(plan.start.left), p2(plan.start.right)};
  for (int i = 0; i < 2; ++i) {
    const P2 off = rel(p0, start[i]);
    // Where foot i ends: its last footprint, or its start if it never moves.
    P2 last = start[i];
    for (int j = 0; j < plan.footprint_count; ++j) {
      if ((plan.footprints[j].foot == Foot::kLeft ? 0 : 1) == i) last = p2(plan.footprints[j].pose);
    }
    const P2 got = rel(g, last);
    if (std::hypot(got.x - off.x, got.y - off.y) > 1e-3 ||
        std::abs(deg(wrap(got.h - off.h))) > 0.1) {
      return std::string(i == 0 ? "left" : "right") + " foot does not end at its start offset";
    }
  }
  return "";
}

}  // namespace holostep::test
