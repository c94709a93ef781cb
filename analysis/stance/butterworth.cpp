#include "analysis/stance/butterworth.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace holostep::stance {

namespace {

// Complex arithmetic spelled out so every operation matches numpy's loops (std::complex
// division scales differently, and its multiply may be contracted or NaN-checked).
struct Cx {
  double re;
  double im;
};

Cx mul(Cx a, Cx b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

// numpy's product *reduction* (np.prod) of complex values is compiled with fused multiply-add on
// x86-64 (measured against numpy 1.24: every product matches this form, none the plain one).
// std::fma is exact with or without hardware FMA, so this is deterministic everywhere.
Cx mul_fused(Cx a, Cx b) {
  return {std::fma(a.re, b.re, -(a.im * b.im)), std::fma(a.re, b.im, a.im * b.re)};
}

// numpy's complex divide: Smith's method with a reciprocal scale factor.
Cx div(Cx a, Cx b) {
  if (std::abs(b.re) >= std::abs(b.im)) {
    const double rat = b.im / b.re;
    const double scl = 1.0 / (b.re + b.im * rat);
    return {(a.re + a.im * rat) * scl, (a.im - a.re * rat) * scl};
  }
  const double rat = b.re / b.im;
  const double scl = 1.0 / (b.im + b.re * rat);
  return {(a.re * rat + a.im) * scl, (a.im * rat - a.re) * scl};
}

// numpy.poly: coefficients of prod (z - root), built by repeated convolution with [1, -root] in
// the order numpy's correlate forms each output (products summed left to right).
std::vector<Cx> poly(const std::vector<Cx>& roots) {
  std::vector<Cx> c{{1.0, 0.0}};
  for (const Cx& r : roots) {
    const Cx neg{-r.re, -r.im};
    std::vector<Cx> next(c.size() + 1);
    next[0] = c[0];
    for (std::size_t k = 1; k < c.size(); ++k) {
      const Cx p = mul(c[k - 1], neg);
      next[k] = {p.re + c[k].re, p.im + c[k].im};
    }
    next[c.size()] = mul(c.back(), neg);
    c = std::move(next);
  }
  return c;
}

io::ReadError design_error(std::string reason) {
  return io::ReadError{"", "butterworth", std::move(reason)};
}

}  // namespace

io::Result<TransferFunction> butterworth_normalized(int order, double wn) {
  if (order < 1) {
    return design_error("filter order " + std::to_string(order) + " must be at least 1");
  }
  if (!(wn > 0.0 && wn < 1.0)) {
    return design_error("normalised cut-off " + std::to_string(wn) +
                        " must be strictly between 0 and 1 (Nyquist)");
  }
  const int n = order;
  // buttap: poles -exp(iπm/(2N)), m = -N+1, -N+3, ..., N-1 (m = 0 gives the exactly real pole).
  std::vector<Cx> poles;
  for (int m = -n + 1; m < n; m += 2) {
    const double theta = (std::numbers::pi * m) * (1.0 / (2.0 * n));
    poles.push_back({-std::cos(theta), m == 0 ? -0.0 : -std::sin(theta)});
  }
  // Pre-warp for the bilinear transform with scipy's internal fs = 2.
  const double fs = 2.0;
  const double warped = 2.0 * fs * std::tan(std::numbers::pi * wn / fs);
  // lp2lp_zpk: scale poles; gain wo^degree (no zeros, so degree = N).
  for (Cx& p : poles) {
    p = {warped * p.re, warped * p.im};
  }
  const double k_lp = std::pow(warped, static_cast<double>(n));
  // bilinear_zpk(fs=2): p -> (2fs + p) / (2fs - p); N zeros at -1; gain k·real(1 / prod(2fs - p)).
  const double fs2 = 2.0 * fs;
  Cx denominator{1.0, 0.0};
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const Cx minus{fs2 - poles[i].re, 0.0 - poles[i].im};
    denominator = i == 0 ? minus : mul_fused(denominator, minus);
    poles[i] = div({fs2 + poles[i].re, 0.0 + poles[i].im}, minus);
  }
  const double k = k_lp * div({1.0, 0.0}, denominator).re;
  // zpk2tf: b = k·poly(-1, ..., -1) = k·binomial coefficients (exact); a = real(poly(poles)).
  TransferFunction tf;
  double binomial = 1.0;
  for (int i = 0; i <= n; ++i) {
    tf.b.push_back(k * binomial);
    binomial = binomial * (n - i) / (i + 1);
  }
  for (const Cx& c : poly(poles)) {
    tf.a.push_back(c.re);
  }
  return tf;
}

io::Result<TransferFunction> butterworth(int order, double cutoff_hz, double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    return design_error("sampling rate " + std::to_string(rate_hz) + " Hz must be positive");
  }
  if (!(cutoff_hz > 0.0 && cutoff_hz < rate_hz / 2.0)) {
    return design_error("cut-off " + std::to_string(cutoff_hz) +
                        " Hz must be above 0 and below the Nyquist frequency " +
                        std::to_string(rate_hz / 2.0) + " Hz");
  }
  return butterworth_normalized(order, cutoff_hz / (rate_hz / 2.0));
}

}  // namespace holostep::stance
