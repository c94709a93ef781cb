#include "analysis/model/target_terms.h"

namespace holostep::model {
namespace {

constexpr int of(runtime::Term t) { return static_cast<int>(t); }

}  // namespace

TermSet odd_terms() {
  using T = runtime::Term;
  return {of(T::kOne),    of(T::kDx),   of(T::kSinG), of(T::kDxCosG),
          of(T::kDySinG), of(T::kDxDy), of(T::kSin2G)};
}

TermSet all_terms() {
  TermSet t;
  for (int i = 0; i < kTermCount; ++i) t.push_back(i);
  return t;
}

TermSet even_terms() {
  using T = runtime::Term;
  return {of(T::kOne),
          of(T::kDy),
          of(T::kDx2),
          of(T::kDy2),
          of(T::kDist),
          of(T::kCosG),
          of(T::kCos2G),
          of(T::kAbsSinHalfG),
          of(T::kDxSinG),
          of(T::kDyCosG),
          of(T::kDistAbsSinHalfG),
          of(T::kDxDySinG)};
}

TermSet strategy_terms() {
  using T = runtime::Term;
  return {of(T::kOne), of(T::kDy), of(T::kDist), of(T::kCosG), of(T::kAbsSinHalfG), of(T::kDxSinG)};
}

}  // namespace holostep::model
