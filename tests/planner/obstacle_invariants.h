// An independent check of a plan's obstacle clearances (docs/planner.md, "Obstacles"): its own
// geometry in double precision, the pelvis curve sampled every millisecond with its own cubic
// Hermite evaluation (not the planner's chord bound), the margins worked out from the request.
// Returns "" or the first violation.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "runtime/planner/plan.h"
#include "runtime/planner/plan_request.h"

namespace holostep::test {

struct D2 {
  double x = 0.0, y = 0.0;
};
inline D2 d2(glm::vec2 v) { return {v.x, v.y}; }
inline D2 sub(D2 a, D2 b) { return {a.x - b.x, a.y - b.y}; }
inline double dot(D2 a, D2 b) { return a.x * b.x + a.y * b.y; }
inline double crs(D2 a, D2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(D2 a) { return std::hypot(a.x, a.y); }

inline double point_segment(D2 p, D2 a, D2 b) {
  const D2 ab = sub(b, a);
  const double l2 = dot(ab, ab);
  const double t = l2 > 0.0 ? std::clamp(dot(sub(p, a), ab) / l2, 0.0, 1.0) : 0.0;
  return norm(sub(p, {a.x + t * ab.x, a.y + t * ab.y}));
}

inline bool segments_cross(D2 a, D2 b, D2 c, D2 d) {
  const double d1 = crs(sub(d, c), sub(a, c)), d2v = crs(sub(d, c), sub(b, c));
  const double d3 = crs(sub(b, a), sub(c, a)), d4 = crs(sub(b, a), sub(d, a));
  return ((d1 > 0) != (d2v > 0)) && ((d3 > 0) != (d4 > 0));
}

// Winding number test (any simple polygon).
inline bool inside(const runtime::Obstacle& o, D2 p) {
  int wn = 0;
  for (int i = 0; i < o.vertex_count; ++i) {
    const D2 a = d2(o.vertices_m[i]);
    const D2 b = d2(o.vertices_m[(i + 1) % o.vertex_count]);
    const double c = crs(sub(b, a), sub(p, a));
    if (a.y <= p.y) {
      if (b.y > p.y && c > 0) ++wn;
    } else if (b.y <= p.y && c < 0) {
      --wn;
    }
  }
  return wn != 0;
}

// Signed distance (negative inside).
inline double distance(const runtime::Obstacle& o, D2 p) {
  if (o.shape == runtime::ObstacleShape::kCircle) return norm(sub(p, d2(o.centre_m))) - o.radius_m;
  double d = 1e300;
  for (int i = 0; i < o.vertex_count; ++i) {
    d = std::min(d,
                 point_segment(p, d2(o.vertices_m[i]), d2(o.vertices_m[(i + 1) % o.vertex_count])));
  }
  return inside(o, p) ? -d : d;
}

inline double segment_distance(const runtime::Obstacle& o, D2 a, D2 b) {
  if (o.shape == runtime::ObstacleShape::kCircle) {
    return std::max(point_segment(d2(o.centre_m), a, b) - o.radius_m, 0.0);
  }
  if (inside(o, a) || inside(o, b)) return 0.0;
  double d = 1e300;
  for (int i = 0; i < o.vertex_count; ++i) {
    const D2 c = d2(o.vertices_m[i]);
    const D2 e = d2(o.vertices_m[(i + 1) % o.vertex_count]);
    if (segments_cross(a, b, c, e)) return 0.0;
    d = std::min({d, point_segment(a, c, e), point_segment(b, c, e), point_segment(c, a, b),
                  point_segment(e, a, b)});
  }
  return d;
}

struct Margins {
  double footprint = 0.0, swing = 0.0, pelvis = 0.0;
};

// What the request asks of obstacle `o` (ObstacleClearances, each lowered to the start's own
// distance less a millimetre).
inline Margins margins_for(const runtime::PlanRequest& q, const runtime::Obstacle& o,
                           double foot_length_bh) {
  const double bh = q.body_height_m;
  const double feet =
      std::min(distance(o, d2(q.start.left.position)), distance(o, d2(q.start.right.position)));
  const double pelvis = distance(o, d2(q.start.pelvis.position));
  Margins m;
  m.footprint = std::min(
      std::max<double>(q.clearances.footprint_bh * bh, 0.5 * foot_length_bh * bh), feet - 0.001);
  m.swing = std::min<double>(q.clearances.swing_bh * bh, feet - 0.001);
  m.pelvis = std::min<double>(q.clearances.pelvis_bh * bh, pelvis - 0.001);
  return m;
}

// The pelvis curve's position at t (cubic Hermite through the knots, held outside them).
inline D2 pelvis_at(const runtime::PelvisCurve& c, double t) {
  const int n = c.key_count;
  if (n == 0) return {};
  if (t <= c.keys[0].t_s) return d2(c.keys[0].pose.position);
  if (t >= c.keys[n - 1].t_s) return d2(c.keys[n - 1].pose.position);
  int k = 0;
  while (k + 2 < n && c.keys[k + 1].t_s <= t) ++k;
  const runtime::PelvisKey& a = c.keys[k];
  const runtime::PelvisKey& b = c.keys[k + 1];
  const double h = static_cast<double>(b.t_s) - a.t_s;
  if (!(h > 0.0)) return d2(b.pose.position);
  const double u = (t - a.t_s) / h, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = (u3 - 2 * u2 + u) * h, h01 = -2 * u3 + 3 * u2,
               h11 = (u3 - u2) * h;
  return {h00 * a.pose.position.x + h10 * a.velocity_mps.x + h01 * b.pose.position.x +
              h11 * b.velocity_mps.x,
          h00 * a.pose.position.y + h10 * a.velocity_mps.y + h01 * b.pose.position.y +
              h11 * b.velocity_mps.y};
}

// Every footprint, swing segment and pelvis sample of `plan` against the request's obstacles.
// `tol_m` covers float rounding of world coordinates (the planner keeps 0.1 mm inside); a
// negative one asks for that much room beyond each margin.
inline std::string check_clearances(const runtime::Plan& plan, const runtime::PlanRequest& q,
                                    double foot_length_bh = 0.152, double tol_m = 2e-5) {
  std::ostringstream why;
  for (int i = 0; i < q.obstacles.count; ++i) {
    const runtime::Obstacle& o = q.obstacles.items[i];
    const Margins m = margins_for(q, o, foot_length_bh);
    D2 place[2] = {d2(plan.start.left.position), d2(plan.start.right.position)};
    for (int j = 0; j < plan.footprint_count; ++j) {
      const runtime::Footprint& fp = plan.footprints[j];
      const int f = fp.foot == runtime::Foot::kLeft ? 0 : 1;
      const D2 p = d2(fp.pose.position);
      const double df = distance(o, p);
      if (df < m.footprint - tol_m) {
        why << "footprint " << j << " is " << df << " m from obstacle " << i << " (needs "
            << m.footprint << ")";
        return why.str();
      }
      const double ds = segment_distance(o, place[f], p);
      if (ds < m.swing - tol_m) {
        why << "swing " << j << " passes " << ds << " m from obstacle " << i << " (needs "
            << m.swing << ")";
        return why.str();
      }
      place[f] = p;
    }
    const double end =
        plan.pelvis.key_count > 0 ? plan.pelvis.keys[plan.pelvis.key_count - 1].t_s : 0.0;
    // A circle round the obstacle skips the samples far from it.
    D2 centre = d2(o.centre_m);
    double reach = o.radius_m;
    if (o.shape == runtime::ObstacleShape::kPolygon) {
      centre = {};
      for (int k = 0; k < o.vertex_count; ++k) {
        centre.x += o.vertices_m[k].x / o.vertex_count;
        centre.y += o.vertices_m[k].y / o.vertex_count;
      }
      reach = 0.0;
      for (int k = 0; k < o.vertex_count; ++k) {
        reach = std::max(reach, norm(sub(d2(o.vertices_m[k]), centre)));
      }
    }
    for (double t = 0.0; t <= end + 1e-9; t += 0.001) {
      const D2 p = pelvis_at(plan.pelvis, t);
      if (norm(sub(p, centre)) - reach > m.pelvis + 0.01) continue;
      const double dp = distance(o, p);
      if (dp < m.pelvis - tol_m) {
        why << "pelvis at " << t << " s is " << dp << " m from obstacle " << i << " (needs "
            << m.pelvis << ")";
        return why.str();
      }
    }
  }
  return "";
}

}  // namespace holostep::test
