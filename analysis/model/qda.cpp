#include "analysis/model/qda.h"

#include <Eigen/Dense>
#include <cmath>

namespace holostep::model {

QdaFit fit_qda(std::span<const QdaSample> samples, const QdaSettings& settings) {
  QdaFit fit;
  fit.count = static_cast<int>(samples.size());
  std::array<int, 2> n{};
  for (const QdaSample& s : samples) ++n[s.foot];
  if (n[0] == 0 || n[1] == 0) {
    fit.reason =
        "one class only (" + std::to_string(n[0]) + " left, " + std::to_string(n[1]) + " right)";
    return fit;
  }
  const int need =
      settings.reg_param > 0.0 ? settings.min_class_count : std::max(settings.min_class_count, 3);
  if (n[0] < need || n[1] < need) {
    fit.reason = "fewer than " + std::to_string(need) + " samples of a class (" +
                 std::to_string(n[0]) + " left, " + std::to_string(n[1]) + " right)";
    return fit;
  }
  for (int k = 0; k < 2; ++k) {
    Eigen::MatrixXd x(n[k], 2);
    int row = 0;
    for (const QdaSample& s : samples) {
      if (s.foot != k) continue;
      x(row, 0) = s.dx_bh;
      x(row, 1) = s.dy_bh;
      ++row;
    }
    const Eigen::RowVector2d mu = x.colwise().mean();
    const Eigen::MatrixXd xc = x.rowwise() - mu;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(xc, Eigen::ComputeThinV);
    const Eigen::Vector2d sv = svd.singularValues();
    if (settings.reg_param == 0.0 && !(sv(1) > settings.rank_tolerance)) {
      fit.reason = std::string("the ") + (k == 0 ? "left" : "right") +
                   " class is collinear (singular value " + std::to_string(sv(1)) +
                   ") and reg_param is 0";
      return fit;
    }
    runtime::QdaClass& c = fit.classes[k];
    c.count = n[k];
    c.prior = static_cast<double>(n[k]) / static_cast<double>(fit.count);
    c.mean = {mu(0), mu(1)};
    const Eigen::Matrix2d v = svd.matrixV();  // = Vt.T = scikit-learn's rotations_[k]
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) c.rotation[i][j] = v(i, j);
      const double s2 = sv(i) * sv(i) / static_cast<double>(n[k] - 1);
      c.scalings[i] = (1.0 - settings.reg_param) * s2 + settings.reg_param;
    }
  }
  fit.fitted = true;
  return fit;
}

}  // namespace holostep::model
