// The terms of the smooth predictors of holostep.model/1 (docs/model-format.md §Terms): fixed
// functions of a target (dx, dy in body heights, gamma in radians). A predictor in the file names
// the terms it uses and gives one coefficient each; the runtime evaluates every term once per
// query and takes dot products, so a prediction costs a few dozen multiplications.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace holostep::runtime {

enum class Term : int {
  kOne = 0,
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
  kDxDySinG,
};
inline constexpr int kTermCount = 18;

// The term's name in the file ("1", "dx", "dy", "dx2", ...).
std::string_view term_name(Term t);
std::optional<Term> term_from_name(std::string_view name);

using TermValues = std::array<double, kTermCount>;
// Every term at (dx_bh, dy_bh, gamma_rad).
TermValues compute_terms(double dx_bh, double dy_bh, double gamma_rad);

// A linear form over the terms: coefficient per term (0 for terms a predictor does not use).
struct LinearForm {
  std::array<double, kTermCount> coef{};
  double operator()(const TermValues& v) const {
    double s = 0.0;
    for (int i = 0; i < kTermCount; ++i) s += coef[i] * v[i];
    return s;
  }
};

}  // namespace holostep::runtime
