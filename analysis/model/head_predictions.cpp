// The analysis-side predictions of the fitted heads and the documented priors: the same
// formulas as runtime/model/model_queries.cpp (tests/model/runtime_agreement_test.cpp compares
// them on fitted models).
#include <algorithm>
#include <cmath>

#include "analysis/model/model_fit.h"

namespace holostep::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

double sigmoid(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

double dot(const TermSet& terms, const std::vector<double>& coef,
           const std::array<double, kTermCount>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < terms.size(); ++i) s += coef[i] * v[terms[i]];
  return s;
}

}  // namespace

int gamma_bin_of(double gamma_deg) {
  if (!std::isfinite(gamma_deg)) return 0;
  const double k = std::floor((gamma_deg + 22.5) / 45.0);
  const double m = std::fmod(k, 8.0);
  return static_cast<int>(m < 0.0 ? m + 8.0 : m);
}

int most_likely_count(const CountProbabilities& p) {
  int best = 0;
  for (int c = 1; c <= kMaxCount; ++c) {
    if (p[c] > p[best]) best = c;
  }
  return best;
}

double prior_logit_left(double dx, double gamma_deg) {
  return -20.0 * dx + 1.0 * std::sin(gamma_deg * kDegToRad);
}

CountProbabilities prior_count(double dx, double dy, double gamma_deg) {
  const double mu = 1.6 + 3.0 * std::sqrt(dx * dx + dy * dy) +
                    1.8 * std::fabs(std::sin(0.5 * gamma_deg * kDegToRad));
  CountProbabilities p{};
  double sum = 0.0;
  for (int c = 1; c <= kMaxCount; ++c) {
    const double z = (c - mu) / 0.6;
    p[c] = std::exp(-0.5 * z * z);
    sum += p[c];
  }
  for (double& v : p) v /= sum;
  return p;
}

double head_p_left(const FootHead& h, double dx, double dy, double gamma_deg) {
  const double prior = prior_logit_left(dx, gamma_deg);
  switch (h.kind) {
    case FootHead::Kind::kPrior:
      return sigmoid(prior);
    case FootHead::Kind::kLogistic:
      return sigmoid(dot(h.terms, h.coef, target_terms(dx, dy, gamma_deg * kDegToRad)));
    case FootHead::Kind::kQda:
    case FootHead::Kind::kQdaShrunk: {
      const QdaFit& bin = h.qda[gamma_bin_of(gamma_deg)];
      if (!bin.fitted) return sigmoid(prior);
      const double q = qda_logit_left(bin, dx, dy);
      if (h.kind == FootHead::Kind::kQda) return sigmoid(q);
      const double w = h.prior_episodes / (bin.count + h.prior_episodes);
      return sigmoid((1.0 - w) * q + w * prior);
    }
  }
  return 0.5;
}

CountProbabilities head_count(const CountHead& h, double dx, double dy, double gamma_deg) {
  CountProbabilities p{};
  switch (h.kind) {
    case CountHead::Kind::kPrior:
      return prior_count(dx, dy, gamma_deg);
    case CountHead::Kind::kPerBin:
      return h.per_bin[gamma_bin_of(gamma_deg)];
    case CountHead::Kind::kKnn: {
      // As runtime/model: points decoded as integer * unit, gamma * pi / 180.
      const double g = gamma_deg * kDegToRad;
      const double s2 = h.knn_gamma_scale_bh * h.knn_gamma_scale_bh;
      std::vector<std::pair<double, int>> d;
      d.reserve(h.knn_points.size());
      for (std::size_t i = 0; i < h.knn_points.size(); ++i) {
        const auto& q = h.knn_points[i];
        const double px = q[0] * kKnnPositionUnit_bh;
        const double py = q[1] * kKnnPositionUnit_bh;
        const double pg = q[2] * kKnnHeadingUnit_deg * kPi / 180.0;
        const double dc = std::cos(g) - std::cos(pg);
        const double ds = std::sin(g) - std::sin(pg);
        d.push_back({(dx - px) * (dx - px) + (dy - py) * (dy - py) + s2 * (dc * dc + ds * ds),
                     static_cast<int>(i)});
      }
      const int k = std::min<int>(h.knn_k, static_cast<int>(d.size()));
      std::partial_sort(d.begin(), d.begin() + k, d.end());
      for (int j = 0; j < k; ++j) p[static_cast<int>(h.knn_points[d[j].second][3])] += 1.0 / k;
      return p;
    }
    case CountHead::Kind::kMultinomial: {
      const auto v = target_terms(dx, dy, gamma_deg * kDegToRad);
      std::vector<double> s(h.classes.size());
      double top = -1e300;
      for (std::size_t i = 0; i < s.size(); ++i) {
        s[i] = dot(h.terms, h.coef[i], v);
        top = std::max(top, s[i]);
      }
      double sum = 0.0;
      for (double& v2 : s) {
        v2 = std::exp(v2 - top);
        sum += v2;
      }
      for (std::size_t i = 0; i < s.size(); ++i) p[h.classes[i]] = s[i] / sum;
      return p;
    }
  }
  return p;
}

std::array<double, 3> head_strategy(const StrategyHead& h, double dx, double dy, double gamma_deg) {
  switch (h.kind) {
    case StrategyHead::Kind::kPrior:
      if (std::hypot(dx, dy) < h.turn_in_place_bh) return {0.0, 0.0, 1.0};
      return {0.15, 0.75, 0.10};
    case StrategyHead::Kind::kPerBin:
      return h.per_bin[gamma_bin_of(gamma_deg)];
    case StrategyHead::Kind::kSoftmax: {
      const auto v = target_terms(dx, dy, gamma_deg * kDegToRad);
      std::array<double, 3> s{};
      for (int i = 0; i < 3; ++i) s[i] = dot(h.terms, h.coef[i], v);
      const double top = std::max({s[0], s[1], s[2]});
      double sum = 0.0;
      for (double& x : s) {
        x = std::exp(x - top);
        sum += x;
      }
      for (double& x : s) x /= sum;
      return s;
    }
  }
  return {0.0, 0.0, 1.0};
}

}  // namespace holostep::model
