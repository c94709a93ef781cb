// The term sets the fitter chooses among (by cross-validation), as indices of the runtime's terms
// (runtime/model/model_terms.h, docs/model-format.md §Terms): the terms themselves, their names
// and their values are the runtime's own definitions, so the fitter and an engine compute them
// with the same code.
#pragma once

#include <vector>

#include "runtime/model/model_terms.h"

namespace holostep::model {

using runtime::kTermCount;
using TermSet = std::vector<int>;  // indices of runtime::Term, in the order the file lists them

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
