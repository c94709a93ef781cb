// Interpolating cubic spline with scipy.interpolate.CubicSpline's default boundary condition
// ('not-a-knot'), used to repair short marker occlusions. scipy is the reference the analysis is
// validated against, so the construction follows it step by step: first derivatives at the
// knots from the same tridiagonal system solved like LAPACK dgtsv (O(n), a 60 s take at 480 Hz
// has 28 800 knots), scipy's special cases for 2 knots (a line) and 3 knots (a parabola), Hermite
// coefficients per interval, and evaluation in scipy's order with extrapolation from the end
// intervals.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::stance {

class CubicSpline {
 public:
  // Knots x (strictly increasing, finite) and values y (finite), at least 2 of them.
  static io::Result<CubicSpline> fit(std::span<const double> x, std::span<const double> y);

  // Value at t; outside [x.front(), x.back()] the end polynomials are extended (scipy's
  // extrapolate=True). NaN for a NaN t.
  double operator()(double t) const;
  std::vector<double> operator()(std::span<const double> t) const;

  std::span<const double> knots() const { return x_; }
  // First derivative at each knot, as solved (scipy's internal `s`).
  std::span<const double> knot_slopes() const { return slopes_; }

 private:
  CubicSpline() = default;
  std::size_t interval(double t) const;
  double evaluate(std::size_t i, double t) const;

  std::vector<double> x_;
  std::vector<double> slopes_;
  std::vector<double> c_;  // 4 per interval: t³, t², t, 1 coefficients in local coordinate t - x[i]
};

}  // namespace holostep::stance
