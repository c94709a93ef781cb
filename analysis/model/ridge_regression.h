// Ridge regression with an unpenalised intercept: columns standardised, penalty lambda / 2 *
// sum w^2 on the standardised coefficients, the result on the raw scale. The strategy features,
// the placement and the timing of the model share it.
#pragma once

#include <Eigen/Dense>

namespace holostep::model {

// Coefficients for the columns of `x` (column 0 the intercept, not penalised), one column of the
// result per column of `y`. A constant column other than the intercept gets coefficient 0.
Eigen::MatrixXd ridge(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, double penalty);

}  // namespace holostep::model
