#include "analysis/stance/filtfilt.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>
#include <utility>

#include "analysis/stance/simd_pair.h"

namespace holostep::stance {

namespace {

io::ReadError filter_error(std::string reason) {
  return io::ReadError{"", "filtfilt", std::move(reason)};
}

// b and a divided by a[0] and zero-padded to the same length, as lfilter and lfilter_zi do.
struct Normalized {
  std::vector<double> b;
  std::vector<double> a;
};

io::Result<Normalized> normalize(std::span<const double> b, std::span<const double> a) {
  if (b.empty() || a.empty()) {
    return filter_error("filter coefficients b and a must not be empty");
  }
  if (a[0] == 0.0) {
    return filter_error("filter coefficient a[0] must not be 0");
  }
  const std::size_t n = std::max(a.size(), b.size());
  Normalized out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < b.size(); ++i) {
    out.b[i] = b[i] / a[0];
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.a[i] = a[i] / a[0];
  }
  return out;
}

// Solves m·x = rhs (m row-major, n×n) like LAPACK dgesv: LU with partial pivoting (first largest
// pivot, column scaled by the pivot's reciprocal), then the two triangular solves, in the same
// operation order as the reference routines numpy calls, so lfilter_zi matches bit for bit.
bool solve_like_dgesv(std::vector<double>& m, std::vector<double>& rhs, std::size_t n) {
  auto at = [&](std::size_t r, std::size_t c) -> double& { return m[r * n + c]; };
  std::vector<std::size_t> pivot(n);
  bool singular = false;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < n; ++i) {
      if (std::abs(at(i, k)) > std::abs(at(p, k))) {
        p = i;
      }
    }
    pivot[k] = p;
    if (at(p, k) != 0.0) {
      if (p != k) {
        for (std::size_t c = 0; c < n; ++c) {
          std::swap(at(k, c), at(p, c));
        }
      }
      if (std::abs(at(k, k)) >= DBL_MIN) {
        const double r = 1.0 / at(k, k);
        for (std::size_t i = k + 1; i < n; ++i) {
          at(i, k) = at(i, k) * r;
        }
      } else {
        for (std::size_t i = k + 1; i < n; ++i) {
          at(i, k) = at(i, k) / at(k, k);
        }
      }
    } else {
      singular = true;
    }
    for (std::size_t j = k + 1; j < n; ++j) {
      const double t = -at(k, j);
      for (std::size_t i = k + 1; i < n; ++i) {
        at(i, j) = at(i, j) + t * at(i, k);
      }
    }
  }
  if (singular) {
    return false;
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::swap(rhs[k], rhs[pivot[k]]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (rhs[k] == 0.0) {
      continue;
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      rhs[i] = rhs[i] - rhs[k] * at(i, k);
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    if (rhs[k] == 0.0) {
      continue;
    }
    rhs[k] = rhs[k] / at(k, k);
    for (std::size_t i = 0; i < k; ++i) {
      rhs[i] = rhs[i] - rhs[k] * at(i, k);
    }
  }
  return true;
}

// One Direct-Form-II-transposed pass over data[0..count) in place, forwards or (reverse) from
// the last sample to the first, starting from state z. Same operation order as scipy's
// DOUBLE_filt.
// Third-order sections (4 taps: the default Butterworth) keep the state in registers. Same
// operations in the same order as the general loop below, so results stay bit-identical to it.
template <bool kReverse>
void df2t_order3(const double* b, const double* a, std::span<double> data, std::vector<double>& z) {
  const double b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  const double a1 = a[1], a2 = a[2], a3 = a[3];
  double z0 = z[0], z1 = z[1], z2 = z[2];
  const std::size_t count = data.size();
  for (std::size_t i = 0; i < count; ++i) {
    double& sample = data[kReverse ? count - 1 - i : i];
    const double x = sample;
    const double y = z0 + b0 * x;
    z0 = z1 + x * b1 - y * a1;
    z1 = z2 + x * b2 - y * a2;
    z2 = x * b3 - y * a3;
    sample = y;
  }
  z[0] = z0;
  z[1] = z1;
  z[2] = z2;
}

void df2t_in_place(const Normalized& f, std::span<double> data, bool reverse,
                   std::vector<double>& z) {
  const std::size_t taps = f.b.size();
  const double* b = f.b.data();
  const double* a = f.a.data();
  if (taps == 4) {
    if (reverse) {
      df2t_order3<true>(b, a, data, z);
    } else {
      df2t_order3<false>(b, a, data, z);
    }
    return;
  }
  const std::size_t count = data.size();
  for (std::size_t i = 0; i < count; ++i) {
    double& sample = data[reverse ? count - 1 - i : i];
    const double x = sample;
    if (taps == 1) {
      sample = x * b[0];
      continue;
    }
    const double y = z[0] + b[0] * x;
    for (std::size_t k = 0; k + 2 < taps; ++k) {
      z[k] = z[k + 1] + x * b[k + 1] - y * a[k + 1];
    }
    z[taps - 2] = x * b[taps - 1] - y * a[taps - 1];
    sample = y;
  }
}

}  // namespace

