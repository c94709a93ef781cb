#include "analysis/stance/butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;
using test::relative_error;

// analysis.md §1: scipy.signal.butter(3, 5/240), printed to 17 significant digits.
TEST(Butterworth, MatchesReferenceTableForOrder3At480Hz) {
  auto tf = butterworth(3, 5.0, 480.0);
  ASSERT_TRUE(tf.ok()) << tf.error().message();
  const double b[] = {3.286030152443925e-05, 9.858090457331775e-05, 9.858090457331775e-05,
                      3.286030152443925e-05};
  const double a[] = {1, -2.8691235818907153, 2.746671714380442, -0.8772852500775311};
  ASSERT_EQ(tf->b.size(), 4u);
  ASSERT_EQ(tf->a.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LE(relative_error(tf->b[i], b[i]), 1e-14) << "b[" << i << "]";
    EXPECT_LE(relative_error(tf->a[i], a[i]), 1e-14) << "a[" << i << "]";
  }
}

// Every design in the vectors file (orders 1-6, rates 60-480 Hz) agrees with scipy within 1e-15
// relative, and bit for bit whenever our tan of the pre-warp equals numpy's: numpy's tan comes
// from a vectorised maths library on AVX-512 machines and can differ from glibc's in the last
// bit, which is the only step that is not reproduced exactly (120 Hz here).
TEST(Butterworth, MatchesScipyForEveryRateAndOrderInVectors) {
  int exact_designs = 0;
  for (const auto& c : test::scipy_vectors()["butter"]) {
    const int order = c["order"].get<int>();
    const double fc = c["cutoff_hz"].get<double>();
    const double fs = c["rate_hz"].get<double>();
    auto tf = butterworth(order, fc, fs);
    ASSERT_TRUE(tf.ok()) << tf.error().message();
    const auto b = doubles(c["b"]);
    const auto a = doubles(c["a"]);
    ASSERT_EQ(tf->b.size(), b.size());
    ASSERT_EQ(tf->a.size(), a.size());
    const double wn = fc / (fs / 2.0);
    const bool same_tan =
        2.0 * 2.0 * std::tan(std::numbers::pi * wn / 2.0) == c["warped"].get<double>();
    for (std::size_t i = 0; i < b.size(); ++i) {
      EXPECT_LE(relative_error(tf->b[i], b[i]), 1e-15) << "N=" << order << " fs=" << fs;
      EXPECT_LE(relative_error(tf->a[i], a[i]), 1e-15) << "N=" << order << " fs=" << fs;
      if (same_tan) {
        EXPECT_EQ(tf->b[i], b[i]) << "N=" << order << " fs=" << fs << " b[" << i << "]";
        EXPECT_EQ(tf->a[i], a[i]) << "N=" << order << " fs=" << fs << " a[" << i << "]";
      }
    }
    exact_designs += same_tan;
  }
  EXPECT_GE(exact_designs, 10);  // of 13; if libm and numpy disagree everywhere, say so
  RecordProperty("designs_with_identical_tan", std::to_string(exact_designs));
}

// Independent of scipy: a Butterworth low-pass has unit gain at DC, -3 dB (|H|² = 1/2) at the
// cut-off after the tan pre-warp, and all poles strictly inside the unit circle.
TEST(Butterworth, HasUnitDcGainAndHalfPowerAtCutoff) {
  for (int order = 1; order <= 6; ++order) {
    for (double fs : {60.0, 120.0, 480.0}) {
      auto tf = butterworth(order, 5.0, fs);
      ASSERT_TRUE(tf.ok());
      auto response = [&](double f) {
        const std::complex<double> zinv = std::polar(1.0, -2.0 * std::numbers::pi * f / fs);
        std::complex<double> num = 0.0, den = 0.0, p = 1.0;
        for (std::size_t i = 0; i < tf->b.size(); ++i, p *= zinv) {
          num += tf->b[i] * p;
          den += tf->a[i] * p;
        }
        return std::abs(num / den);
      };
      // sum(a) cancels to ~(2π·fc/fs)^N, so b/a form loses digits at high order and rate.
      const double dc_tolerance = order <= 3 ? 1e-9 : 1e-6;
      EXPECT_NEAR(response(0.0), 1.0, dc_tolerance) << "order " << order << " fs " << fs;
      EXPECT_NEAR(response(5.0) * response(5.0), 0.5, 1e-9) << "order " << order << " fs " << fs;
      EXPECT_LT(response(fs / 2.0 * 0.999), 1e-3) << "order " << order << " fs " << fs;
    }
  }
}

TEST(Butterworth, RejectsCutoffOutsideOpenNyquistInterval) {
  for (double fc : {0.0, -1.0, 240.0, 300.0, std::nan("")}) {
    auto tf = butterworth(3, fc, 480.0);
    ASSERT_FALSE(tf.ok()) << fc;
    EXPECT_NE(tf.error().reason.find("Nyquist"), std::string::npos) << tf.error().message();
  }
  EXPECT_FALSE(butterworth(0, 5.0, 480.0).ok());
  EXPECT_FALSE(butterworth(3, 5.0, 0.0).ok());
  EXPECT_FALSE(butterworth_normalized(3, 1.0).ok());
  EXPECT_TRUE(butterworth_normalized(3, 0.999).ok());
}

}  // namespace
}  // namespace holostep::stance
