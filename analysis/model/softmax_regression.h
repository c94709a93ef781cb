// Multinomial logistic regression with an L2 penalty, fitted by Newton's method: the smooth
// predictors of the starting foot (two classes), the step count and the strategy. Columns other
// than the intercept are standardised before the fit and the penalty lam/2 * sum(w^2) is on the
// standardised coefficients (lam = 1/C of scikit-learn's LogisticRegression); the intercept of
// class 0 is fixed at 0 and intercepts are not penalised. Coefficients come back on the raw
// scale, so a prediction is softmax_k(sum_j coef[k][j] * x_j).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace holostep::model {

struct SoftmaxFit {
  Eigen::MatrixXd coef;  // classes x columns, raw scale; column 0 is the intercept
  int iterations = 0;
  bool converged = false;
};

// x: samples x columns with column 0 all ones; y: class index 0 .. classes-1 per sample.
// `start` (same shape as coef, standardised scale) warm-starts the Newton iterations; the fit's
// standardised coefficients come back in it.
SoftmaxFit fit_softmax(const Eigen::MatrixXd& x, const std::vector<int>& y, int classes,
                       double penalty, Eigen::MatrixXd* start = nullptr);

// Class probabilities of one row.
Eigen::VectorXd softmax_probabilities(const Eigen::MatrixXd& coef, const Eigen::VectorXd& row);

}  // namespace holostep::model