io::Result<std::vector<double>> lfilter_zi(std::span<const double> b, std::span<const double> a) {
  // lfilter_zi drops leading zeros of a before normalising.
  while (a.size() > 1 && a[0] == 0.0) {
    a = a.subspan(1);
  }
  auto norm = normalize(b, a);
  if (!norm) {
    return norm.error();
  }
  const Normalized& f = *norm;
  const std::size_t n = f.b.size() - 1;
  if (n == 0) {
    return std::vector<double>{};
  }
  // zi = solve(I - companion(a).T, b[1:] - a[1:]·b[0]).
  std::vector<double> m(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    m[i * n + 0] = (i == 0 ? 1.0 : 0.0) - -f.a[i + 1];
    if (i > 0) {
      m[i * n + i] = 1.0;
    }
    if (i + 1 < n) {
      m[i * n + i + 1] = 0.0 - 1.0;
    }
  }
  std::vector<double> zi(n);
  for (std::size_t i = 0; i < n; ++i) {
    zi[i] = f.b[i + 1] - f.a[i + 1] * f.b[0];
  }
  if (!solve_like_dgesv(m, zi, n)) {
    return filter_error("the filter has no step-response steady state (singular system)");
  }
  return zi;
}

io::Result<std::vector<double>> lfilter(std::span<const double> b, std::span<const double> a,
                                        std::span<const double> x, std::span<const double> zi) {
  auto norm = normalize(b, a);
  if (!norm) {
    return norm.error();
  }
  if (zi.size() != norm->b.size() - 1) {
    return filter_error("initial state has " + std::to_string(zi.size()) + " values, needs " +
                        std::to_string(norm->b.size() - 1));
  }
  std::vector<double> y(x.begin(), x.end());
  std::vector<double> z(zi.begin(), zi.end());
  df2t_in_place(*norm, y, false, z);
  return y;
}

std::size_t filtfilt_padlen(std::span<const double> b, std::span<const double> a) {
  return 3 * std::max(a.size(), b.size());
}

