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

#include "runtime/model/predictors.h"

namespace holostep::model {

struct QdaSample {
  double dx_bh = 0.0;
  double dy_bh = 0.0;
  int foot = 0;  // 0 left, 1 right
};

// The fitted bin is the runtime's own (runtime/model/stepping_model.h: fitted, count, classes
// with count, prior, mean, rotation, scalings), so the runtime's decision function
// (runtime/model/predictors.h) is the only one; `reason` says why a bin is not fitted.
struct QdaFit : runtime::QdaBin {
  std::string reason;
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

// Per class: scikit-learn's decision values d_k (classes order), and log P(left)/P(right): the
// runtime's definitions.
using runtime::qda_decision;
using runtime::qda_logit_left;

}  // namespace holostep::model
