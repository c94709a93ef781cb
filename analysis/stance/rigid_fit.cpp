#include "analysis/stance/rigid_fit.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/stance/simd_pair.h"

namespace holostep::stance {
namespace {

// Below this separation of the two largest eigenvalues (relative, through the adjugate's size)
// the dominant eigenvector is not resolved to ~1e-10 and the SVD decides.
constexpr double kMinRelativeAdjugate = 1e-6;
constexpr int kMaxNewtonSteps = 60;

// The twelve 2x2 minors of a 4x4 matrix a that its determinant and adjugate are built from:
// s from rows 0-1, c from rows 2-3 (Laplace expansion along the first two rows).
// T is double, or Pair for two clouds side by side (the same operations per lane).
template <class T>
struct Minors {
  T s0, s1, s2, s3, s4, s5;
  T c0, c1, c2, c3, c4, c5;

  explicit Minors(const T a[4][4])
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

  T det() const { return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0; }

  // Column 0 of adj(a) (= row 0 for a symmetric a): needs only the c minors.
  void adjugate_column0(const T a[4][4], T v[4]) const {
    v[0] = a[1][1] * c5 - a[1][2] * c4 + a[1][3] * c3;
    v[1] = -a[1][0] * c5 + a[1][2] * c2 - a[1][3] * c1;
    v[2] = a[1][0] * c4 - a[1][1] * c2 + a[1][3] * c0;
    v[3] = -a[1][0] * c3 + a[1][1] * c1 - a[1][2] * c0;
  }

