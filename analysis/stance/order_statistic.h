// The k-th smallest of many values (a low quantile of a foot's heights, a median speed). Whole-take
// signals have tens of thousands of samples and std::nth_element's partitioning passes were a
// tenth of the analysis time; a histogram pass narrows the search to one bin first. The answer is
// the same element nth_element gives: binning is monotone, so the k-th value lies in the bin
// where the cumulative count passes k.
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
double kth_smallest_of_finite(std::span<const double> values, KthOf kth_of,
                              std::vector<double>& scratch);

// The k-th smallest of the non-NaN values, k clamped to their count; NaN when there is none.
double kth_smallest(std::span<const double> values, std::size_t k, std::vector<double>& scratch);

std::size_t count_not_nan(std::span<const double> values);

// The k-th smallest (k < count) of values whose non-NaN ones number `count`.
double kth_smallest_not_nan(std::span<const double> values, std::size_t count, std::size_t k,
                            std::vector<double>& scratch);

template <class KthOf>
double kth_smallest_of_finite(std::span<const double> values, KthOf kth_of,
                              std::vector<double>& scratch) {
  const std::size_t n = count_not_nan(values);
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  std::size_t k = kth_of(n);
  if (k >= n) k = n - 1;
  return kth_smallest_not_nan(values, n, k, scratch);
}

}  // namespace holostep::stance