io::Result<std::vector<double>> filtfilt(std::span<const double> b, std::span<const double> a,
                                         std::span<const double> x) {
  const std::size_t edge = filtfilt_padlen(b, a);
  if (x.size() <= edge) {
    return filter_error("signal of " + std::to_string(x.size()) +
                        " samples is too short for filtfilt padding of " + std::to_string(edge) +
                        "; need at least " + std::to_string(edge + 1));
  }
  auto norm = normalize(b, a);
  if (!norm) {
    return norm.error();
  }
  auto zi = lfilter_zi(b, a);
  if (!zi) {
    return zi.error();
  }

  // Odd extension: left = 2·x[0] − x[edge:0:-1], right = 2·x[-1] − x[-2:-(edge+2):-1].
  const std::size_t n = x.size();
  std::vector<double> ext(n + 2 * edge);
  for (std::size_t i = 0; i < edge; ++i) {
    ext[i] = 2.0 * x[0] - x[edge - i];
  }
  std::copy(x.begin(), x.end(), ext.begin() + static_cast<std::ptrdiff_t>(edge));
  for (std::size_t i = 0; i < edge; ++i) {
    ext[edge + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  }

  std::vector<double> z(zi->size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    z[k] = (*zi)[k] * ext[0];
  }
  df2t_in_place(*norm, ext, false, z);
  // The backward pass runs over the forward output from its end; writing each result back in
  // place leaves the twice-reversed signal in natural order.
  const double y_last = ext.back();
  for (std::size_t k = 0; k < z.size(); ++k) {
    z[k] = (*zi)[k] * y_last;
  }
  df2t_in_place(*norm, ext, true, z);
  return std::vector<double>(ext.begin() + static_cast<std::ptrdiff_t>(edge),
                             ext.begin() + static_cast<std::ptrdiff_t>(edge + n));
}

io::Result<std::vector<double>> filtfilt(const TransferFunction& tf, std::span<const double> x) {
  return filtfilt(tf.b, tf.a, x);
}

namespace {

// Signals filtered side by side at most. Measured (bench/stages_bench, BM_FiltfiltInPlace, 1,966
// samples): 1 lane 195 M samples/s, 4 lanes 332-356, 8 lanes 391, 12 signals (6 + 6) 414-421.
constexpr int kMaxLanes = 8;

// The order-3 recursion of df2t_order3 on kLanes signals at once, each lane's state kept across
// calls; per lane the same operations in the same order. Lanes go in pairs (simd_pair.h), an odd
// one alone: the recursion is bound by multiply/add throughput, so two lanes per instruction
// nearly halve its cost.
template <int kLanes>
struct Order3Lanes {
  static constexpr std::size_t kPairs = kLanes / 2;
  static constexpr bool kOdd = kLanes % 2 == 1;
  double b0, b1, b2, b3, a1, a2, a3;
  Pair z0[kPairs > 0 ? kPairs : 1], z1[kPairs > 0 ? kPairs : 1], z2[kPairs > 0 ? kPairs : 1];
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;  // the odd lane

  Order3Lanes(const Normalized& f)
      : b0(f.b[0]), b1(f.b[1]), b2(f.b[2]), b3(f.b[3]), a1(f.a[1]), a2(f.a[2]), a3(f.a[3]) {}

  // The steady state of a step input of size x0[l] (lfilter_zi scaled, as filtfilt starts).
  void start(const std::vector<double>& zi, const double* x0) {
    for (std::size_t p = 0; p < kPairs; ++p) {
      const Pair x = {x0[2 * p], x0[2 * p + 1]};
      z0[p] = zi[0] * x;
      z1[p] = zi[1] * x;
      z2[p] = zi[2] * x;
    }
    if constexpr (kOdd) {
      s0 = zi[0] * x0[kLanes - 1];
      s1 = zi[1] * x0[kLanes - 1];
      s2 = zi[2] * x0[kLanes - 1];
    }
  }

  // Sample i of every lane: in[l][i] in, out[l][i] out when kStore (out may be in; padding whose
  // output is not needed is run without storing); i runs backwards when kReverse.
  template <bool kReverse, bool kStore>
  void run(double* const* in, double* const* out, std::size_t count) {
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t i = kReverse ? count - 1 - j : j;
      for (std::size_t p = 0; p < kPairs; ++p) {
        const Pair x = {in[2 * p][i], in[2 * p + 1][i]};
        const Pair y = z0[p] + b0 * x;
        z0[p] = z1[p] + x * b1 - y * a1;
        z1[p] = z2[p] + x * b2 - y * a2;
        z2[p] = x * b3 - y * a3;
        if constexpr (kStore) {
          out[2 * p][i] = y[0];
          out[2 * p + 1][i] = y[1];
        }
      }
      if constexpr (kOdd) {
        const double x = in[kLanes - 1][i];
        const double y = s0 + b0 * x;
        s0 = s1 + x * b1 - y * a1;
        s1 = s2 + x * b2 - y * a2;
        s2 = x * b3 - y * a3;
        if constexpr (kStore) out[kLanes - 1][i] = y;
      }
    }
  }
};

// filtfilt of each signal of the group, in place, without building the padded signal: the left
// padding only sets the forward state up (the backward pass's outputs there are dropped), the
// right padding's forward outputs are the only ones kept aside, for the backward pass to start on.
template <int kLanes>
void filtfilt_lanes(const Normalized& f, const std::vector<double>& zi, std::size_t edge,
                    std::span<const std::span<double>> group) {
  const std::size_t n = group[0].size();
  std::vector<double> pad(2 * edge * kLanes);  // [lane][left | right]
  double* sig[kLanes];
  double* left[kLanes];
  double* right[kLanes];
  double first[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    const std::span<double> x = group[static_cast<std::size_t>(l)];
    sig[l] = x.data();
    left[l] = pad.data() + 2 * edge * static_cast<std::size_t>(l);
    right[l] = left[l] + edge;
    // Odd extension: left = 2 x[0] - x[edge..1], right = 2 x[n-1] - x[n-2..n-1-edge].
    for (std::size_t i = 0; i < edge; ++i) left[l][i] = 2.0 * x[0] - x[edge - i];
    for (std::size_t i = 0; i < edge; ++i) right[l][i] = 2.0 * x[n - 1] - x[n - 2 - i];
    first[l] = left[l][0];
  }
  Order3Lanes<kLanes> filter(f);
  filter.start(zi, first);
  filter.template run<false, false>(left, left, edge);
  filter.template run<false, true>(sig, sig, n);
  filter.template run<false, true>(right, right, edge);
  double last[kLanes];
  for (int l = 0; l < kLanes; ++l) last[l] = right[l][edge - 1];
  filter.start(zi, last);
  filter.template run<true, false>(right, right, edge);
  filter.template run<true, true>(sig, sig, n);
}

}  // namespace

