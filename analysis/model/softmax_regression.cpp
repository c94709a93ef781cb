#include "analysis/model/softmax_regression.h"

#include <cmath>

namespace holostep::model {
namespace {

constexpr int kMaxIterations = 200;
constexpr double kStepTolerance = 1e-11;

// Penalised negative log-likelihood at w (standardised scale) and the class probabilities.
double objective(const Eigen::MatrixXd& z, const std::vector<int>& y, const Eigen::MatrixXd& w,
                 double penalty, Eigen::MatrixXd& p) {
  const Eigen::MatrixXd s = z * w.transpose();  // samples x classes
  p.resize(s.rows(), s.cols());
  double loss = 0.0;
  for (Eigen::Index i = 0; i < s.rows(); ++i) {
    const double top = s.row(i).maxCoeff();
    double sum = 0.0;
    for (Eigen::Index k = 0; k < s.cols(); ++k) {
      p(i, k) = std::exp(s(i, k) - top);
      sum += p(i, k);
    }
    p.row(i) /= sum;
    loss += std::log(sum) + top - s(i, y[i]);
  }
  loss += 0.5 * penalty * w.rightCols(w.cols() - 1).squaredNorm();
  return loss;
}

}  // namespace

SoftmaxFit fit_softmax(const Eigen::MatrixXd& x, const std::vector<int>& y, int classes,
                       double penalty, Eigen::MatrixXd* start) {
  const Eigen::Index n = x.rows();
  const Eigen::Index cols = x.cols();
  // Standardise the non-intercept columns; a constant column gets coefficient 0.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(cols);
  Eigen::VectorXd sd = Eigen::VectorXd::Ones(cols);
  std::vector<bool> active(cols, true);
  Eigen::MatrixXd z = x;
  for (Eigen::Index j = 1; j < cols; ++j) {
    mean(j) = x.col(j).mean();
    sd(j) = std::sqrt((x.col(j).array() - mean(j)).square().mean());
    if (!(sd(j) > 1e-12 * std::max(1.0, std::fabs(mean(j))))) {
      active[j] = false;
      sd(j) = 1.0;
      z.col(j).setZero();
    } else {
      z.col(j) = (x.col(j).array() - mean(j)) / sd(j);
    }
  }
  // Free parameters: every (class, column) except class 0's intercept and inactive columns.
  std::vector<std::pair<int, int>> index;
  for (int k = 0; k < classes; ++k) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      if ((k == 0 && j == 0) || !active[j]) continue;
      index.push_back({k, static_cast<int>(j)});
    }
  }
  const int m = static_cast<int>(index.size());
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(classes, cols);
  if (start != nullptr && start->rows() == classes && start->cols() == cols) w = *start;
  for (Eigen::Index j = 0; j < cols; ++j) {
    if (!active[j]) w.col(j).setZero();
  }
  w(0, 0) = 0.0;

  SoftmaxFit fit;
  Eigen::MatrixXd p;
  double loss = objective(z, y, w, penalty, p);
  for (int it = 0; it < kMaxIterations; ++it) {
    fit.iterations = it + 1;
    // Gradient and Hessian over the free parameters.
    Eigen::MatrixXd r = p;  // p - onehot
    for (Eigen::Index i = 0; i < n; ++i) r(i, y[i]) -= 1.0;
    const Eigen::MatrixXd g_full = r.transpose() * z;  // classes x cols
    Eigen::VectorXd g(m);
    for (int a = 0; a < m; ++a) {
      const auto [k, j] = index[a];
      g(a) = g_full(k, j) + (j > 0 ? penalty * w(k, j) : 0.0);
    }
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
    // Blocks (k, l): Z^T diag(p_k (delta_kl - p_l)) Z.
    for (int k = 0; k < classes; ++k) {
      for (int l = k; l < classes; ++l) {
        Eigen::VectorXd d(n);
        for (Eigen::Index i = 0; i < n; ++i) d(i) = p(i, k) * ((k == l ? 1.0 : 0.0) - p(i, l));
        const Eigen::MatrixXd block = z.transpose() * d.asDiagonal() * z;
        for (int a = 0; a < m; ++a) {
          if (index[a].first != k) continue;
          for (int b = 0; b < m; ++b) {
            if (index[b].first != l) continue;
            h(a, b) = block(index[a].second, index[b].second);
            h(b, a) = h(a, b);
          }
        }
      }
    }
    for (int a = 0; a < m; ++a) {
      if (index[a].second > 0) h(a, a) += penalty;
    }
    const Eigen::VectorXd step = -h.ldlt().solve(g);
    if (!step.allFinite()) break;
    // Backtracking: the objective is convex, a halved Newton step always ends up decreasing it.
    double t = 1.0;
    Eigen::MatrixXd w_new = w;
    Eigen::MatrixXd p_new;
    double loss_new = loss;
    for (int half = 0; half < 40; ++half) {
      w_new = w;
      for (int a = 0; a < m; ++a) w_new(index[a].first, index[a].second) += t * step(a);
      loss_new = objective(z, y, w_new, penalty, p_new);
      if (loss_new <= loss + 1e-4 * t * g.dot(step)) break;
      t *= 0.5;
    }
    const double moved = (t * step).cwiseAbs().maxCoeff();
    if (loss_new <= loss) {
      w = w_new;
      p = p_new;
      loss = loss_new;
    }
    if (moved < kStepTolerance) {
      fit.converged = true;
      break;
    }
  }
  if (start != nullptr) *start = w;
  // Back to the raw scale.
  fit.coef = Eigen::MatrixXd::Zero(classes, cols);
  for (int k = 0; k < classes; ++k) {
    double intercept = w(k, 0);
    for (Eigen::Index j = 1; j < cols; ++j) {
      if (!active[j]) continue;
      fit.coef(k, j) = w(k, j) / sd(j);
      intercept -= w(k, j) * mean(j) / sd(j);
    }
    fit.coef(k, 0) = intercept;
  }
  return fit;
}

Eigen::VectorXd softmax_probabilities(const Eigen::MatrixXd& coef, const Eigen::VectorXd& row) {
  Eigen::VectorXd s = coef * row;
  s.array() -= s.maxCoeff();
  s = s.array().exp();
  return s / s.sum();
}

}  // namespace holostep::model
