#include "runtime/model/model_priors.h"

#include <algorithm>
#include <cmath>

namespace holostep::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Standard normal quantiles at kQuantileLevels; the 0 and 1 levels at +-2.5 sd.
constexpr std::array<double, 9> kNormalZ = {-2.5,   -1.6449, -1.2816, -0.6745, 0.0,
                                            0.6745, 1.2816,  1.6449,  2.5};

Quantiles normal_quantiles(double mean, double sd, double lo = -1e30) {
  Quantiles q;
  for (int i = 0; i < 9; ++i) {
    q.values[i] = static_cast<float>(std::max(lo, mean + kNormalZ[i] * sd));
  }
  q.count = 0;
  return q;
}

double distance_bh(const ModelTarget& t) { return std::hypot(t.dx_bh, t.dy_bh); }

int prior_modal_count(const ModelTarget& t) {
  std::array<double, kMaxStepCount + 1> p{};
  prior_step_count(t, p);
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

}  // namespace

double prior_logit_left(const ModelTarget& t) {
  const double g = t.gamma_deg * kPi / 180.0;
  return -kPriorDxWeightPerBh * t.dx_bh + kPriorTurnWeight * std::sin(g);
}

void prior_step_count(const ModelTarget& t, std::span<double, kMaxStepCount + 1> p) {
  const double g = t.gamma_deg * kPi / 180.0;
  const double mu = kPriorCountBase + kPriorCountPerBh * distance_bh(t) +
                    kPriorCountPerHalfTurn * std::fabs(std::sin(0.5 * g));
  double sum = 0.0;
  p[0] = 0.0;
  for (int c = 1; c <= kMaxStepCount; ++c) {
    const double z = (c - mu) / kPriorCountSd;
    p[c] = std::exp(-0.5 * z * z);
    sum += p[c];
  }
  for (double& v : p) v /= sum;
}

StrategyDistribution prior_strategy(const ModelTarget& t, double turn_in_place_bh) {
  if (distance_bh(t) < turn_in_place_bh) return {0.0, 0.0, 1.0};
  return kPriorStrategy;
}

StrategyFeatures prior_strategy_features(const ModelTarget& t) {
  const double n = std::max(2, prior_modal_count(t));
  const double moves_per_foot = 0.5 * n;
  StrategyFeatures f;
  f.extra_rotation_deg = {5.0f, 10.0f};
  f.extra_distance_bh = {0.02f, 0.03f};
  f.mean_step_rotation_deg = {static_cast<float>(std::fabs(t.gamma_deg) / moves_per_foot), 10.0f};
  f.step_length_bh = {static_cast<float>(distance_bh(t) / moves_per_foot), 0.05f};
  f.first_step_share = {static_cast<float>(1.0 / n), 0.15f};
  return f;
}

StepStatistics prior_step_statistics() {
  StepStatistics s;
  s.swing_s = normal_quantiles(0.40, 0.08, 0.15);
  s.double_support_s = normal_quantiles(0.15, 0.08, 0.0);
  s.first_lift_s = normal_quantiles(0.45, 0.12, 0.30);
  s.settle_s = normal_quantiles(0.30, 0.10, 0.05);
  s.rest_foot_gap_bh = normal_quantiles(0.15, 0.02, 0.08);
  const int fwd = static_cast<int>(StepKind::kForward);
  const int side = static_cast<int>(StepKind::kSide);
  const int back = static_cast<int>(StepKind::kBack);
  const int pivot = static_cast<int>(StepKind::kPivot);
  s.length_bh[fwd] = normal_quantiles(0.16, 0.05);
  s.width_bh[fwd] = normal_quantiles(0.0, 0.03);
  s.heading_change_deg[fwd] = normal_quantiles(0.0, 15.0);
  s.length_bh[side] = normal_quantiles(0.0, 0.03);
  s.width_bh[side] = normal_quantiles(0.12, 0.04);
  s.heading_change_deg[side] = normal_quantiles(0.0, 10.0);
  s.length_bh[back] = normal_quantiles(-0.10, 0.04);
  s.width_bh[back] = normal_quantiles(0.0, 0.03);
  s.heading_change_deg[back] = normal_quantiles(0.0, 15.0);
  s.length_bh[pivot] = normal_quantiles(0.0, 0.02);
  s.width_bh[pivot] = normal_quantiles(0.0, 0.02);
  s.heading_change_deg[pivot] = normal_quantiles(0.0, 40.0);
  s.kind_count = {0, 0, 0, 0};
  return s;
}

}  // namespace holostep::runtime
