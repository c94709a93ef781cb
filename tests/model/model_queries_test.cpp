// The runtime queries against independent computations: each predictor kind written out by hand
// in the test, coverage, the priors' documented properties, nearest exemplars by brute force, and
// no allocation in any query.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "runtime/model/gamma_bins.h"
#include "runtime/model/model_loader.h"
#include "runtime/model/model_priors.h"
#include "tests/model/prior_model_doc.h"

// Allocations made so far by this test binary (allocation_counter_test.cpp).
long allocations_so_far();

namespace holostep::runtime {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

json default_doc() { return test::prior_model_doc(); }

// Every cell counted: the whole space within the outer ring is covered.
void cover_everything(json& sub) {
  for (auto& bin : sub["coverage"]["counts"]) {
    for (auto& ring : bin) {
      for (auto& c : ring) c = 1;
    }
  }
}

ModelPtr load(const json& d) {
  auto m = load_model_buffer(d.dump(), "test");
  EXPECT_TRUE(m.ok()) << m.error().message();
  return m.ok() ? m.value() : nullptr;
}

double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

TEST(GammaBins, BoundariesAsDocumented) {
  EXPECT_EQ(gamma_bin(0.0), 0);
  EXPECT_EQ(gamma_bin(22.4999), 0);
  EXPECT_EQ(gamma_bin(22.5), 1);
  EXPECT_EQ(gamma_bin(-22.5), 0);
  EXPECT_EQ(gamma_bin(-22.5001), 7);
  EXPECT_EQ(gamma_bin(157.5), 4);
  EXPECT_EQ(gamma_bin(180.0), 4);
  EXPECT_EQ(gamma_bin(-179.0), 4);
  EXPECT_EQ(gamma_bin(-157.5), 5);
  EXPECT_EQ(gamma_bin(-90.0), 6);
  for (int b = 0; b < kGammaBinCount; ++b) EXPECT_EQ(gamma_bin(kGammaBinCentreDeg[b]), b);
}

TEST(Quantiles, LinearBetweenLevels) {
  Quantiles q;
  q.values = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_FLOAT_EQ(quantile_at(q, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(quantile_at(q, 0.5f), 4.0f);
  EXPECT_FLOAT_EQ(quantile_at(q, 0.375f), 3.5f);  // halfway between 0.25 and 0.5
  EXPECT_FLOAT_EQ(quantile_at(q, 0.025f), 0.5f);
  EXPECT_FLOAT_EQ(quantile_at(q, 2.0f), 8.0f);
  EXPECT_FLOAT_EQ(quantile_at(q, -1.0f), 0.0f);
  EXPECT_FLOAT_EQ(quantile_at(q, std::nanf("")), 4.0f);
}

TEST(MostLikelyStepCount, TheMostProbableAndTheSmallerOfEquals) {
  std::array<double, kMaxStepCount + 1> p{};
  p[2] = 0.5;
  p[3] = 0.5;
  EXPECT_EQ(most_likely_step_count(p), 2);
  p[2] = 0.3;
  p[3] = 0.25;
  p[4] = 0.45;
  EXPECT_EQ(most_likely_step_count(p), 4);
}

TEST(ModelQueries, PriorOnlyModelAnswersThePriors) {
  auto m = load_model_buffer(default_doc().dump());
  ASSERT_TRUE(m.ok());
  const SteppingModel& model = *m.value();
  // A model of no data covers nothing: every answer is the documented prior.
  const ModelTarget right{0.2, 0.1, 0.0};
  EXPECT_LT(predict_p_left(model, kPopulation, right), 0.1);  // same side
  const ModelTarget turn_left{0.0, 0.0, 90.0};
  EXPECT_NEAR(predict_p_left(model, kPopulation, turn_left), sigmoid(kPriorTurnWeight), 1e-12);
  std::array<double, kMaxStepCount + 1> p{};
  // A half turn in place: at most 4 steps (stepping.md item 4) and no fewer than a quarter turn.
  predict_step_count(model, kPopulation, {0.0, 0.0, 180.0}, p);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
  const int half = most_likely_step_count(p);
  EXPECT_GE(half, 2);
  EXPECT_LE(half, 4);
  predict_step_count(model, kPopulation, {0.0, 0.0, 90.0}, p);
  EXPECT_LE(most_likely_step_count(p), half);
  const auto s = predict_strategy(model, kPopulation, {0.0, 0.0, 90.0});
  EXPECT_EQ(s[2], 1.0);  // a turn in place is "other" by the label's definition
  EXPECT_EQ(step_statistics(model, kPopulation).swing_s.count, 0);
  EXPECT_FALSE(covers(model, kPopulation, right));
}

TEST(ModelQueries, LogisticStartingFoot) {
  json d = default_doc();
  cover_everything(d["population"]);
  d["population"]["starting_foot"]["predictor"] = {
      {"kind", "logistic"},
      {"terms", {"1", "dx", "sin_g", "dy_sin_g", "abs_sin_half_g", "dxdy_sin_g"}},
      {"coef", {0.3, -12.0, 1.5, 2.0, -0.7, 4.0}}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 200; ++i) {
    const double dx = u(rng) * 0.8;
    const double dy = u(rng) * 0.8;
    const double g = u(rng) * 359.0;
    const double gr = g * kPi / 180.0;
    const double z = 0.3 - 12.0 * dx + 1.5 * std::sin(gr) + 2.0 * dy * std::sin(gr) -
                     0.7 * std::fabs(std::sin(gr / 2)) + 4.0 * dx * dy * std::sin(gr);
    const ModelTarget t{dx, dy, g};
    if (!covers(*m, kPopulation, t)) continue;
    EXPECT_NEAR(predict_p_left(*m, kPopulation, t), sigmoid(z), 1e-12);
  }
}

TEST(ModelQueries, QdaIsTheGaussianLogDensityRatio) {
  json d = default_doc();
  cover_everything(d["population"]);
  const double a = 0.4;  // rotation angle of the left class's axes
  json left = {{"label", "left"},
               {"count", 6},
               {"prior", 0.6},
               {"mean", {-0.1, 0.05}},
               {"rotation", {{std::cos(a), -std::sin(a)}, {std::sin(a), std::cos(a)}}},
               {"scalings", {0.02, 0.005}}};
  json right = {{"label", "right"},
                {"count", 4},
                {"prior", 0.4},
                {"mean", {0.12, 0.0}},
                {"rotation", {{1.0, 0.0}, {0.0, 1.0}}},
                {"scalings", {0.01, 0.03}}};
  json bins = d["population"]["starting_foot"]["qda"]["bins"];
  bins[2] = {{"count", 10}, {"fitted", true}, {"classes", {left, right}}};
  d["population"]["starting_foot"]["qda"]["bins"] = bins;
  d["population"]["starting_foot"]["predictor"] = {{"kind", "qda"}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  // log N(x; mu, C) with C = R diag(S) R^T, written out for 2-D.
  auto log_density = [](double x, double y, double mx, double my, double c00, double c01,
                        double c11) {
    const double det = c00 * c11 - c01 * c01;
    const double ex = x - mx;
    const double ey = y - my;
    const double q = (c11 * ex * ex - 2 * c01 * ex * ey + c00 * ey * ey) / det;
    return -0.5 * (q + std::log(det));
  };
  const double c = std::cos(a);
  const double s = std::sin(a);
  const double l00 = c * c * 0.02 + s * s * 0.005;
  const double l01 = c * s * 0.02 - s * c * 0.005;
  const double l11 = s * s * 0.02 + c * c * 0.005;
  for (double x = -0.3; x <= 0.3; x += 0.05) {
    for (double y = -0.3; y <= 0.3; y += 0.05) {
      const double z = log_density(x, y, -0.1, 0.05, l00, l01, l11) + std::log(0.6) -
                       log_density(x, y, 0.12, 0.0, 0.01, 0.0, 0.03) - std::log(0.4);
      EXPECT_NEAR(qda_logit_left(m->sub_model(kPopulation).starting_foot.qda[2], x, y), z,
                  1e-9 * std::max(1.0, std::fabs(z)));
      const ModelTarget t{x, y, 90.0};
      if (covers(*m, kPopulation, t)) {
        EXPECT_NEAR(predict_p_left(*m, kPopulation, t), sigmoid(z), 1e-12);
      }
    }
  }
  // A bin that was not fitted answers with the prior.
  const ModelTarget t{0.1, 0.1, 0.0};
  EXPECT_NEAR(predict_p_left(*m, kPopulation, t), sigmoid(prior_logit_left(t)), 1e-15);
  // Shrunk toward the prior with m = 5 against n = 10: a third of the way.
  d["population"]["starting_foot"]["predictor"] = {{"kind", "qda_shrunk"}, {"prior_episodes", 5}};
  auto shrunk = load(d);
  const ModelTarget u{0.05, -0.05, 95.0};
  const double q = qda_logit_left(shrunk->sub_model(kPopulation).starting_foot.qda[2], 0.05, -0.05);
  EXPECT_NEAR(predict_p_left(*shrunk, kPopulation, u),
              sigmoid(2.0 / 3.0 * q + 1.0 / 3.0 * prior_logit_left(u)), 1e-12);
}

TEST(ModelQueries, KnnCountsTheNearestPoints) {
  json d = default_doc();
  cover_everything(d["population"]);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::uniform_int_distribution<int> count(2, 6);
  json points = json::array();
  struct P {
    double x, y, g;
    int c;
  };
  std::vector<P> ps;
  for (int i = 0; i < 150; ++i) {
    P p{std::round(u(rng) * 1000) / 1000, std::round(u(rng) * 1000) / 1000,
        std::round(u(rng) * 4490.0) / 10, count(rng)};
    ps.push_back(p);
    points.push_back(
        {std::lround(p.x * 1000), std::lround(p.y * 1000), std::lround(p.g * 10), p.c});
  }
  d["population"]["step_count"]["predictor"] = {
      {"kind", "knn"},           {"k", 7},
      {"gamma_scale_bh", 0.25},  {"position_unit_bh", 0.001},
      {"heading_unit_deg", 0.1}, {"points", points}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  for (int trial = 0; trial < 50; ++trial) {
    const ModelTarget t{u(rng) * 0.5, u(rng) * 0.5, u(rng) * 449.0};
    std::vector<std::pair<double, int>> dist;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double tg = t.gamma_deg * kPi / 180;
      const double pg = ps[i].g * kPi / 180;
      const double dc = std::cos(tg) - std::cos(pg);
      const double ds = std::sin(tg) - std::sin(pg);
      dist.push_back({std::pow(t.dx_bh - ps[i].x, 2) + std::pow(t.dy_bh - ps[i].y, 2) +
                          0.0625 * (dc * dc + ds * ds),
                      static_cast<int>(i)});
    }
    std::stable_sort(dist.begin(), dist.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::array<double, kMaxStepCount + 1> want{};
    for (int j = 0; j < 7; ++j) want[ps[dist[j].second].c] += 1.0 / 7;
    std::array<double, kMaxStepCount + 1> got{};
    predict_step_count(*m, kPopulation, t, got);
    if (!covers(*m, kPopulation, t)) continue;
    for (int c = 0; c <= kMaxStepCount; ++c) EXPECT_NEAR(got[c], want[c], 1e-12) << c;
  }
}

TEST(ModelQueries, MultinomialCountsAndSoftmaxStrategy) {
  json d = default_doc();
  cover_everything(d["population"]);
  d["population"]["step_count"]["predictor"] = {
      {"kind", "multinomial"},
      {"counts", {2, 3, 5}},
      {"terms", {"1", "dist", "abs_sin_half_g"}},
      {"coef", {{0.0, 0.0, 0.0}, {-1.0, 8.0, 1.0}, {-4.0, 12.0, 3.0}}}};
  d["population"]["strategy"]["predictor"] = {{"kind", "softmax"},
                                              {"terms", {"1", "cos_g"}},
                                              {"coef", {{-1.0, 0.5}, {0.0, 0.0}, {-2.0, 1.0}}}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  const ModelTarget t{0.1, 0.2, 120.0};
  ASSERT_TRUE(covers(*m, kPopulation, t));
  const double dist = std::hypot(0.1, 0.2);
  const double h = std::fabs(std::sin(60.0 * kPi / 180));
  const double s3 = -1.0 + 8.0 * dist + h;
  const double s5 = -4.0 + 12.0 * dist + 3.0 * h;
  const double z = 1.0 + std::exp(s3) + std::exp(s5);
  std::array<double, kMaxStepCount + 1> p{};
  predict_step_count(*m, kPopulation, t, p);
  EXPECT_NEAR(p[2], 1.0 / z, 1e-12);
  EXPECT_NEAR(p[3], std::exp(s3) / z, 1e-12);
  EXPECT_NEAR(p[5], std::exp(s5) / z, 1e-12);
  EXPECT_EQ(p[4], 0.0);
  const double cg = std::cos(120.0 * kPi / 180);
  const double e0 = std::exp(-1.0 + 0.5 * cg);
  const double e2 = std::exp(-2.0 + cg);
  const auto s = predict_strategy(*m, kPopulation, t);
  EXPECT_NEAR(s[0], e0 / (e0 + 1.0 + e2), 1e-12);
  EXPECT_NEAR(s[1], 1.0 / (e0 + 1.0 + e2), 1e-12);
  // The fitted softmax answers near the origin too (only the prior applies the turn-in-place
  // rule).
  EXPECT_LT(predict_strategy(*m, kPopulation, {0.02, 0.03, 120.0})[2], 0.5);
}

TEST(ModelQueries, SameSideStartingFoot) {
  json d = default_doc();
  cover_everything(d["population"]);
  d["population"]["starting_foot"]["predictor"] = {{"kind", "same_side"}, {"p_same", 0.8}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR(predict_p_left(*m, kPopulation, {0.2, 0.1, -90.0}), 0.2, 1e-15);   // right
  EXPECT_NEAR(predict_p_left(*m, kPopulation, {-0.2, 0.1, 90.0}), 0.8, 1e-15);   // left
  EXPECT_NEAR(predict_p_left(*m, kPopulation, {0.0, 0.0, 135.0}), 0.8, 1e-15);   // left turn
  EXPECT_NEAR(predict_p_left(*m, kPopulation, {0.0, 0.0, -135.0}), 0.2, 1e-15);  // right turn
}

// A grid of 3 x 2 planar nodes (0.1 bh apart from (-0.1, 0)) and 4 gamma nodes (0, 90, 180, 270
// degrees), interpolated by hand: trilinear inside, clamped beyond the planar edges, periodic in
// gamma (-45 degrees lies halfway between the 270 and the 0 node).
TEST(ModelQueries, GridPredictorsInterpolateTheirNodes) {
  json d = default_doc();
  cover_everything(d["population"]);
  const int nx = 3, ny = 2, ng = 4;
  auto node_p = [](int x, int y, int g) { return 0.1 + 0.2 * x + 0.05 * y + 0.1 * g; };
  json foot = json::array();
  json counts = json::array();
  json strategy = json::array();
  for (int g = 0; g < ng; ++g) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const long v = std::lround(node_p(x, y, g) * 1000.0);
        foot.push_back(v);
        counts.push_back(v);         // weight of 2 steps
        counts.push_back(1000 - v);  // weight of 4 steps
        strategy.push_back(100);
        strategy.push_back(v);
        strategy.push_back(900 - v);
      }
    }
  }
  auto grid = [&](const json& values) {
    return json{{"dx0_bh", -0.1}, {"dy0_bh", 0.0},     {"step_bh", 0.1}, {"nx", nx},
                {"ny", ny},       {"gamma_nodes", ng}, {"unit", 0.001},  {"values", values}};
  };
  d["population"]["starting_foot"]["predictor"] = {{"kind", "grid"}, {"grid", grid(foot)}};
  d["population"]["step_count"]["predictor"] = {
      {"kind", "grid"}, {"counts", {2, 4}}, {"grid", grid(counts)}};
  d["population"]["strategy"]["predictor"] = {{"kind", "grid"}, {"grid", grid(strategy)}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  // Trilinear in (x, y, g) of a function linear in each: the function itself.
  auto want = [&](double dx, double dy, double gamma) {
    const double x = std::clamp((dx + 0.1) / 0.1, 0.0, 2.0);
    const double y = std::clamp(dy / 0.1, 0.0, 1.0);
    double g = std::fmod(gamma, 360.0);
    if (g < 0) g += 360.0;
    g /= 90.0;
    // Periodic: between node 3 and node 0 the value goes back from node 3's to node 0's.
    const double gv = g <= 3.0 ? 0.1 * g : 0.3 * (4.0 - g);
    return 0.1 + 0.2 * x + 0.05 * y + gv;
  };
  for (const ModelTarget t : {ModelTarget{0.03, 0.04, 30.0}, ModelTarget{-0.3, 0.5, 200.0},
                              ModelTarget{0.12, 0.02, -45.0}, ModelTarget{0.0, 0.1, 270.0}}) {
    ASSERT_TRUE(covers(*m, kPopulation, t));
    const double p = want(t.dx_bh, t.dy_bh, t.gamma_deg);
    EXPECT_NEAR(predict_p_left(*m, kPopulation, t), p, 1e-12) << t.dx_bh << " " << t.gamma_deg;
    std::array<double, kMaxStepCount + 1> c{};
    predict_step_count(*m, kPopulation, t, c);
    EXPECT_NEAR(c[2], p, 1e-12);
    EXPECT_NEAR(c[4], 1.0 - p, 1e-12);
    EXPECT_EQ(c[3], 0.0);
    const auto s = predict_strategy(*m, kPopulation, t);
    EXPECT_NEAR(s[0], 0.1, 1e-12);
    EXPECT_NEAR(s[1], p, 1e-12);
    EXPECT_NEAR(s[0] + s[1] + s[2], 1.0, 1e-12);
  }
}

TEST(ModelQueries, CoverageUsesTheNeighbourhood) {
  json d = default_doc();
  auto& counts = d["population"]["coverage"]["counts"];
  counts[2][3][1] = 1;  // gamma 90 bin, ring 0.25..0.35, sector centred on 45 deg (front-left)
  d["population"]["starting_foot"]["predictor"] = {
      {"kind", "logistic"}, {"terms", {"1"}}, {"coef", {3.0}}};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  const double r = 0.3;
  auto at = [&](double bearing_deg, double g) {
    const double b = bearing_deg * kPi / 180;
    return ModelTarget{-r * std::sin(b), r * std::cos(b), g};
  };
  EXPECT_TRUE(covers(*m, kPopulation, at(45, 90)));
  EXPECT_TRUE(covers(*m, kPopulation, at(90, 135)));  // neighbour sector and bin
  EXPECT_TRUE(covers(*m, kPopulation, at(0, 45)));
  EXPECT_FALSE(covers(*m, kPopulation, at(135, 90)));  // two sectors away
  EXPECT_FALSE(covers(*m, kPopulation, at(45, 180)));  // two bins away
  EXPECT_FALSE(covers(*m, kPopulation, at(45, 90 + 0 * r) /*same*/) == false);
  EXPECT_FALSE(covers(*m, kPopulation, {0.0, 0.7, 90.0}));  // beyond the outer ring
  // Covered: the fitted predictor; not covered: the prior.
  EXPECT_NEAR(predict_p_left(*m, kPopulation, at(45, 90)), sigmoid(3.0), 1e-12);
  const ModelTarget far = at(180, 90);
  EXPECT_NEAR(predict_p_left(*m, kPopulation, far), sigmoid(prior_logit_left(far)), 1e-12);
}

json exemplar(double dx, double dy, double g, const char* foot, int moves) {
  json mv = json::array();
  for (int i = 0; i < moves; ++i) mv.push_back({i % 2, 10 * i, 20 * i, 0, 10 * i, 10 * i + 5});
  return {"t",       0,
          dx * 1000, dy * 1000,
          g * 10,    std::string(foot) == "left" ? 0 : 1,
          2,         {-80, 0, 0, 80, 0, 0},
          mv,        30,
          20};
}

TEST(ModelQueries, NearestExemplarsByBruteForce) {
  json d = default_doc();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  json items = json::array();
  struct E {
    double x, y, g;
    Foot f;
    int n;
  };
  std::vector<E> es;
  for (int i = 0; i < 80; ++i) {
    E e{u(rng), u(rng), std::round(u(rng) * 449.0 * 10) / 10, i % 3 ? Foot::kLeft : Foot::kRight,
        2 + i % 3};
    e.x = std::round(e.x * 1000) / 1000;
    e.y = std::round(e.y * 1000) / 1000;
    es.push_back(e);
    items.push_back(exemplar(e.x, e.y, e.g, e.f == Foot::kLeft ? "left" : "right", e.n));
  }
  d["exemplars"]["items"] = items;
  d["exemplars"]["subjects"] = {"s"};
  d["exemplars"]["gamma_scale_bh"] = 0.3;
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  const ModelTarget t{0.1, -0.05, 60.0};
  for (int mode = 0; mode < 3; ++mode) {
    const Foot left = Foot::kLeft;
    const Foot* foot = mode == 1 ? &left : nullptr;
    const int steps = mode == 2 ? 3 : 0;
    std::vector<std::pair<double, int>> want;
    for (std::size_t i = 0; i < es.size(); ++i) {
      if (foot && es[i].f != *foot) continue;
      if (steps && es[i].n != steps) continue;
      const double tg = t.gamma_deg * kPi / 180;
      const double eg = es[i].g * kPi / 180;
      const double dc = std::cos(tg) - std::cos(eg);
      const double ds = std::sin(tg) - std::sin(eg);
      want.push_back({std::pow(t.dx_bh - es[i].x, 2) + std::pow(t.dy_bh - es[i].y, 2) +
                          0.09 * (dc * dc + ds * ds),
                      static_cast<int>(i)});
    }
    std::stable_sort(want.begin(), want.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::array<int, 5> out{};
    const int n = nearest_exemplars(*m, t, foot, steps, out);
    ASSERT_EQ(n, 5);
    for (int j = 0; j < n; ++j) EXPECT_EQ(out[j], want[j].second) << mode << " " << j;
  }
  std::array<int, 4> none{};
  EXPECT_EQ(nearest_exemplars(*m, t, nullptr, 9, none), 0);
}

TEST(ModelQueries, QueriesDoNotAllocateAndAgreeAcrossThreads) {
  json d = default_doc();
  cover_everything(d["population"]);
  json points = json::array();
  for (int i = 0; i < 40; ++i) points.push_back({10 * i, 200 - 10 * i, 90 * i - 1790, 2 + i % 3});
  d["population"]["step_count"]["predictor"] = {
      {"kind", "knn"},           {"k", 5},
      {"gamma_scale_bh", 0.2},   {"position_unit_bh", 0.001},
      {"heading_unit_deg", 0.1}, {"points", points}};
  d["population"]["starting_foot"]["predictor"] = {
      {"kind", "logistic"}, {"terms", {"1", "dx", "sin_g"}}, {"coef", {0.1, -9.0, 1.2}}};
  json weights = json::array();
  for (int i = 0; i < 4 * 4 * 8 * 3; ++i) weights.push_back(1 + i % 7);
  d["population"]["strategy"]["predictor"] = {{"kind", "grid"},
                                              {"grid",
                                               {{"dx0_bh", -0.2},
                                                {"dy0_bh", -0.2},
                                                {"step_bh", 0.15},
                                                {"nx", 4},
                                                {"ny", 4},
                                                {"gamma_nodes", 8},
                                                {"unit", 0.001},
                                                {"values", weights}}}};
  d["exemplars"]["items"] = json::array({exemplar(0.1, 0.1, 45, "left", 3)});
  d["exemplars"]["subjects"] = {"s"};
  auto m = load(d);
  ASSERT_NE(m, nullptr);
  auto run_all = [&](double& sum) {
    std::array<double, kMaxStepCount + 1> p{};
    std::array<int, 4> near{};
    for (int i = 0; i < 200; ++i) {
      const ModelTarget t{0.002 * i - 0.2, 0.3 - 0.003 * i, 1.7 * i - 170.0};
      sum += predict_p_left(*m, kPopulation, t);
      predict_step_count(*m, kPopulation, t, p);
      sum += p[3];
      sum += predict_strategy(*m, kPopulation, t)[1];
      sum += predict_strategy_features(*m, kPopulation, t).step_length_bh.mean;
      sum += step_statistics(*m, kPopulation).swing_s.values[4];
      sum += covers(*m, kPopulation, t) ? 1.0 : 0.0;
      sum += nearest_exemplars(*m, t, nullptr, 0, near);
    }
  };
  double single = 0.0;
  const long before = allocations_so_far();
  run_all(single);
  EXPECT_EQ(allocations_so_far() - before, 0);
  std::vector<double> sums(4, 0.0);
  std::vector<std::thread> threads;
  for (double& s : sums) threads.emplace_back([&] { run_all(s); });
  for (auto& th : threads) th.join();
  for (double s : sums) EXPECT_EQ(s, single);
}

}  // namespace
}  // namespace holostep::runtime
