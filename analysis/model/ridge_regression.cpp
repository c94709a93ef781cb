#include "analysis/model/ridge_regression.h"

#include <cmath>

namespace holostep::model {

Eigen::MatrixXd ridge(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, double penalty) {
  const Eigen::Index cols = x.cols();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(cols);
  Eigen::VectorXd sd = Eigen::VectorXd::Ones(cols);
  Eigen::MatrixXd z = x;
  for (Eigen::Index j = 1; j < cols; ++j) {
    mean(j) = x.col(j).mean();
    sd(j) = std::sqrt((x.col(j).array() - mean(j)).square().mean());
    if (!(sd(j) > 1e-12)) {
      sd(j) = 0.0;
      z.col(j).setZero();
    } else {
      z.col(j) = (x.col(j).array() - mean(j)) / sd(j);
    }
  }
  Eigen::MatrixXd a = z.transpose() * z;
  for (Eigen::Index j = 1; j < cols; ++j) a(j, j) += penalty;
  a(0, 0) += 1e-12;
  const Eigen::MatrixXd w = a.ldlt().solve(z.transpose() * y);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(cols, y.cols());
  out.row(0) = w.row(0);
  for (Eigen::Index j = 1; j < cols; ++j) {
    if (sd(j) == 0.0) continue;
    out.row(j) = w.row(j) / sd(j);
    out.row(0) -= w.row(j) * (mean(j) / sd(j));
  }
  return out;
}

}  // namespace holostep::model
