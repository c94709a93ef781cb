#include "runtime/model/model_terms.h"

#include <cmath>

namespace holostep::runtime {
namespace {

constexpr std::array<std::string_view, kTermCount> kNames = {"1",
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

}  // namespace

std::string_view term_name(Term t) { return kNames[static_cast<int>(t)]; }

std::optional<Term> term_from_name(std::string_view name) {
  for (int i = 0; i < kTermCount; ++i) {
    if (kNames[i] == name) return static_cast<Term>(i);
  }
  return std::nullopt;
}

TermValues compute_terms(double dx, double dy, double g) {
  const double s = std::sin(g);
  const double c = std::cos(g);
  const double dist = std::sqrt(dx * dx + dy * dy);
  // |sin(g/2)| = sqrt((1 - cos g) / 2): 0 for no turn, 1 for a half turn, either direction.
  const double h = std::sqrt(std::fmax(0.0, 0.5 * (1.0 - c)));
  return {1.0,    dx,     dy,     dx * dx,     dy * dy,       dx * dy,
          dist,   s,      c,      2.0 * s * c, c * c - s * s, h,
          dx * c, dx * s, dy * c, dy * s,      dist * h,      dx * dy * s};
}

}  // namespace holostep::runtime
