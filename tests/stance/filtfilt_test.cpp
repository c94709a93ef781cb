#include "analysis/stance/filtfilt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "analysis/stance/butterworth.h"
#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;
using test::relative_error;

// analysis.md §1: lfilter_zi(butter(3, 5/240)).
TEST(LfilterZi, MatchesReferenceTable) {
  const std::vector<double> b = {3.286030152443925e-05, 9.858090457331775e-05,
                                 9.858090457331775e-05, 3.286030152443925e-05};
  const std::vector<double> a = {1, -2.8691235818907153, 2.746671714380442, -0.8772852500775311};
  auto zi = lfilter_zi(b, a);
  ASSERT_TRUE(zi.ok()) << zi.error().message();
  ASSERT_EQ(zi->size(), 3u);
  EXPECT_EQ((*zi)[0], 0.9999671396975798);
  EXPECT_EQ((*zi)[1], -1.8692550230951386);
  EXPECT_EQ((*zi)[2], 0.8773181103782697);
}

TEST(LfilterZi, MatchesScipyBitForBitForEveryDesign) {
  for (const auto& c : test::scipy_vectors()["butter"]) {
    const auto b = doubles(c["b"]);
    const auto a = doubles(c["a"]);
    const auto expected = doubles(c["zi"]);
    auto zi = lfilter_zi(b, a);
    ASSERT_TRUE(zi.ok());
    ASSERT_EQ(zi->size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ((*zi)[i], expected[i]) << "order " << c["order"] << " fs " << c["rate_hz"];
    }
  }
}

// The defining property: started from zi, a unit step gives a unit step output at once.
TEST(LfilterZi, StepResponseIsSteadyFromTheFirstSample) {
  auto tf = butterworth(4, 12.0, 100.0);
  ASSERT_TRUE(tf.ok());
  auto zi = lfilter_zi(tf->b, tf->a);
  ASSERT_TRUE(zi.ok());
  const std::vector<double> step(50, 1.0);
  auto y = lfilter(tf->b, tf->a, step, *zi);
  ASSERT_TRUE(y.ok());
  for (double v : *y) EXPECT_NEAR(v, 1.0, 1e-12);
}

// With scipy's own b, a the whole pipeline (odd extension, zi, two DF-II-T passes) must be
// bit-identical to scipy.signal.filtfilt, edges included.
TEST(Filtfilt, BitIdenticalToScipyWithScipyCoefficients) {
  for (const auto& c : test::scipy_vectors()["filtfilt"]) {
    const auto b = doubles(c["b"]);
    const auto a = doubles(c["a"]);
    const auto x = doubles(c["x"]);
    const auto expected = doubles(c["y"]);
    auto y = filtfilt(b, a, x);
    ASSERT_TRUE(y.ok()) << y.error().message();
    ASSERT_EQ(y->size(), expected.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) mismatches += (*y)[i] != expected[i];
    EXPECT_EQ(mismatches, 0u) << c["name"];
  }
}

// End to end with our own design: within 1e-9 relative to scipy (measured far below that).
TEST(Filtfilt, MatchesScipyWithOwnDesign) {
  for (const auto& c : test::scipy_vectors()["filtfilt"]) {
    auto tf = butterworth(c["order"].get<int>(), c["cutoff_hz"].get<double>(),
                          c["rate_hz"].get<double>());
    ASSERT_TRUE(tf.ok());
    const auto x = doubles(c["x"]);
    const auto expected = doubles(c["y"]);
    auto y = filtfilt(*tf, x);
    ASSERT_TRUE(y.ok()) << y.error().message();
    const double scale =
        std::abs(*std::max_element(expected.begin(), expected.end(),
                                   [](double p, double q) { return std::abs(p) < std::abs(q); }));
    double worst = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      worst = std::max(worst, relative_error((*y)[i], expected[i], scale * 1e-6));
    }
    EXPECT_LE(worst, 1e-9) << c["name"];
    RecordProperty(c["name"].get<std::string>() + "_max_rel_error", test::format_double(worst));
  }
}

TEST(Filtfilt, ShortSignalIsAClearError) {
  auto tf = butterworth(3, 5.0, 480.0);
  ASSERT_TRUE(tf.ok());
  const std::vector<double> x12(12, 1.0);
  auto r = filtfilt(*tf, x12);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().reason,
            "signal of 12 samples is too short for filtfilt padding of 12; need at least 13");
  const std::vector<double> x13(13, 1.0);
  EXPECT_TRUE(filtfilt(*tf, x13).ok());
  EXPECT_FALSE(filtfilt(*tf, std::vector<double>{}).ok());
}

