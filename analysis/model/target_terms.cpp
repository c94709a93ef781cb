#include "analysis/model/target_terms.h"

#include <cmath>

namespace holostep::model {

const std::array<std::string_view, kTermCount> kTermNames = {"1",
                                                             "dx",
                                                             "dy",
                                                             "dx2",
                                                             "dy2",
                                                             "dxdy",
                                                             "dist",
                                                             "sin_g",
                                                             "cos_g",
                                                             "sin_2g",
                                                             "cos_2g",
                                                             "abs_sin_half_g",
                                                             "dx_cos_g",
                                                             "dx_sin_g",
                                                             "dy_cos_g",
                                                             "dy_sin_g",
                                                             "dist_abs_sin_half_g",
                                                             "dxdy_sin_g"};

std::array<double, kTermCount> target_terms(double dx, double dy, double g) {
  const double s = std::sin(g);
  const double c = std::cos(g);
  const double dist = std::sqrt(dx * dx + dy * dy);
  const double h = std::sqrt(std::fmax(0.0, 0.5 * (1.0 - c)));
  return {1.0,    dx,     dy,     dx * dx,     dy * dy,       dx * dy,
          dist,   s,      c,      2.0 * s * c, c * c - s * s, h,
          dx * c, dx * s, dy * c, dy * s,      dist * h,      dx * dy * s};
}

// Indices, named for reading.
namespace {
enum : int {
  kOne,
  kDx,
  kDy,
  kDx2,
  kDy2,
  kDxDy,
  kDist,
  kSinG,
  kCosG,
  kSin2G,
  kCos2G,
  kAbsSinHalfG,
  kDxCosG,
  kDxSinG,
  kDyCosG,
  kDySinG,
  kDistAbsSinHalfG,
  kDxDySinG
};
}  // namespace

TermSet odd_terms() { return {kOne, kDx, kSinG, kDxCosG, kDySinG, kDxDy, kSin2G}; }
TermSet all_terms() {
  TermSet t;
  for (int i = 0; i < kTermCount; ++i) t.push_back(i);
  return t;
}
TermSet even_terms() {
  return {kOne,
          kDy,
          kDx2,
          kDy2,
          kDist,
          kCosG,
          kCos2G,
          kAbsSinHalfG,
          kDxSinG,
          kDyCosG,
          kDistAbsSinHalfG,
          kDxDySinG};
}
TermSet strategy_terms() { return {kOne, kDy, kDist, kCosG, kAbsSinHalfG, kDxSinG}; }

}  // namespace holostep::model
