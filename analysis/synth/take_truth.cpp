#include "analysis/synth/take_truth.h"

#include <algorithm>
#include <cmath>

namespace holostep::synth {
namespace {

double frame_time(std::size_t f, double rate_hz) { return static_cast<double>(f) / rate_hz; }

// Frame bounds decided with the same f / rate the sampler uses, so they are exact.
std::size_t first_frame_at_or_after(double t, double rate_hz) {
  auto f = static_cast<std::size_t>(std::max(0.0, std::floor(t * rate_hz)));
  while (f > 0 && frame_time(f - 1, rate_hz) >= t) --f;
  while (frame_time(f, rate_hz) < t) ++f;
  return f;
}

std::size_t last_frame_at_or_before(double t, double rate_hz, std::size_t frames) {
  std::size_t f = std::min(first_frame_at_or_after(t, rate_hz), frames - 1);
  while (f > 0 && frame_time(f, rate_hz) > t) --f;
  return f;
}

}  // namespace

std::size_t frame_count(double duration_s, double rate_hz) {
  if (!(duration_s >= 0.0) || !(rate_hz > 0.0)) return 0;
  std::size_t n = static_cast<std::size_t>(std::floor(duration_s * rate_hz)) + 1;
  while (n > 1 && frame_time(n - 1, rate_hz) > duration_s) --n;
  while (frame_time(n, rate_hz) <= duration_s) ++n;
  return n;
}

TakeTruth make_truth(const StepMotion& motion, double rate_hz, double head_top) {
  TakeTruth t;
  t.scenario = motion.script().name;
  t.rate_hz = rate_hz;
  t.duration_s = motion.duration_s();
  t.frames = frame_count(t.duration_s, rate_hz);
  t.body_height_m = motion.script().body_height_m;
  t.head_top_m = head_top;

  const auto& steps = motion.steps();
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    TruthStance s;
    s.foot = foot;
    s.start_s = 0.0;
    s.pose = motion.track(foot).rest_pose();
    for (const ResolvedStep& st : steps) {
      if (st.foot != foot) continue;
      s.end_s = st.start_s;
      t.stances.push_back(s);
      s.start_s = st.end_s;
      s.pose = st.to;
      s.merged = st.micro;
    }
    s.end_s = t.duration_s;
    t.stances.push_back(s);
  }
  std::stable_sort(
      t.stances.begin(), t.stances.end(),
      [](const TruthStance& a, const TruthStance& b) { return a.start_s < b.start_s; });
  for (TruthStance& s : t.stances) {
    s.start_frame = first_frame_at_or_after(s.start_s, rate_hz);
    s.end_frame = last_frame_at_or_before(s.end_s, rate_hz, t.frames);
  }

  for (const ResolvedStep& st : steps) {
    TruthSwing w;
    w.foot = st.foot;
    w.kind = st.kind;
    w.start_s = st.start_s;
    w.end_s = st.end_s;
    w.distance_m = std::hypot(st.to.x_m - st.from.x_m, st.to.y_m - st.from.y_m);
    w.turn_deg = rad_to_deg(st.to.heading_rad - st.from.heading_rad);
    w.micro = st.micro;
    t.swings.push_back(w);
    if (st.micro) {
      ++t.micro_adjustments;
    } else if (!t.starting_foot) {
      t.starting_foot = st.foot;
    }
  }
  t.stance_count = static_cast<int>(t.stances.size()) - t.micro_adjustments;
  t.step_count = t.stance_count - 2;

  t.pelvis_initial = motion.pelvis(0.0);
  t.pelvis_final = motion.pelvis(t.duration_s);
  const PlanarPose rel = relative(t.pelvis_initial, t.pelvis_final);
  t.displacement_m = {rel.x_m, rel.y_m};
  t.turn_deg = rad_to_deg(rel.heading_rad);
  t.gamma_deg = rad_to_deg(wrap_angle(rel.heading_rad));
  // A half turn summed from per-step halves can land an ulp either side of -180; (-180, 180]
  // names it +180.
  if (t.gamma_deg <= -180.0 + 1e-9) t.gamma_deg = 180.0;

  for (const TruthStance& s : merged_stances(t)) {
    t.final_rest_start_s = std::max(t.final_rest_start_s, s.start_s);
  }
  const std::size_t first = first_frame_at_or_after(t.final_rest_start_s, rate_hz);
  PlanarPose sum;
  std::size_t n = 0;
  for (std::size_t f = std::min(first, t.frames - 1); f < t.frames; ++f, ++n) {
    const PlanarPose p = motion.pelvis(frame_time(f, rate_hz));
    sum.x_m += p.x_m;
    sum.y_m += p.y_m;
    sum.heading_rad += p.heading_rad;
  }
  t.pelvis_final_rest_mean = {sum.x_m / n, sum.y_m / n, sum.heading_rad / n};
  t.gamma_final_rest_mean_deg =
      rad_to_deg(wrap_angle(relative(t.pelvis_initial, t.pelvis_final_rest_mean).heading_rad));
  return t;
}

std::vector<TruthStance> merged_stances(const TakeTruth& truth) {
  std::vector<TruthStance> out;
  for (const TruthStance& s : truth.stances) {
    if (s.merged) {
      for (auto it = out.rbegin(); it != out.rend(); ++it) {
        if (it->foot == s.foot) {
          it->end_s = s.end_s;
          it->end_frame = s.end_frame;
          break;
        }
      }
      continue;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace holostep::synth