// Unit DC gain from the first sample (zi is the step steady state); zero phase: a line is kept
// once the start-up transient has died out (the response is even, so 1 + O(ω²)), and a
// symmetric pulse far from the ends stays symmetric about its centre.
TEST(Filtfilt, KeepsConstantsLinesAndSymmetry) {
  auto tf = butterworth(3, 5.0, 480.0);
  ASSERT_TRUE(tf.ok());
  const std::vector<double> constant(200, -3.25);
  auto c = filtfilt(*tf, constant);
  ASSERT_TRUE(c.ok());
  for (double v : *c) EXPECT_NEAR(v, -3.25, 1e-10);

  std::vector<double> line(3000);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 2.5 - 0.01 * static_cast<double>(i);
  auto y = filtfilt(*tf, line);
  ASSERT_TRUE(y.ok());
  EXPECT_GT(std::abs((*y)[0] - line[0]), 1e-4);  // the transient this test steps around is real
  for (std::size_t i = 1000; i < 2000; ++i) EXPECT_NEAR((*y)[i], line[i], 1e-9) << i;

  std::vector<double> pulse(4001, 0.0);
  for (std::size_t i = 1980; i <= 2020; ++i) pulse[i] = 1.0;
  auto p = filtfilt(*tf, pulse);
  ASSERT_TRUE(p.ok());
  for (std::size_t i = 1500; i < 2000; ++i) EXPECT_NEAR((*p)[i], (*p)[4000 - i], 1e-12) << i;
  EXPECT_EQ(std::max_element(p->begin(), p->end()) - p->begin(), 2000);
}

TEST(Filtfilt, RejectsBadCoefficients) {
  const std::vector<double> x(100, 1.0);
  EXPECT_FALSE(filtfilt(std::vector<double>{1.0}, std::vector<double>{0.0, 1.0}, x).ok());
  EXPECT_FALSE(filtfilt(std::vector<double>{}, std::vector<double>{1.0}, x).ok());
  EXPECT_FALSE(
      lfilter(std::vector<double>{1.0, 1.0}, std::vector<double>{1.0}, x, std::vector<double>{})
          .ok());
}

TEST(FiltfiltInPlace, InterleavedSignalsAreBitIdenticalToOneAtATime) {
  // Runs of equal length (cut into groups of 2 to 4 lanes: 5 -> 3 + 2; 3; 9 -> 3 x 3; 8 -> 4 + 4;
  // 17 -> 4 x 3 + 5... as even as four lanes allow) and odd lengths between; the last one is too
  // short for the padding.
  std::vector<std::size_t> lengths = {1966, 1966, 1966, 1966, 1966, 500, 500, 500, 37};
  lengths.insert(lengths.end(), 9, 800);
  lengths.push_back(41);
  lengths.insert(lengths.end(), 8, 300);
  lengths.push_back(1966);
  lengths.insert(lengths.end(), 17, 120);
  lengths.push_back(12);
  for (double fs : {60.0, 120.0, 480.0}) {
    auto tf = butterworth(3, 5.0, fs);
    ASSERT_TRUE(tf.ok());
    std::vector<std::vector<double>> data;
    for (std::size_t s = 0; s < lengths.size(); ++s) {
      std::vector<double> x(lengths[s]);
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = std::sin(0.013 * static_cast<double>(i * (s + 1))) + 0.1 * static_cast<double>(s);
      }
      data.push_back(x);
    }
    std::vector<std::vector<double>> expected;
    for (std::size_t s = 0; s + 1 < data.size(); ++s) {
      auto y = filtfilt(*tf, data[s]);
      ASSERT_TRUE(y.ok());
      expected.push_back(*y);
    }
    std::vector<std::span<double>> spans(data.begin(), data.end() - 1);
    EXPECT_EQ(filtfilt_in_place(*tf, spans), "");
    for (std::size_t s = 0; s < expected.size(); ++s) {
      EXPECT_EQ(data[s], expected[s]) << "signal " << s << " at " << fs << " Hz";
    }
    // The last one (12 samples) is shorter than the padding: filtfilt's own error.
    std::vector<std::span<double>> short_one = {data.back()};
    EXPECT_NE(filtfilt_in_place(*tf, short_one).find("too short"), std::string::npos);
  }
}

}  // namespace
}  // namespace holostep::stance
