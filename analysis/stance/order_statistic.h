// The k-th smallest of many values (a low quantile of a foot's heights, a median speed). Whole-take
// signals have tens of thousands of samples and std::nth_element's partitioning passes were a
// tenth of the analysis time. So the search is narrowed first: from 1,024 values to a bracket
// around rank k taken from a strided sample and confirmed by one counting pass, else (or when the
// bracket misses) to the one bin of a histogram where the cumulative count passes k (binning is
// monotone). Either way the answer is the element nth_element gives.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace holostep::stance {

// The k-th smallest (0-based) of the non-NaN values of `values`, k clamped to their count; NaN
// when there is none. `scratch` is reused between calls. kth_of(n) gives k from the number n of
// non-NaN values (e.g. a quantile's index), since callers usually define k that way.
template <class KthOf>
double kth_smallest_of(std::span<const double> values, KthOf kth_of, std::vector<double>& scratch);

// The k-th smallest of the non-NaN values, k clamped to their count; NaN when there is none.
double kth_smallest(std::span<const double> values, std::size_t k, std::vector<double>& scratch);

// The non-NaN values' count and range, one pass; the selection then needs two more.
struct Extent {
  std::size_t count = 0;
  double lo = 0.0;
  double hi = 0.0;
};
Extent extent_not_nan(std::span<const double> values);

// The k-th smallest (k < e.count) of the non-NaN values, whose extent is e.
double kth_smallest_in(std::span<const double> values, const Extent& e, std::size_t k,
                       std::vector<double>& scratch);

template <class KthOf>
double kth_smallest_of(std::span<const double> values, KthOf kth_of, std::vector<double>& scratch) {
  const Extent e = extent_not_nan(values);
  if (e.count == 0) return std::numeric_limits<double>::quiet_NaN();
  std::size_t k = kth_of(e.count);
  if (k >= e.count) k = e.count - 1;
  return kth_smallest_in(values, e, k, scratch);
}

}  // namespace holostep::stance
