#include "analysis/stance/rigid_fit.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace holostep::stance {
namespace {

// Below this separation of the two largest eigenvalues (relative, through the adjugate's size)
// the dominant eigenvector is not resolved to ~1e-10 and the SVD decides.
constexpr double kMinRelativeAdjugate = 1e-6;
constexpr int kMaxNewtonSteps = 60;

// The twelve 2x2 minors of a 4x4 matrix a that its determinant and adjugate are built from:
// s from rows 0-1, c from rows 2-3 (Laplace expansion along the first two rows).
struct Minors {
  double s0, s1, s2, s3, s4, s5;
  double c0, c1, c2, c3, c4, c5;

  explicit Minors(const double a[4][4])
      : s0(a[0][0] * a[1][1] - a[1][0] * a[0][1]),
        s1(a[0][0] * a[1][2] - a[1][0] * a[0][2]),
        s2(a[0][0] * a[1][3] - a[1][0] * a[0][3]),
        s3(a[0][1] * a[1][2] - a[1][1] * a[0][2]),
        s4(a[0][1] * a[1][3] - a[1][1] * a[0][3]),
        s5(a[0][2] * a[1][3] - a[1][2] * a[0][3]),
        c0(a[2][0] * a[3][1] - a[3][0] * a[2][1]),
        c1(a[2][0] * a[3][2] - a[3][0] * a[2][2]),
        c2(a[2][0] * a[3][3] - a[3][0] * a[2][3]),
        c3(a[2][1] * a[3][2] - a[3][1] * a[2][2]),
        c4(a[2][1] * a[3][3] - a[3][1] * a[2][3]),
        c5(a[2][2] * a[3][3] - a[3][2] * a[2][3]) {}

  double det() const { return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0; }

  // Column 0 of adj(a) (= row 0 for a symmetric a): needs only the c minors.
  void adjugate_column0(const double a[4][4], double v[4]) const {
    v[0] = a[1][1] * c5 - a[1][2] * c4 + a[1][3] * c3;
    v[1] = -a[1][0] * c5 + a[1][2] * c2 - a[1][3] * c1;
    v[2] = a[1][0] * c4 - a[1][1] * c2 + a[1][3] * c0;
    v[3] = -a[1][0] * c3 + a[1][1] * c1 - a[1][2] * c0;
  }

  // adj(a) = det(a) a^-1; adj[0] is adjugate_column0 read as a row.
  void adjugate(const double a[4][4], double adj[4][4]) const {
    adj[0][0] = a[1][1] * c5 - a[1][2] * c4 + a[1][3] * c3;
    adj[0][1] = -a[0][1] * c5 + a[0][2] * c4 - a[0][3] * c3;
    adj[0][2] = a[3][1] * s5 - a[3][2] * s4 + a[3][3] * s3;
    adj[0][3] = -a[2][1] * s5 + a[2][2] * s4 - a[2][3] * s3;
    adj[1][0] = -a[1][0] * c5 + a[1][2] * c2 - a[1][3] * c1;
    adj[1][1] = a[0][0] * c5 - a[0][2] * c2 + a[0][3] * c1;
    adj[1][2] = -a[3][0] * s5 + a[3][2] * s2 - a[3][3] * s1;
    adj[1][3] = a[2][0] * s5 - a[2][2] * s2 + a[2][3] * s1;
    adj[2][0] = a[1][0] * c4 - a[1][1] * c2 + a[1][3] * c0;
    adj[2][1] = -a[0][0] * c4 + a[0][1] * c2 - a[0][3] * c0;
    adj[2][2] = a[3][0] * s4 - a[3][1] * s2 + a[3][3] * s0;
    adj[2][3] = -a[2][0] * s4 + a[2][1] * s2 - a[2][3] * s0;
    adj[3][0] = -a[1][0] * c3 + a[1][1] * c1 - a[1][2] * c0;
    adj[3][1] = a[0][0] * c3 - a[0][1] * c1 + a[0][2] * c0;
    adj[3][2] = -a[3][0] * s3 + a[3][1] * s1 - a[3][2] * s0;
    adj[3][3] = a[2][0] * s3 - a[2][1] * s1 + a[2][2] * s0;
  }
};

}  // namespace

Eigen::Matrix3d best_rotation_svd(const Eigen::Matrix3d& h) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& h, double lambda_upper) {
  const double sxx = h(0, 0), sxy = h(0, 1), sxz = h(0, 2);
  const double syx = h(1, 0), syy = h(1, 1), syz = h(1, 2);
  const double szx = h(2, 0), szy = h(2, 1), szz = h(2, 2);
  // Horn (1987): q^T N q = sum cur . (R(q) ref); N is symmetric and traceless.
  double n[4][4] = {{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                    {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                    {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                    {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}};
  // Characteristic polynomial l^4 + c2 l^2 + c1 l + c0.
  const double frob2 = h.squaredNorm();
  const double c2 = -2.0 * frob2;
  const double c1 = -8.0 * h.determinant();
  const double c0 = Minors(n).det();
  // The largest eigenvalue is at most the sum of singular values <= sqrt(3) |H|_F, and at most the
  // caller's bound; from above, Newton converges monotonically because the quartic is convex there.
  double lambda = std::min(std::sqrt(3.0 * frob2), lambda_upper);
  if (!(lambda > 0.0)) return Eigen::Matrix3d::Identity();
  bool converged = false;
  for (int step = 0; step < kMaxNewtonSteps && !converged; ++step) {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    const double dp = (4.0 * l2 + 2.0 * c2) * lambda + c1;
    if (!(dp > 0.0)) break;
    const double next = lambda - p / dp;
    converged = !(std::abs(next - lambda) > 1e-14 * lambda);
    lambda = next;
  }
  // Slow convergence means a (nearly) double root: the rotation is not unique, the SVD decides.
  if (!converged) return best_rotation_svd(h);
  // P'(lambda) is the product of the gaps to the other eigenvalues, and every column of
  // adj(N - lambda I) is P'(lambda) v v_i: a tiny slope means a (nearly) double root, a rotation
  // that is not unique, and the SVD decides.
  const double l2 = lambda * lambda;
  const double slope = (4.0 * l2 + 2.0 * c2) * lambda + c1;
  if (!(slope > kMinRelativeAdjugate * l2 * lambda)) return best_rotation_svd(h);
  for (int i = 0; i < 4; ++i) n[i][i] -= lambda;
  // Column 0 of the adjugate needs only the 2x2 minors of rows 2-3; it is |w| * P'(lambda) long,
  // so it is accurate unless the rotation is near a half turn (w ~ 0), where all columns are used.
  const Minors m(n);
  double v[4];
  m.adjugate_column0(n, v);
  const double col0 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
  if (!(col0 >= 0.25 * slope * slope)) {
    double adj[4][4];
    m.adjugate(n, adj);
    double best_norm2 = -1.0;
    for (int row = 0; row < 4; ++row) {
      const double norm2 = adj[row][0] * adj[row][0] + adj[row][1] * adj[row][1] +
                           adj[row][2] * adj[row][2] + adj[row][3] * adj[row][3];
      if (norm2 > best_norm2) {
        best_norm2 = norm2;
        std::copy(adj[row], adj[row] + 4, v);
      }
    }
  }
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace holostep::stance
