#include "analysis/stance/stance_scoring.h"

#include <algorithm>
#include <cmath>

namespace holostep::stance {
namespace {

bool overlaps(double a0, double a1, double b0, double b1) { return a0 <= b1 && b0 <= a1; }

}  // namespace

double StanceScore::f1() const {
  const double denom = 2.0 * true_positive + false_positive + false_negative;
  return denom > 0 ? 2.0 * true_positive / denom : 0.0;
}

StanceScore score_stances(const std::vector<Stance>& stances,
                          const std::vector<ReferenceContact>& reference, double tolerance_s) {
  StanceScore s;
  double range_lo = 1e300;
  double range_hi = -1e300;
  for (const ReferenceContact& r : reference) {
    range_lo = std::min(range_lo, r.start_s);
    range_hi = std::max(range_hi, r.end_s);
  }
  std::vector<char> used(stances.size(), 0);
  for (const ReferenceContact& r : reference) {
    if (!r.complete) continue;
    ++s.reference;
    int inside = 0;
    const Stance* best = nullptr;
    double best_overlap = 0.0;
    for (std::size_t i = 0; i < stances.size(); ++i) {
      const Stance& st = stances[i];
      if (st.foot != r.foot) continue;
      if (st.start_s >= r.start_s - tolerance_s && st.end_s <= r.end_s + tolerance_s) ++inside;
      const double ov = std::min(st.end_s, r.end_s) - std::max(st.start_s, r.start_s);
      if (ov > best_overlap) {
        best_overlap = ov;
        best = &st;
      }
      if (overlaps(st.start_s, st.end_s, r.start_s, r.end_s)) used[i] = 1;
    }
    if (inside == 1) ++s.contained;
    if (best != nullptr) {
      ++s.true_positive;
      s.start_error_s.push_back(best->contact_start_s - r.start_s);
      s.end_error_s.push_back(best->contact_end_s - r.end_s);
    } else {
      ++s.false_negative;
    }
  }
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const Stance& st = stances[i];
    int spanned = 0;
    for (const ReferenceContact& r : reference) {
      if (r.foot == st.foot && st.start_s <= r.start_s && st.end_s >= r.end_s) ++spanned;
    }
    if (spanned >= 2) ++s.spanning;
    // Only stances inside the referenced time span can be judged false.
    if (!used[i] && st.start_s >= range_lo && st.end_s <= range_hi) ++s.false_positive;
  }
  return s;
}

void accumulate(StanceScore& a, const StanceScore& b) {
  a.reference += b.reference;
  a.contained += b.contained;
  a.spanning += b.spanning;
  a.true_positive += b.true_positive;
  a.false_positive += b.false_positive;
  a.false_negative += b.false_negative;
  a.start_error_s.insert(a.start_error_s.end(), b.start_error_s.begin(), b.start_error_s.end());
  a.end_error_s.insert(a.end_error_s.end(), b.end_error_s.begin(), b.end_error_s.end());
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace holostep::stance
