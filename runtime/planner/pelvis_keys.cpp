#include "runtime/planner/pelvis_keys.h"

#include <algorithm>

#include "runtime/planner/foot_geometry.h"

namespace holostep::runtime::detail {
namespace {

constexpr int kMaxParts = kMaxFootprints + 2;  // knots of either part

// One coordinate of a piecewise cubic Hermite part: knot times, values and slopes.
struct Part {
  int n = 0;
  std::array<float, kMaxParts> t{};
  std::array<float, kMaxParts> v{};
  std::array<float, kMaxParts> m{};
};

// Fritsch-Butland slopes: monotone between knots (no overshoot past a stance), zero at the ends
// (rest) and wherever the coordinate turns back.
void monotone_slopes(Part& p) {
  p.m.fill(0.0f);
  for (int k = 1; k + 1 < p.n; ++k) {
    const float h0 = p.t[k] - p.t[k - 1];
    const float h1 = p.t[k + 1] - p.t[k];
    if (!(h0 > 0.0f && h1 > 0.0f)) continue;
    const float d0 = (p.v[k] - p.v[k - 1]) / h0;
    const float d1 = (p.v[k + 1] - p.v[k]) / h1;
    if (!(d0 * d1 > 0.0f)) continue;
    const float w0 = 2.0f * h1 + h0;
    const float w1 = h1 + 2.0f * h0;
    p.m[k] = (w0 + w1) / (w0 / d0 + w1 / d1);
  }
}

// Value and slope of a part at t (held outside its knots).
void evaluate(const Part& p, float t, float& value, float& slope) {
  if (p.n == 0) {
    value = slope = 0.0f;
    return;
  }
  if (!(t > p.t[0])) {
    value = p.v[0];
    slope = 0.0f;
    return;
  }
  if (t >= p.t[p.n - 1]) {
    value = p.v[p.n - 1];
    slope = 0.0f;
    return;
  }
  int k = 0;
  while (k + 2 < p.n && p.t[k + 1] <= t) ++k;
  const float h = p.t[k + 1] - p.t[k];
  if (!(h > 0.0f)) {
    value = p.v[k + 1];
    slope = 0.0f;
    return;
  }
  const float u = (t - p.t[k]) / h;
  const float u2 = u * u;
  const float u3 = u2 * u;
  value = (2.0f * u3 - 3.0f * u2 + 1.0f) * p.v[k] + (u3 - 2.0f * u2 + u) * h * p.m[k] +
          (-2.0f * u3 + 3.0f * u2) * p.v[k + 1] + (u3 - u2) * h * p.m[k + 1];
  slope = (6.0f * u2 - 6.0f * u) / h * p.v[k] + (3.0f * u2 - 4.0f * u + 1.0f) * p.m[k] +
          (-6.0f * u2 + 6.0f * u) / h * p.v[k + 1] + (3.0f * u2 - 2.0f * u) * p.m[k + 1];
}

void push(Part& p, float t, float v) {
  p.t[p.n] = t;
  p.v[p.n] = v;
  ++p.n;
}

}  // namespace

void build_pelvis_keys(const PelvisKeyInput& in, const GroundPose& origin, PelvisCurve& out) {
  const int n = std::clamp(in.count, 0, kMaxFootprints);
  if (n == 0) {
    out.key_count = 1;
    out.keys[0] = {0.0f, origin, {0.0f, 0.0f}, 0.0f};
    return;
  }
  const auto mid_swing = [&in](int j) { return 0.5f * (in.lift_s[j] + in.land_s[j]); };
  const auto mid_double = [&in](int j) { return 0.5f * (in.land_s[j] + in.lift_s[j + 1]); };

  // Progression: x, y and heading through the stance pelvises.
  std::array<Part, 3> progression;
  for (int c = 0; c < 3; ++c) {
    Part& p = progression[static_cast<std::size_t>(c)];
    const auto coord = [c](const GroundPose& g) {
      return c == 0 ? g.position.x : c == 1 ? g.position.y : g.heading_rad;
    };
    push(p, 0.0f, coord(in.stance[0]));
    for (int j = 0; j + 1 < n; ++j) push(p, mid_double(j), coord(in.stance[j + 1]));
    push(p, in.duration_s, coord(in.stance[n]));
    monotone_slopes(p);
  }
  // Weight shift: x and y, at rest at every peak (smoothstep spans).
  std::array<Part, 2> shift;
  for (int c = 0; c < 2; ++c) {
    Part& p = shift[static_cast<std::size_t>(c)];
    push(p, 0.0f, 0.0f);
    for (int j = 0; j < n; ++j) push(p, mid_swing(j), in.shift[j][c]);
    push(p, in.duration_s, 0.0f);
  }

  // Knots: the union of both parts' knots, so that the Hermite curve is their sum exactly.
  std::array<float, kMaxPelvisKeys> times{};
  int count = 0;
  times[count++] = 0.0f;
  for (int j = 0; j < n; ++j) {
    times[count++] = mid_swing(j);
    if (j + 1 < n) times[count++] = mid_double(j);
  }
  times[count++] = in.duration_s;
  int kept = 0;  // strictly increasing (timing guarantees it; a degenerate plan keeps one)
  for (int k = 0; k < count; ++k) {
    if (kept == 0 || times[k] > times[kept - 1]) times[kept++] = times[k];
  }

  out.key_count = kept;
  for (int k = 0; k < kept; ++k) {
    const float t = times[k];
    float x = 0.0f, vx = 0.0f, y = 0.0f, vy = 0.0f, h = 0.0f, vh = 0.0f;
    float sx = 0.0f, svx = 0.0f, sy = 0.0f, svy = 0.0f;
    evaluate(progression[0], t, x, vx);
    evaluate(progression[1], t, y, vy);
    evaluate(progression[2], t, h, vh);
    evaluate(shift[0], t, sx, svx);
    evaluate(shift[1], t, sy, svy);
    PelvisKey& key = out.keys[static_cast<std::size_t>(k)];
    key.t_s = t;
    key.pose.position = origin.position + rotate({x + sx, y + sy}, origin.heading_rad);
    key.pose.heading_rad = origin.heading_rad + h;
    key.velocity_mps = rotate({vx + svx, vy + svy}, origin.heading_rad);
    key.yaw_rate_radps = vh;
  }
}

// Across the pelvis's front only: the feet's reference points sit ahead of the pelvis by the
// markers' placement, not by the weight.
void plan_pelvis_curve(const PlanContext& ctx, const MoveSequence& seq,
                       const std::array<GroundPose, kMaxFootprints + 1>& pelvis,
                       const GroundPose& origin, float duration_s, Plan& plan) {
  const PlannerSettings& s = *ctx.settings;
  PelvisKeyInput in;
  in.count = seq.count;
  in.stance = pelvis;
  in.duration_s = duration_s;
  std::array<GroundPose, 2> feet = ctx.start;
  for (int j = 0; j < seq.count; ++j) {
    const int moving = index(foot_of_move(seq.first, j));
    const GroundPose& stance = feet[1 - moving];
    const glm::vec2 to_stance =
        rotate(stance.position - pelvis[j].position, -pelvis[j].heading_rad);
    in.shift[j] = rotate({s.weight_shift_fraction * to_stance.x, 0.0f}, pelvis[j].heading_rad);
    in.lift_s[j] = plan.footprints[j].lift_s;
    in.land_s[j] = plan.footprints[j].land_s;
    feet[moving] = seq.pose[j];
  }
  build_pelvis_keys(in, origin, plan.pelvis);
}

}  // namespace holostep::runtime::detail
