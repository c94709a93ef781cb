// Quadratic discriminant analysis of the starting foot over (dx_bh, dy_bh), exactly as
// scikit-learn 1.2.1's QuadraticDiscriminantAnalysis(reg_param) fits and predicts
// (../shared/reference/analysis.md §4): classes in np.unique order ("left" < "right"), priors =
// class counts / n, per class the SVD of the centred samples, scalings S^2/(n_k - 1) shrunk as
// (1 - reg)·S^2 + reg, decision d_k(x) = -1/2 (|(x - mu_k) R_k S_k^-1/2|^2 + sum log S_k) + log
// pi_k.
#pragma once

#include <array>
#include <span>
#include <string>

namespace holostep::model {

struct QdaSample {
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  int foot = 0;  // 0 left, 1 right
};

struct QdaClassFit {
  int count = 0;
  double prior = 0.0;
  std::array<double, 2> mean{};
  std::array<std::array<double, 2>, 2> rotation{};  // rotations_[k]: columns are the axes
  std::array<double, 2> scalings{};
};

struct QdaFit {
  bool fitted = false;
  std::string reason;  // why not fitted
  int count = 0;
  std::array<QdaClassFit, 2> classes{};
};

struct QdaSettings {
  double reg_param = 0.0;
  // A class needs this many samples (scikit-learn refuses 1). With reg_param 0 a 2-D class also
  // needs 3 samples and two non-zero singular values above `rank_tolerance` (scikit-learn only
  // warns "Variables are collinear" and then divides by ~0).
  int min_class_count = 2;
  double rank_tolerance = 1e-4;
};

QdaFit fit_qda(std::span<const QdaSample> samples, const QdaSettings& settings);

// Per class: scikit-learn's decision values d_k (classes order), and log P(left)/P(right).
std::array<double, 2> qda_decision(const QdaFit& fit, double dx_bh, double dy_bh);
double qda_logit_left(const QdaFit& fit, double dx_bh, double dy_bh);

}  // namespace holostep::model