std::string filtfilt_in_place(const TransferFunction& tf,
                              std::span<const std::span<double>> signals) {
  std::size_t i = 0;
  const std::size_t edge = filtfilt_padlen(tf.b, tf.a);
  auto norm = normalize(tf.b, tf.a);
  auto zi = lfilter_zi(tf.b, tf.a);
  const bool lanes_apply = norm.ok() && zi.ok() && norm->b.size() == 4;
  while (i < signals.size()) {
    // A run of signals of the same length, cut into even groups of at most kMaxLanes (9 -> 5 + 4,
    // not 8 + 1: lanes run side by side, so a lone signal waits on its own recursion).
    std::size_t run = 1;
    while (lanes_apply && i + run < signals.size() &&
           signals[i + run].size() == signals[i].size()) {
      ++run;
    }
    const std::size_t groups = (run + kMaxLanes - 1) / kMaxLanes;
    const std::size_t group = (run + groups - 1) / groups;
    if (!lanes_apply || signals[i].size() <= edge) {
      auto y = filtfilt(tf, signals[i]);
      if (!y.ok()) return y.error().reason;
      std::copy(y->begin(), y->end(), signals[i].begin());
      ++i;
      continue;
    }
    const auto part = signals.subspan(i, group);
    if (group == 8) {
      filtfilt_lanes<8>(*norm, *zi, edge, part);
    } else if (group == 7) {
      filtfilt_lanes<7>(*norm, *zi, edge, part);
    } else if (group == 6) {
      filtfilt_lanes<6>(*norm, *zi, edge, part);
    } else if (group == 5) {
      filtfilt_lanes<5>(*norm, *zi, edge, part);
    } else if (group == 4) {
      filtfilt_lanes<4>(*norm, *zi, edge, part);
    } else if (group == 3) {
      filtfilt_lanes<3>(*norm, *zi, edge, part);
    } else if (group == 2) {
      filtfilt_lanes<2>(*norm, *zi, edge, part);
    } else {
      filtfilt_lanes<1>(*norm, *zi, edge, part);
    }
    i += group;
  }
  return {};
}

}  // namespace holostep::stance
