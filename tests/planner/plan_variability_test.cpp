// Variability 0 takes the model's most likely choices; variability 1 over many seeds draws them
// with the model's probabilities (a crowd shows the model's variety); in between, the choices
// concentrate on the most likely as the variability falls.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/core/support_pose.h"
#include "runtime/model/stepping_model.h"
#include "runtime/planner/plan_footsteps_job.h"
#include "tests/planner/model_fixtures.h"
#include "tests/planner/plan_request_fixtures.h"

namespace holostep::runtime {
namespace {

constexpr std::array<double, 17> kCounts = {0, 0, 0.3, 0.5, 0.2, 0, 0, 0, 0,
                                            0, 0, 0,   0,   0,   0, 0, 0};
constexpr std::array<double, 3> kStrategy = {0.25, 0.55, 0.2};

Plan plan_with(const SteppingModel* model, std::uint64_t seed, float variability) {
  PlanRequest r = test::request_to(0.0f, 0.12f, 0.0f);  // a small step forward: 2..4 all fit
  r.options.seed = seed;
  r.options.variability = variability;
  Plan plan;
  PlanFootstepsJob job;
  job.model = model;
  job.request = r;
  job.limits = default_limits(model, kPopulationSubject);
  job.output = &plan;
  EXPECT_TRUE(job.Run().ok());
  return plan;
}

TEST(PlanVariability, ZeroGivesTheMostLikelyChoices) {
  const ModelPtr model = test::probability_model(0.3, kCounts, kStrategy);
  ASSERT_NE(model, nullptr);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Plan p = plan_with(model.get(), seed, 0.0f);
    EXPECT_EQ(p.starting_foot, Foot::kRight);
    EXPECT_EQ(p.step_count, 3);
    EXPECT_EQ(p.strategy, Strategy::kShortestPath);
    EXPECT_EQ(p.override_count, 0);
    EXPECT_NEAR(p.p_left, 0.3f, 1e-6f);
    EXPECT_NEAR(p.p_step_count[3], 0.5f, 1e-6f);
  }
}

// Within 4 standard errors of a binomial share.
void expect_share(int hits, int n, double p, const char* what) {
  const double se = std::sqrt(p * (1.0 - p) / n);
  EXPECT_NEAR(static_cast<double>(hits) / n, p, 4.0 * se) << what;
}

TEST(PlanVariability, OneReproducesTheModelsProbabilitiesOverACrowd) {
  const ModelPtr model = test::probability_model(0.3, kCounts, kStrategy);
  ASSERT_NE(model, nullptr);
  const int n = 4000;
  int left = 0, overrides = 0;
  std::array<int, 17> count{};
  std::array<int, 3> strategy{};
  for (int seed = 0; seed < n; ++seed) {
    const Plan p = plan_with(model.get(), static_cast<std::uint64_t>(seed) * 7919u + 1u, 1.0f);
    left += p.starting_foot == Foot::kLeft;
    ++count[p.step_count];
    ++strategy[static_cast<int>(p.strategy)];
    overrides += p.override_count;
  }
  EXPECT_EQ(overrides, 0) << "no choice may be changed here, or the shares would move";
  expect_share(left, n, 0.3, "starting foot left");
  for (int c = 2; c <= 4; ++c) expect_share(count[c], n, kCounts[c], "step count");
  EXPECT_EQ(count[2] + count[3] + count[4], n);
  for (int s = 0; s < 3; ++s) expect_share(strategy[s], n, kStrategy[s], "strategy");
}

TEST(PlanVariability, HalfSharpensTowardTheMostLikely) {
  const ModelPtr model = test::probability_model(0.3, kCounts, kStrategy);
  ASSERT_NE(model, nullptr);
  const int n = 4000;
  int left = 0;
  for (int seed = 0; seed < n; ++seed) {
    left += plan_with(model.get(), static_cast<std::uint64_t>(seed) + 17u, 0.5f).starting_foot ==
            Foot::kLeft;
  }
  // p^(1/v) normalised: 0.09 / (0.09 + 0.49).
  expect_share(left, n, 0.09 / 0.58, "left at variability 0.5");
}

TEST(PlanVariability, TimingVariesWithVariabilityAndIsMedianAtZero) {
  const ModelPtr model = test::probability_model(0.3, kCounts, kStrategy, false);
  ASSERT_NE(model, nullptr);
  const StepStatistics& st = step_statistics(*model, kPopulation);
  const Plan a = plan_with(model.get(), 1, 0.0f);
  const Plan b = plan_with(model.get(), 2, 0.0f);
  EXPECT_FLOAT_EQ(a.footprints[0].lift_s, b.footprints[0].lift_s);
  EXPECT_NEAR(a.footprints[0].lift_s,
              std::max(quantile_at(st.first_lift_s, 0.5f), HumanLimits{}.min_first_lift_s), 1e-5);
  EXPECT_NEAR(a.footprints[0].land_s - a.footprints[0].lift_s, quantile_at(st.swing_s, 0.5f), 1e-5);
  double spread = 0.0;
  for (int seed = 0; seed < 200; ++seed) {
    const Plan p = plan_with(model.get(), static_cast<std::uint64_t>(seed), 1.0f);
    spread = std::max(
        spread, std::abs(static_cast<double>(p.footprints[0].land_s - p.footprints[0].lift_s) -
                         quantile_at(st.swing_s, 0.5f)));
  }
  EXPECT_GT(spread, 0.05) << "variability 1 draws the swing from its distribution";
}

// With the model's timing, a swing at variability 0 is the model's mean for that move plus the
// median of each part of its spread (the episode's and the move's), and variability 1 draws it.
TEST(PlanVariability, ModelledSwingIsItsMeanAtZeroAndVariesAtOne) {
  const ModelPtr model = test::probability_model(0.3, kCounts, kStrategy);
  ASSERT_NE(model, nullptr);
  const DurationModel& sw = timing_model(*model, kPopulation).swing_s;
  ASSERT_TRUE(sw.fitted);
  const PlanRequest r = test::request_to(0.0f, 0.12f, 0.0f);
  const Plan a = plan_with(model.get(), 1, 0.0f);
  const Footprint& f = a.footprints[0];
  const GroundPose& from = f.foot == Foot::kLeft ? r.start.left : r.start.right;
  const GroundPose& other = f.foot == Foot::kLeft ? r.start.right : r.start.left;
  const MoveMeasures m = measure_move(from, f.pose, other);
  const double expected =
      mean_swing_s(sw, move_terms(m.displacement / r.body_height_m, m.turn_rad), true,
                   a.step_count == 1) +
      quantile_at(sw.episode_residual, 0.5f) +
      quantile_at(sw.move_residual[place_in_plan(true, a.step_count == 1)], 0.5f);
  EXPECT_NEAR(f.land_s - f.lift_s, expected, 1e-5);
  double spread = 0.0;
  for (int seed = 0; seed < 200; ++seed) {
    const Plan p = plan_with(model.get(), static_cast<std::uint64_t>(seed), 1.0f);
    if (p.step_count != a.step_count) continue;
    spread = std::max(
        spread,
        std::abs(static_cast<double>(p.footprints[0].land_s - p.footprints[0].lift_s) - expected));
  }
  EXPECT_GT(spread, 0.05) << "variability 1 draws the swing from the model's spread";
}

}  // namespace
}  // namespace holostep::runtime
