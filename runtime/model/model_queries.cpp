// The queries of model_queries.h: pure functions of the immutable model, no allocation.
#include "runtime/model/model_queries.h"

#include <algorithm>
#include <cmath>

#include "runtime/model/model_priors.h"
#include "runtime/model/predictors.h"
#include "runtime/model/stepping_model.h"

namespace holostep::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

double distance_bh(const ModelTarget& t) {
  return std::sqrt(t.dx_bh * t.dx_bh + t.dy_bh * t.dy_bh);
}

bool finite_target(const ModelTarget& t) {
  return std::isfinite(t.dx_bh) && std::isfinite(t.dy_bh) && std::isfinite(t.gamma_deg);
}

float clamp_feature(double v, double lo, double hi) {
  return static_cast<float>(std::clamp(v, lo, hi));
}

}  // namespace

int find_subject(const SteppingModel& model, std::string_view id) {
  for (int s = 0; s < model.subject_count(); ++s) {
    if (model.sub_model(s).id == id) return s;
  }
  return kPopulation;
}

float quantile_at(const Quantiles& q, float u) {
  if (std::isnan(u)) u = 0.5f;
  u = std::clamp(u, 0.0f, 1.0f);
  for (std::size_t i = 0; i + 1 < kQuantileLevels.size(); ++i) {
    if (u <= kQuantileLevels[i + 1]) {
      const float span = kQuantileLevels[i + 1] - kQuantileLevels[i];
      const float w = (u - kQuantileLevels[i]) / span;
      return q.values[i] + w * (q.values[i + 1] - q.values[i]);
    }
  }
  return q.values.back();
}

bool covers(const SteppingModel& model, int subject, const ModelTarget& target) {
  if (!finite_target(target)) return false;
  const Coverage& c = model.sub_model(subject).coverage;
  if (c.ring_count == 0 || c.sector_count == 0) return false;
  const double dist = distance_bh(target);
  int ring = 0;
  while (ring < c.ring_count && dist >= c.ring_outer_bh[ring]) ++ring;
  if (ring == c.ring_count) return false;
  // Bearing: the heading that faces the target (counter-clockwise from +y), sector 0 centred on
  // straight ahead.
  const double bearing_deg = std::atan2(-target.dx_bh, target.dy_bh) / kDegToRad;
  const double width = 360.0 / c.sector_count;
  const double k = std::floor((bearing_deg + 0.5 * width) / width);
  int sector = static_cast<int>(std::fmod(k, static_cast<double>(c.sector_count)));
  if (sector < 0) sector += c.sector_count;
  sector = std::clamp(sector, 0, c.sector_count - 1);
  return c.covered[gamma_bin(target.gamma_deg)][ring][sector] != 0;
}

double predict_p_left(const SteppingModel& model, int subject, const ModelTarget& target) {
  if (!finite_target(target)) return 0.5;
  const StartingFootModel& f = model.sub_model(subject).starting_foot;
  if (f.predictor == FootPredictor::kPrior || !covers(model, subject, target)) {
    return logistic(prior_logit_left(target));
  }
  return starting_foot_p_left(f, target);
}

void predict_step_count(const SteppingModel& model, int subject, const ModelTarget& target,
                        std::span<double, kMaxStepCount + 1> p) {
  const StepCountModel& s = model.sub_model(subject).step_count;
  if (!finite_target(target) || s.predictor == CountPredictor::kPrior ||
      !covers(model, subject, target)) {
    std::fill(p.begin(), p.end(), 0.0);
    ModelTarget t = target;
    if (!finite_target(t)) t = ModelTarget{};
    prior_step_count(t, p);
    return;
  }
  step_count_probabilities(s, target, p);
}

int most_likely_step_count(std::span<const double, kMaxStepCount + 1> p) {
  int best = 0;
  for (int c = 1; c <= kMaxStepCount; ++c) {
    if (p[c] > p[best]) best = c;
  }
  return best;
}

std::array<double, kStrategyCount> predict_strategy(const SteppingModel& model, int subject,
                                                    const ModelTarget& target) {
  const StrategyModel& s = model.sub_model(subject).strategy;
  if (!finite_target(target)) return prior_strategy(ModelTarget{}, s.turn_in_place_bh);
  if (s.predictor == StrategyPredictor::kPrior || !covers(model, subject, target)) {
    return prior_strategy(target, s.turn_in_place_bh);
  }
  return strategy_probabilities(s, target);
}

StrategyFeatures predict_strategy_features(const SteppingModel& model, int subject,
                                           const ModelTarget& target) {
  const ModelTarget t = finite_target(target) ? target : ModelTarget{};
  StrategyFeatures out = prior_strategy_features(t);
  if (!finite_target(target) || !covers(model, subject, target)) return out;
  const StrategyFeatureModels& f = model.sub_model(subject).strategy_features;
  const TermValues v = target_terms(t);
  const int bin = gamma_bin(t.gamma_deg);
  // Each feature's range as the analysis measures it (docs/model-format.md).
  const std::array<std::array<double, 2>, kStrategyFeatureCount> range = {
      {{0.0, 720.0}, {0.0, 10.0}, {0.0, 180.0}, {0.0, 2.0}, {0.0, 1.0}}};
  std::array<Moments*, kStrategyFeatureCount> slot = {
      &out.extra_rotation_deg, &out.extra_distance_bh, &out.mean_step_rotation_deg,
      &out.step_length_bh, &out.first_step_share};
  for (int i = 0; i < kStrategyFeatureCount; ++i) {
    if (!f[i].fitted) continue;
    slot[i]->mean = clamp_feature(f[i].mean(v), range[i][0], range[i][1]);
    slot[i]->sd = static_cast<float>(f[i].sd_by_bin[bin]);
  }
  return out;
}

const StepStatistics& step_statistics(const SteppingModel& model, int subject) {
  return model.sub_model(subject).step_statistics;
}

std::span<const Exemplar> exemplars(const SteppingModel& model) { return model.exemplar_list(); }

int nearest_exemplars(const SteppingModel& model, const ModelTarget& target, const Foot* foot,
                      int step_count, std::span<int> out) {
  if (!finite_target(target)) return 0;
  const std::span<const Exemplar> list = model.exemplar_list();
  const std::span<const KnnPoint> keys = model.exemplar_keys();
  const double g = target.gamma_deg * kDegToRad;
  const double cg = std::cos(g);
  const double sg = std::sin(g);
  const int cap = static_cast<int>(std::min<std::size_t>(out.size(), kMaxKnnNeighbours));
  std::array<double, kMaxKnnNeighbours> best_d{};
  int found = 0;
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    if (foot != nullptr && list[i].starting_foot != *foot) continue;
    if (step_count > 0 && list[i].step_count != step_count) continue;
    const double d = target_distance2(target, cg, sg, keys[i], model.exemplar_gamma_scale_bh());
    if (cap == 0 || (found == cap && d >= best_d[cap - 1])) continue;
    int j = found < cap ? found++ : cap - 1;
    while (j > 0 && best_d[j - 1] > d) {
      best_d[j] = best_d[j - 1];
      out[j] = out[j - 1];
      --j;
    }
    best_d[j] = d;
    out[j] = i;
  }
  return found;
}

}  // namespace holostep::runtime
