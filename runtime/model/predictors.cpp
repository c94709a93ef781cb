#include "runtime/model/predictors.h"

#include <algorithm>
#include <cmath>

#include "runtime/model/model_priors.h"

namespace holostep::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// Softmax of in into out (same size).
void softmax(std::span<const double> in, std::span<double> out) {
  double top = in[0];
  for (std::size_t i = 1; i < in.size(); ++i) top = std::max(top, in[i]);
  double sum = 0.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    out[i] = std::exp(in[i] - top);
    sum += out[i];
  }
  for (std::size_t i = 0; i < in.size(); ++i) out[i] /= sum;
}

// The grid's weights at t, normalised to sum 1 (a grid node's weights never all vanish: the
// loader checks).
void normalised_grid(const TargetGrid& g, const ModelTarget& t, std::span<double> out) {
  grid_values(g, t.dx_bh, t.dy_bh, t.gamma_deg, out);
  double sum = 0.0;
  for (int i = 0; i < g.width; ++i) sum += out[i];
  if (!(sum > 0.0)) {
    for (int i = 0; i < g.width; ++i) out[i] = 1.0 / g.width;
    return;
  }
  for (int i = 0; i < g.width; ++i) out[i] /= sum;
}

}  // namespace

double logistic(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

TermValues target_terms(const ModelTarget& t) {
  return compute_terms(t.dx_bh, t.dy_bh, t.gamma_deg * kDegToRad);
}

Foot same_side_foot(const ModelTarget& t) {
  if (t.dx_bh > 1e-9) return Foot::kRight;
  if (t.dx_bh < -1e-9) return Foot::kLeft;
  return t.gamma_deg >= 0.0 ? Foot::kLeft : Foot::kRight;
}

std::array<double, 2> qda_decision(const QdaBin& bin, double dx_bh, double dy_bh) {
  std::array<double, 2> d{};
  for (int k = 0; k < 2; ++k) {
    const QdaClass& c = bin.classes[k];
    const double x0 = dx_bh - c.mean[0];
    const double x1 = dy_bh - c.mean[1];
    double norm2 = 0.0;
    double log_det = 0.0;
    for (int j = 0; j < 2; ++j) {
      // sklearn: X2 = (x - mu) @ (R * S ** -0.5); norm2 = sum(X2 ** 2)
      const double inv_sqrt = 1.0 / std::sqrt(c.scalings[j]);
      const double z = x0 * (c.rotation[0][j] * inv_sqrt) + x1 * (c.rotation[1][j] * inv_sqrt);
      norm2 += z * z;
      log_det += std::log(c.scalings[j]);
    }
    d[k] = -0.5 * (norm2 + log_det) + std::log(c.prior);
  }
  return d;
}

double qda_logit_left(const QdaBin& bin, double dx_bh, double dy_bh) {
  const std::array<double, 2> d = qda_decision(bin, dx_bh, dy_bh);
  return d[0] - d[1];
}

KnnPoint knn_point(double dx_bh, double dy_bh, double gamma_rad, int count) {
  KnnPoint k;
  k.dx_bh = dx_bh;
  k.dy_bh = dy_bh;
  k.gamma_rad = gamma_rad;
  k.count = count;
  k.cos_g = std::cos(gamma_rad);
  k.sin_g = std::sin(gamma_rad);
  return k;
}

double target_distance2(const ModelTarget& t, double cos_g, double sin_g, const KnnPoint& p,
                        double gamma_scale_bh) {
  const double ddx = t.dx_bh - p.dx_bh;
  const double ddy = t.dy_bh - p.dy_bh;
  const double dc = cos_g - p.cos_g;
  const double ds = sin_g - p.sin_g;
  return ddx * ddx + ddy * ddy + gamma_scale_bh * gamma_scale_bh * (dc * dc + ds * ds);
}

double starting_foot_p_left(const StartingFootModel& f, const ModelTarget& target) {
  const double prior = prior_logit_left(target);
  switch (f.predictor) {
    case FootPredictor::kPrior:
      return logistic(prior);
    case FootPredictor::kLogistic:
      return logistic(f.logit(target_terms(target)));
    case FootPredictor::kSameSide:
      return same_side_foot(target) == Foot::kLeft ? f.p_same : 1.0 - f.p_same;
    case FootPredictor::kGrid: {
      double p = 0.5;
      grid_values(f.grid, target.dx_bh, target.dy_bh, target.gamma_deg, std::span<double>(&p, 1));
      return std::clamp(p, 0.0, 1.0);
    }
    case FootPredictor::kQda:
    case FootPredictor::kQdaShrunk:
      break;
  }
  const QdaBin& bin = f.qda[gamma_bin(target.gamma_deg)];
  if (!bin.fitted) return logistic(prior);
  const double qda = qda_logit_left(bin, target.dx_bh, target.dy_bh);
  if (f.predictor == FootPredictor::kQda) return logistic(qda);
  const double w = f.prior_episodes / (bin.count + f.prior_episodes);
  return logistic((1.0 - w) * qda + w * prior);
}

void step_count_probabilities(const StepCountModel& s, const ModelTarget& target,
                              std::span<double, kMaxStepCount + 1> p) {
  std::fill(p.begin(), p.end(), 0.0);
  switch (s.predictor) {
    case CountPredictor::kPrior:
      prior_step_count(target, p);
      return;
    case CountPredictor::kPerBin: {
      const CountDistribution& d = s.per_bin[gamma_bin(target.gamma_deg)];
      std::copy(d.begin(), d.end(), p.begin());
      return;
    }
    case CountPredictor::kKnn: {
      const double g = target.gamma_deg * kDegToRad;
      const double cg = std::cos(g);
      const double sg = std::sin(g);
      const int k = std::min<int>(s.knn_k, static_cast<int>(s.knn_points.size()));
      std::array<double, kMaxKnnNeighbours> best_d{};
      std::array<int, kMaxKnnNeighbours> best_i{};
      int found = 0;
      for (int i = 0; i < static_cast<int>(s.knn_points.size()); ++i) {
        const double d = target_distance2(target, cg, sg, s.knn_points[i], s.knn_gamma_scale_bh);
        if (found == k && d >= best_d[k - 1]) continue;
        int j = found < k ? found++ : k - 1;
        // Strictly farther neighbours move down; an equal distance keeps the earlier point first.
        while (j > 0 && best_d[j - 1] > d) {
          best_d[j] = best_d[j - 1];
          best_i[j] = best_i[j - 1];
          --j;
        }
        best_d[j] = d;
        best_i[j] = i;
      }
      for (int j = 0; j < found; ++j) p[s.knn_points[best_i[j]].count] += 1.0 / found;
      return;
    }
    case CountPredictor::kMultinomial: {
      const TermValues v = target_terms(target);
      std::array<double, kMaxStepCount + 1> score{};
      for (int i = 0; i < s.class_count; ++i) score[i] = s.class_score[i](v);
      std::array<double, kMaxStepCount + 1> prob{};
      softmax(std::span<const double>(score.data(), s.class_count),
              std::span<double>(prob.data(), s.class_count));
      for (int i = 0; i < s.class_count; ++i) p[s.classes[i]] = prob[i];
      return;
    }
    case CountPredictor::kGrid: {
      std::array<double, kMaxGridWidth> w{};
      normalised_grid(s.grid, target, w);
      for (int i = 0; i < s.class_count; ++i) p[s.classes[i]] = w[i];
      return;
    }
  }
}

StrategyDistribution strategy_probabilities(const StrategyModel& s, const ModelTarget& target) {
  switch (s.predictor) {
    case StrategyPredictor::kPrior:
      return prior_strategy(target, s.turn_in_place_bh);
    case StrategyPredictor::kPerBin:
      return s.per_bin[gamma_bin(target.gamma_deg)];
    case StrategyPredictor::kSoftmax: {
      const TermValues v = target_terms(target);
      std::array<double, kStrategyCount> score{};
      for (int i = 0; i < kStrategyCount; ++i) score[i] = s.score[i](v);
      std::array<double, kStrategyCount> p{};
      softmax(score, p);
      return p;
    }
    case StrategyPredictor::kGrid: {
      std::array<double, kMaxGridWidth> w{};
      normalised_grid(s.grid, target, w);
      return {w[0], w[1], w[2]};
    }
  }
  return prior_strategy(target, s.turn_in_place_bh);
}

}  // namespace holostep::runtime
