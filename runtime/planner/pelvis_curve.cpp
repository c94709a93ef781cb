#include "runtime/planner/pelvis_curve.h"

#include <algorithm>

namespace holostep::runtime {
namespace {

// Cubic Hermite basis on u in [0, 1] for span length h: value and derivative (per second).
struct Hermite {
  float h00, h10, h01, h11;  // value weights (h10, h11 multiply slope * h)
  float d00, d10, d01, d11;  // derivative weights, already divided by h
};

Hermite basis(float u, float h) {
  const float u2 = u * u;
  const float u3 = u2 * u;
  Hermite b{};
  b.h00 = 2.0f * u3 - 3.0f * u2 + 1.0f;
  b.h10 = (u3 - 2.0f * u2 + u) * h;
  b.h01 = -2.0f * u3 + 3.0f * u2;
  b.h11 = (u3 - u2) * h;
  b.d00 = (6.0f * u2 - 6.0f * u) / h;
  b.d10 = 3.0f * u2 - 4.0f * u + 1.0f;
  b.d01 = (-6.0f * u2 + 6.0f * u) / h;
  b.d11 = 3.0f * u2 - 2.0f * u;
  return b;
}

float value(const Hermite& b, float p0, float m0, float p1, float m1) {
  return b.h00 * p0 + b.h10 * m0 + b.h01 * p1 + b.h11 * m1;
}
float slope(const Hermite& b, float p0, float m0, float p1, float m1) {
  return b.d00 * p0 + b.d10 * m0 + b.d01 * p1 + b.d11 * m1;
}

PelvisSample at_rest(const PelvisKey& k) { return {k.pose, {0.0f, 0.0f}, 0.0f}; }

}  // namespace

PelvisSample evaluate_pelvis(const PelvisCurve& curve, float t_s) {
  const int n = std::clamp(curve.key_count, 0, kMaxPelvisKeys);
  if (n == 0) return {};
  const PelvisKey* first = curve.keys.data();
  const PelvisKey* last = first + n - 1;
  if (!(t_s > first->t_s)) return at_rest(*first);  // also catches NaN
  if (t_s >= last->t_s) return at_rest(*last);
  // The span [k0, k1] with k0.t <= t < k1.t.
  const PelvisKey* k1 =
      std::upper_bound(first, last + 1, t_s, [](float t, const PelvisKey& k) { return t < k.t_s; });
  const PelvisKey* k0 = k1 - 1;
  const float h = k1->t_s - k0->t_s;
  if (!(h > 0.0f)) return at_rest(*k1);
  const Hermite b = basis((t_s - k0->t_s) / h, h);
  PelvisSample s;
  s.pose.position.x =
      value(b, k0->pose.position.x, k0->velocity_mps.x, k1->pose.position.x, k1->velocity_mps.x);
  s.pose.position.y =
      value(b, k0->pose.position.y, k0->velocity_mps.y, k1->pose.position.y, k1->velocity_mps.y);
  s.pose.heading_rad =
      value(b, k0->pose.heading_rad, k0->yaw_rate_radps, k1->pose.heading_rad, k1->yaw_rate_radps);
  s.velocity_mps.x =
      slope(b, k0->pose.position.x, k0->velocity_mps.x, k1->pose.position.x, k1->velocity_mps.x);
  s.velocity_mps.y =
      slope(b, k0->pose.position.y, k0->velocity_mps.y, k1->pose.position.y, k1->velocity_mps.y);
  s.yaw_rate_radps =
      slope(b, k0->pose.heading_rad, k0->yaw_rate_radps, k1->pose.heading_rad, k1->yaw_rate_radps);
  return s;
}

}  // namespace holostep::runtime
