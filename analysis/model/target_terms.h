// The terms of holostep.model/1's smooth predictors (docs/model-format.md §Terms), as the fitter
// computes them. The runtime has its own copy (runtime/model/model_terms.h: the file format is
// all the two halves share); tests/model/target_terms_test.cpp checks that both give the same
// values.
#pragma once

#include <array>
#include <string_view>
#include <vector>

namespace holostep::model {

inline constexpr int kTermCount = 18;
// Names in the order of the runtime's Term enum.
extern const std::array<std::string_view, kTermCount> kTermNames;
std::array<double, kTermCount> target_terms(double dx_bh, double dy_bh, double gamma_rad);

// Term sets the fitter chooses among (by cross-validation), as indices into kTermNames.
using TermSet = std::vector<int>;
// Starting foot: the odd terms (they change sign when a target is mirrored) and an intercept
// (a subject's preferred foot).
TermSet odd_terms();
// Odd and even terms up to second order.
TermSet all_terms();
// Step count and features: even terms (a mirrored target asks for the same count).
TermSet even_terms();
// Strategy: a small set (few labels of two of the classes).
TermSet strategy_terms();

}  // namespace holostep::model
