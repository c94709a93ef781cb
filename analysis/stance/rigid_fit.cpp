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

namespace {

// Horn (1987): q^T N q = sum cur . (R(q) ref); N is symmetric and traceless. Its characteristic
// polynomial is l^4 + c2 l^2 + c1 l + c0, and `lambda` starts at an upper bound of the largest
// root: the sum of singular values <= sqrt(3) |H|_F, or the caller's bound if lower. From above,
// Newton converges monotonically because the quartic is convex there.
struct Quartic {
  double n[4][4];
  double c2, c1, c0;
  double lambda;

  Quartic(const Eigen::Matrix3d& h, double lambda_upper) {
    const double sxx = h(0, 0), sxy = h(0, 1), sxz = h(0, 2);
    const double syx = h(1, 0), syy = h(1, 1), syz = h(1, 2);
    const double szx = h(2, 0), szy = h(2, 1), szz = h(2, 2);
    const double rows[4][4] = {{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                               {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                               {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                               {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}};
    std::copy(&rows[0][0], &rows[0][0] + 16, &n[0][0]);
    const double frob2 = h.squaredNorm();
    c2 = -2.0 * frob2;
    c1 = -8.0 * h.determinant();
    c0 = Minors(n).det();
    lambda = std::min(std::sqrt(3.0 * frob2), lambda_upper);
  }

  // One Newton step; false when the slope is not positive (no root above: degenerate input).
  bool step(bool& converged) {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    const double dp = (4.0 * l2 + 2.0 * c2) * lambda + c1;
    if (!(dp > 0.0)) return false;
    const double next = lambda - p / dp;
    converged = !(std::abs(next - lambda) > 1e-14 * lambda);
    lambda = next;
    return true;
  }
};

// The eigenvector at the converged root as an unnormalised quaternion (w, x, y, z); false when the
// root is (nearly) double and the SVD must decide. P'(lambda) is the product of the gaps to the
// other eigenvalues, and every column of adj(N - lambda I) is P'(lambda) v v_i: a tiny slope
// means a rotation that is not unique.
bool quaternion_at_root(Quartic& k, double v[4]) {
  const double lambda = k.lambda;
  const double l2 = lambda * lambda;
  const double slope = (4.0 * l2 + 2.0 * k.c2) * lambda + k.c1;
  if (!(slope > kMinRelativeAdjugate * l2 * lambda)) return false;
  double(&n)[4][4] = k.n;
  for (int i = 0; i < 4; ++i) n[i][i] -= lambda;
  // Column 0 of the adjugate needs only the 2x2 minors of rows 2-3; it is |w| * P'(lambda) long,
  // so it is accurate unless the rotation is near a half turn (w ~ 0), where all columns are used.
  const Minors m(n);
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
  return true;
}

Eigen::Matrix3d rotation_at_root(Quartic& k, const Eigen::Matrix3d& h) {
  double v[4];
  if (!quaternion_at_root(k, v)) return best_rotation_svd(h);
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  q.normalize();
  return q.toRotationMatrix();
}

// |q|^2 R(q) d for an unnormalised quaternion q: the direction of R d without a square root.
Eigen::Vector3d rotate_scaled(const double q[4], const Eigen::Vector3d& d) {
  const double w = q[0];
  const Eigen::Vector3d u(q[1], q[2], q[3]);
  return (w * w - u.squaredNorm()) * d + (2.0 * u.dot(d)) * u + (2.0 * w) * u.cross(d);
}

// Newton steps every lane of a batch takes before any test: enough for clouds with a few mm of
// noise (1 step noise-free, 3-4 at 0.5-3 mm); a lane still moving then goes the scalar way.
constexpr int kBatchNewtonSteps = 5;

}  // namespace

Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& h, double lambda_upper) {
  Quartic k(h, lambda_upper);
  if (!(k.lambda > 0.0)) return Eigen::Matrix3d::Identity();
  bool converged = false;
  for (int step = 0; step < kMaxNewtonSteps && !converged; ++step) {
    if (!k.step(converged)) break;
  }
  // Slow convergence means a (nearly) double root: the rotation is not unique, the SVD decides.
  if (!converged) return best_rotation_svd(h);
  return rotation_at_root(k, h);
}

void best_rotated_directions(std::span<const Eigen::Matrix3d> h,
                             std::span<const double> lambda_upper, const Eigen::Vector3d& d,
                             std::span<Eigen::Vector3d> out) {
  constexpr std::size_t kLanes = 4;
  std::size_t i = 0;
  for (; i + kLanes <= h.size(); i += kLanes) {
    // Fixed steps in lockstep: no data-dependent branch, so the four fits overlap.
    Quartic k[kLanes] = {{h[i], lambda_upper[i]},
                         {h[i + 1], lambda_upper[i + 1]},
                         {h[i + 2], lambda_upper[i + 2]},
                         {h[i + 3], lambda_upper[i + 3]}};
    bool converged[kLanes] = {false, false, false, false};
    bool ok[kLanes] = {true, true, true, true};
    for (int step = 0; step < kBatchNewtonSteps; ++step) {
      for (std::size_t l = 0; l < kLanes; ++l) ok[l] = k[l].step(converged[l]) && ok[l];
    }
    for (std::size_t l = 0; l < kLanes; ++l) {
      double q[4];
      if (ok[l] && converged[l] && k[l].lambda > 0.0 && quaternion_at_root(k[l], q)) {
        out[i + l] = rotate_scaled(q, d);
      } else {
        out[i + l] = best_rotation(h[i + l], lambda_upper[i + l]) * d;
      }
    }
  }
  for (; i < h.size(); ++i) out[i] = best_rotation(h[i], lambda_upper[i]) * d;
}

}  // namespace holostep::stance