  // adj(a) = det(a) a^-1; adj[0] is adjugate_column0 read as a row.
  void adjugate(const T a[4][4], T adj[4][4]) const {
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
template <class T>
struct Quartic {
  T n[4][4];
  T c2, c1, c0;
  T lambda;

  Quartic() = default;
  // h row-major; `start` = min(sqrt(3 |H|_F^2), bound), taken per lane by the caller.
  Quartic(const T h[3][3], T frob2) {
    const T sxx = h[0][0], sxy = h[0][1], sxz = h[0][2];
    const T syx = h[1][0], syy = h[1][1], syz = h[1][2];
    const T szx = h[2][0], szy = h[2][1], szz = h[2][2];
    const T rows[4][4] = {{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                          {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                          {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                          {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) n[i][j] = rows[i][j];
    }
    const T det = sxx * (syy * szz - syz * szy) - sxy * (syx * szz - syz * szx) +
                  sxz * (syx * szy - syy * szx);
    c2 = -2.0 * frob2;
    c1 = -8.0 * det;
    c0 = Minors<T>(n).det();
  }
};

// The entries and squared Frobenius norm of h, in one fixed order for both routes.
void entries(const Eigen::Matrix3d& h, double e[3][3], double& frob2) {
  frob2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      e[i][j] = h(i, j);
      frob2 += e[i][j] * e[i][j];
    }
  }
}

Quartic<double> scalar_quartic(const Eigen::Matrix3d& h, double lambda_upper) {
  double e[3][3];
  double frob2 = 0.0;
  entries(h, e, frob2);
  Quartic<double> k(e, frob2);
  k.lambda = std::min(std::sqrt(3.0 * frob2), lambda_upper);
  return k;
}

// One Newton step from above. `ok`: the slope was positive (else no root above: degenerate
// input); `converged`: the step moved lambda by at most 1e-14 of itself.
template <class T>
void newton_step(Quartic<T>& k, T& slope, T& moved_by, T& next) {
  const T l2 = k.lambda * k.lambda;
  const T p = (l2 + k.c2) * l2 + k.c1 * k.lambda + k.c0;
  slope = (4.0 * l2 + 2.0 * k.c2) * k.lambda + k.c1;
  next = k.lambda - p / slope;
  moved_by = abs_of(next - k.lambda);
}

// Scalar step: false (lambda kept) when the slope is not positive.
bool step(Quartic<double>& k, bool& converged) {
  double slope = 0.0;
  double moved = 0.0;
  double next = 0.0;
  newton_step(k, slope, moved, next);
  if (!(slope > 0.0)) return false;
  converged = !(moved > 1e-14 * k.lambda);
  k.lambda = next;
  return true;
}

// The eigenvector at the converged root as an unnormalised quaternion (w, x, y, z); false when the
// root is (nearly) double and the SVD must decide. P'(lambda) is the product of the gaps to the
// other eigenvalues, and every column of adj(N - lambda I) is P'(lambda) v v_i: a tiny slope
// means a rotation that is not unique.
bool quaternion_at_root(Quartic<double>& k, double v[4]) {
  const double lambda = k.lambda;
  const double l2 = lambda * lambda;
  const double slope = (4.0 * l2 + 2.0 * k.c2) * lambda + k.c1;
  if (!(slope > kMinRelativeAdjugate * l2 * lambda)) return false;
  double(&n)[4][4] = k.n;
  for (int i = 0; i < 4; ++i) n[i][i] -= lambda;
  // Column 0 of the adjugate needs only the 2x2 minors of rows 2-3; it is |w| * P'(lambda) long,
  // so it is accurate unless the rotation is near a half turn (w ~ 0), where all columns are used.
  const Minors<double> m(n);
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

Eigen::Matrix3d rotation_at_root(Quartic<double>& k, const Eigen::Matrix3d& h) {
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
  Quartic<double> k = scalar_quartic(h, lambda_upper);
  if (!(k.lambda > 0.0)) return Eigen::Matrix3d::Identity();
  bool converged = false;
  for (int n = 0; n < kMaxNewtonSteps && !converged; ++n) {
    if (!step(k, converged)) break;
  }
  // Slow convergence means a (nearly) double root: the rotation is not unique, the SVD decides.
  if (!converged) return best_rotation_svd(h);
  return rotation_at_root(k, h);
}

namespace {

// Two clouds' quartics side by side: lane l of every entry is cloud l's scalar quartic.
Quartic<Pair> pair_quartic(const Eigen::Matrix3d& h0, const Eigen::Matrix3d& h1, double upper0,
                           double upper1) {
  double e0[3][3];
  double e1[3][3];
  double f0 = 0.0;
  double f1 = 0.0;
  entries(h0, e0, f0);
  entries(h1, e1, f1);
  Pair e[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e[i][j] = Pair{e0[i][j], e1[i][j]};
  }
  Quartic<Pair> k(e, Pair{f0, f1});
  k.lambda = Pair{std::min(std::sqrt(3.0 * f0), upper0), std::min(std::sqrt(3.0 * f1), upper1)};
  return k;
}

Quartic<double> lane_of(const Quartic<Pair>& k, int l) {
  Quartic<double> out;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out.n[i][j] = k.n[i][j][l];
  }
  out.c2 = k.c2[l];
  out.c1 = k.c1[l];
  out.c0 = k.c0[l];
  out.lambda = k.lambda[l];
  return out;
}

// quaternion_at_root on both lanes: `good` marks the lanes where the column-0 route holds (the
// others take the scalar route, which may use every column or the SVD).
void pair_quaternions(Quartic<Pair> k, Pair v[4], PairMask& good) {
  const Pair lambda = k.lambda;
  const Pair l2 = lambda * lambda;
  const Pair slope = (4.0 * l2 + 2.0 * k.c2) * lambda + k.c1;
  const PairMask unique = slope > kMinRelativeAdjugate * l2 * lambda;
  for (int i = 0; i < 4; ++i) k.n[i][i] -= lambda;
  const Minors<Pair> m(k.n);
  m.adjugate_column0(k.n, v);
  const Pair col0 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
  good = unique & (col0 >= 0.25 * slope * slope);
}

// rotate_scaled on both lanes.
void pair_rotate_scaled(const Pair q[4], const Eigen::Vector3d& d, Eigen::Vector3d out[2]) {
  const Pair w = q[0];
  const Pair ux = q[1], uy = q[2], uz = q[3];
  const Pair uu = ux * ux + uy * uy + uz * uz;
  const Pair ud = ux * d[0] + uy * d[1] + uz * d[2];
  const Pair a = w * w - uu;
  const Pair b = 2.0 * ud;
  const Pair c = 2.0 * w;
  const Pair x = a * d[0] + b * ux + c * (uy * d[2] - uz * d[1]);
  const Pair y = a * d[1] + b * uy + c * (uz * d[0] - ux * d[2]);
  const Pair z = a * d[2] + b * uz + c * (ux * d[1] - uy * d[0]);
  for (int l = 0; l < 2; ++l) out[l] = Eigen::Vector3d(x[l], y[l], z[l]);
}

}  // namespace

namespace {

// Eight clouds at a time, as four pairs whose Newton steps interleave: fixed steps in lockstep,
// no data-dependent branch, so the fits' dependency chains overlap in the CPU (measured: 54 ns
// per fit with four scalar lanes, 38 with four pairs).
constexpr std::size_t kPairs = 4;
constexpr std::size_t kBatch = 2 * kPairs;

void directions_batch(const Eigen::Matrix3d* h, const double* lambda_upper,
                      const Eigen::Vector3d& d, Eigen::Vector3d* out) {
  Quartic<Pair> k[kPairs];
  for (std::size_t p = 0; p < kPairs; ++p) {
    k[p] = pair_quartic(h[2 * p], h[2 * p + 1], lambda_upper[2 * p], lambda_upper[2 * p + 1]);
  }
  PairMask ok[kPairs];
  PairMask converged[kPairs] = {};
  for (auto& m : ok) m = ~PairMask{};
  for (int n = 0; n < kBatchNewtonSteps; ++n) {
    for (std::size_t p = 0; p < kPairs; ++p) {
      Pair slope;
      Pair moved;
      Pair next;
      newton_step(k[p], slope, moved, next);
      ok[p] &= slope > 0.0;
      converged[p] = ~(moved > 1e-14 * k[p].lambda);
      k[p].lambda = next;
    }
  }
  for (std::size_t p = 0; p < kPairs; ++p) ok[p] &= converged[p] & (k[p].lambda > 0.0);
  for (std::size_t p = 0; p < kPairs; ++p) {
    Pair q[4];
    PairMask good;
    pair_quaternions(k[p], q, good);
    Eigen::Vector3d dir[2];
    pair_rotate_scaled(q, d, dir);
    for (int l = 0; l < 2; ++l) {
      const std::size_t c = 2 * p + static_cast<std::size_t>(l);
      if (ok[p][l] != 0 && good[l] != 0) {
        out[c] = dir[l];
        continue;
      }
      // A lane still moving, degenerate, or needing more than column 0: the scalar route.
      Quartic<double> one = lane_of(k[p], l);
      double v[4];
      if (ok[p][l] != 0 && quaternion_at_root(one, v)) {
        out[c] = rotate_scaled(v, d);
      } else {
        out[c] = best_rotation(h[c], lambda_upper[c]) * d;
      }
    }
  }
}

}  // namespace

void best_rotated_directions(std::span<const Eigen::Matrix3d> h,
                             std::span<const double> lambda_upper, const Eigen::Vector3d& d,
                             std::span<Eigen::Vector3d> out) {
  std::size_t i = 0;
  for (; i + kBatch <= h.size(); i += kBatch) {
    directions_batch(&h[i], &lambda_upper[i], d, &out[i]);
  }
  if (i == h.size()) return;
  // The tail as one more batch, padded with copies of its last cloud.
  Eigen::Matrix3d th[kBatch];
  double tu[kBatch];
  Eigen::Vector3d to[kBatch];
  for (std::size_t l = 0; l < kBatch; ++l) {
    const std::size_t c = std::min(i + l, h.size() - 1);
    th[l] = h[c];
    tu[l] = lambda_upper[c];
  }
  directions_batch(th, tu, d, to);
  for (std::size_t c = i; c < h.size(); ++c) out[c] = to[c - i];
}

}  // namespace holostep::stance
