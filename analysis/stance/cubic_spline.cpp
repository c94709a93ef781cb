#include "analysis/stance/cubic_spline.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace holostep::stance {

namespace {

io::ReadError spline_error(std::string where, std::string reason) {
  return io::ReadError{"", std::move(where), std::move(reason)};
}

// LAPACK dgtsv for one right-hand side (Gaussian elimination with partial pivoting on a
// tridiagonal matrix), same operation order as the reference routine scipy's solve_banded calls.
// dl: sub-diagonal (n-1), d: diagonal (n), du: super-diagonal (n-1); b is overwritten by x.
bool solve_tridiagonal_like_dgtsv(std::vector<double>& dl, std::vector<double>& d,
                                  std::vector<double>& du, std::vector<double>& b) {
  const std::size_t n = d.size();
  if (n == 0) {
    return true;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (std::abs(d[i]) >= std::abs(dl[i])) {
      if (d[i] == 0.0) {
        return false;
      }
      const double fact = dl[i] / d[i];
      d[i + 1] = d[i + 1] - fact * du[i];
      b[i + 1] = b[i + 1] - fact * b[i];
      dl[i] = 0.0;
    } else {
      // Row interchange; dl[i] becomes the second super-diagonal fill-in.
      const double fact = d[i] / dl[i];
      d[i] = dl[i];
      double temp = d[i + 1];
      d[i + 1] = du[i] - fact * temp;
      if (i + 2 < n) {
        dl[i] = du[i + 1];
        du[i + 1] = -fact * dl[i];
      }
      du[i] = temp;
      temp = b[i];
      b[i] = b[i + 1];
      b[i + 1] = temp - fact * b[i + 1];
    }
  }
  if (d[n - 1] == 0.0) {
    return false;
  }
  b[n - 1] = b[n - 1] / d[n - 1];
  if (n == 1) {
    return true;
  }
  b[n - 2] = (b[n - 2] - du[n - 2] * b[n - 1]) / d[n - 2];
  for (std::size_t i = n - 2; i-- > 0;) {
    b[i] = (b[i] - du[i] * b[i + 1] - dl[i] * b[i + 2]) / d[i];
  }
  return true;
}

// 3×3 solve in LAPACK dgetrf/dgetrs order (partial pivoting, reciprocal column scaling), for
// scipy's 3-knot parabola, which it solves with scipy.linalg.solve.
bool solve3_like_dgesv(double m[3][3], double rhs[3]) {
  int pivot[3];
  for (int k = 0; k < 3; ++k) {
    int p = k;
    for (int i = k + 1; i < 3; ++i) {
      if (std::abs(m[i][k]) > std::abs(m[p][k])) {
        p = i;
      }
    }
    pivot[k] = p;
    if (m[p][k] == 0.0) {
      return false;
    }
    if (p != k) {
      std::swap(m[k], m[p]);
    }
    if (std::abs(m[k][k]) >= DBL_MIN) {
      const double r = 1.0 / m[k][k];
      for (int i = k + 1; i < 3; ++i) {
        m[i][k] = m[i][k] * r;
      }
    } else {
      for (int i = k + 1; i < 3; ++i) {
        m[i][k] = m[i][k] / m[k][k];
      }
    }
    for (int j = k + 1; j < 3; ++j) {
      const double t = -m[k][j];
      for (int i = k + 1; i < 3; ++i) {
        m[i][j] = m[i][j] + t * m[i][k];
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    std::swap(rhs[k], rhs[pivot[k]]);
  }
  for (int k = 0; k < 3; ++k) {
    if (rhs[k] == 0.0) {
      continue;
    }
    for (int i = k + 1; i < 3; ++i) {
      rhs[i] = rhs[i] - rhs[k] * m[i][k];
    }
  }
  for (int k = 2; k >= 0; --k) {
    if (rhs[k] == 0.0) {
      continue;
    }
    rhs[k] = rhs[k] / m[k][k];
    for (int i = 0; i < k; ++i) {
      rhs[i] = rhs[i] - rhs[k] * m[i][k];
    }
  }
  return true;
}

}  // namespace

io::Result<CubicSpline> CubicSpline::fit(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  if (y.size() != n) {
    return spline_error("",
                        std::to_string(n) + " knots but " + std::to_string(y.size()) + " values");
  }
  if (n < 2) {
    return spline_error("", "a cubic spline needs at least 2 knots, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      return spline_error("knot " + std::to_string(i), "knot or value is not finite");
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      return spline_error("knot " + std::to_string(i), "knots must be strictly increasing");
    }
  }
  std::vector<double> dx(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dx[i] = x[i + 1] - x[i];
    slope[i] = (y[i + 1] - y[i]) / dx[i];
  }

  std::vector<double> s(n);
  if (n == 2) {
    s = {slope[0], slope[0]};  // scipy: both ends get the chord slope, i.e. a straight line
  } else if (n == 3) {
    // scipy: not-a-knot at both ends of 3 knots is one condition twice; use the parabola.
    double m[3][3] = {{1.0, 1.0, 0.0}, {dx[1], 2 * (dx[0] + dx[1]), dx[0]}, {0.0, 1.0, 1.0}};
    double rhs[3] = {2 * slope[0], 3 * (dx[0] * slope[1] + dx[1] * slope[0]), 2 * slope[1]};
    if (!solve3_like_dgesv(m, rhs)) {
      return spline_error("", "singular 3-knot system");
    }
    s = {rhs[0], rhs[1], rhs[2]};
  } else {
    // Row i: dx[i]·s[i-1] + 2(dx[i-1] + dx[i])·s[i] + dx[i-1]·s[i+1] = 3(dx[i]·m[i-1] +
    // dx[i-1]·m[i]), plus scipy's not-a-knot rows at both ends (third derivative continuous at
    // x[1], x[n-2]).
    std::vector<double> dl(n - 1), d(n), du(n - 1);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      d[i] = 2 * (dx[i - 1] + dx[i]);
      du[i] = dx[i - 1];
      dl[i - 1] = dx[i];
      s[i] = 3 * (dx[i] * slope[i - 1] + dx[i - 1] * slope[i]);
    }
    const double d0 = x[2] - x[0];
    d[0] = dx[1];
    du[0] = d0;
    s[0] = ((dx[0] + 2 * d0) * dx[1] * slope[0] + dx[0] * dx[0] * slope[1]) / d0;
    const double dn = x[n - 1] - x[n - 3];
    d[n - 1] = dx[n - 3];
    dl[n - 2] = dn;
    s[n - 1] =
        (dx[n - 2] * dx[n - 2] * slope[n - 3] + (2 * dn + dx[n - 2]) * dx[n - 3] * slope[n - 2]) /
        dn;
    if (!solve_tridiagonal_like_dgtsv(dl, d, du, s)) {
      return spline_error("", "singular spline system");
    }
  }

  CubicSpline spline;
  spline.x_.assign(x.begin(), x.end());
  spline.c_.resize(4 * (n - 1));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    // scipy.interpolate.CubicHermiteSpline coefficients.
    const double t = (s[i] + s[i + 1] - 2 * slope[i]) / dx[i];
    spline.c_[4 * i + 0] = t / dx[i];
    spline.c_[4 * i + 1] = (slope[i] - s[i]) / dx[i] - t;
    spline.c_[4 * i + 2] = s[i];
    spline.c_[4 * i + 3] = y[i];
  }
  spline.slopes_ = std::move(s);
  return spline;
}

std::size_t CubicSpline::interval(double t) const {
  // x[i] <= t < x[i+1]; the last interval is closed; beyond the ends the end intervals extend.
  const auto it = std::upper_bound(x_.begin(), x_.end(), t);
  const std::size_t above = static_cast<std::size_t>(it - x_.begin());
  return std::clamp<std::size_t>(above == 0 ? 0 : above - 1, 0, x_.size() - 2);
}

double CubicSpline::evaluate(std::size_t i, double t) const {
  // scipy's evaluate_poly1: sum of c[k]·z with z = 1, s, s², s³ built by repeated products.
  const double s = t - x_[i];
  const double* c = &c_[4 * i];
  double z = 1.0;
  double res = 0.0 + c[3] * z;
  z *= s;
  res = res + c[2] * z;
  z *= s;
  res = res + c[1] * z;
  z *= s;
  res = res + c[0] * z;
  return res;
}

double CubicSpline::operator()(double t) const {
  if (std::isnan(t)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return evaluate(interval(t), t);
}

std::vector<double> CubicSpline::operator()(std::span<const double> t) const {
  std::vector<double> out;
  out.reserve(t.size());
  for (double v : t) {
    out.push_back((*this)(v));
  }
  return out;
}

}  // namespace holostep::stance
