#include "analysis/stance/micro_step_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace holostep::stance {
namespace {

// 1.2 m subject: merge below 0.07 · 1.2 = 8.4 cm and 10°.
constexpr double kBodyHeight = 1.2;

double deg(double d) { return d * std::numbers::pi / 180.0; }

MicroStepResult filter(const std::vector<StancePose>& s) {
  auto r = filter_micro_steps(s, kBodyHeight, StanceSettings{});
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.value() : MicroStepResult{};
}

TEST(MicroStepFilter, ShuffleAtTheEndIsMerged) {
  const auto r = filter({{0, 99, 0.0, 0.0, 0.0},
                         {200, 299, 0.6, 0.0, 0.0},
                         {350, 449, 0.62, 0.0, 0.0}});  // 2 cm shuffle
  EXPECT_EQ(r.merged_into_previous, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(r.output_index, (std::vector<std::size_t>{0, 1, 1}));
  ASSERT_EQ(r.stances.size(), 2u);
  EXPECT_EQ(r.stances[1].start_frame, 200u);
  EXPECT_EQ(r.stances[1].end_frame, 449u);
  EXPECT_EQ(r.stances[1].merged_count, 1u);
  EXPECT_EQ(r.stances[1].first_input, 1u);
  EXPECT_NEAR(r.stances[1].x_m, 0.61, 1e-12);  // equal durations
  EXPECT_EQ(r.stances[0].merged_count, 0u);
}

TEST(MicroStepFilter, TenCentimetreStepIsKept) {
  const auto r = filter({{0, 99, 0.0, 0.0, 0.0}, {150, 249, 0.0, 0.10, 0.0}});
  EXPECT_EQ(r.merged_into_previous, (std::vector<bool>{false, false}));
  EXPECT_EQ(r.stances.size(), 2u);
}

TEST(MicroStepFilter, PivotInPlaceIsKeptSmallTurnIsMerged) {
  EXPECT_EQ(filter({{0, 99, 0.3, 0.3, deg(20)}, {150, 249, 0.3, 0.3, deg(35)}}).stances.size(), 2u);
  EXPECT_EQ(filter({{0, 99, 0.3, 0.3, deg(20)}, {150, 249, 0.3, 0.3, deg(25)}}).stances.size(), 1u);
  // The short way round across ±180°: 179° to -179° is a 2° turn.
  const auto r = filter({{0, 99, 0.0, 0.0, deg(179)}, {150, 249, 0.0, 0.0, deg(-179)}});
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_NEAR(r.stances[0].heading_rad, deg(180), 1e-12);
  // Both conditions are needed: a shuffle with a 12° turn is a step.
  EXPECT_EQ(filter({{0, 99, 0.0, 0.0, 0.0}, {150, 249, 0.02, 0.0, deg(12)}}).stances.size(), 2u);
}

TEST(MicroStepFilter, ChainOfShufflesMergesIntoOne) {
  const auto r = filter({{0, 99, 0.00, 0.0, 0.0},
                         {120, 219, 0.03, 0.0, 0.0},
                         {240, 339, 0.06, 0.0, 0.0},
                         {360, 459, 0.09, 0.0, 0.0},
                         {480, 579, 0.12, 0.0, 0.0}});
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_EQ(r.stances[0].start_frame, 0u);
  EXPECT_EQ(r.stances[0].end_frame, 579u);
  EXPECT_EQ(r.stances[0].merged_count, 4u);
  EXPECT_NEAR(r.stances[0].x_m, 0.06, 1e-12);
  EXPECT_EQ(r.merged_into_previous, (std::vector<bool>{false, true, true, true, true}));
}

TEST(MicroStepFilter, MergedPoseIsDurationWeighted) {
  const auto r = filter({{0, 99, 0.0, 0.0, 0.0}, {100 + 10, 100 + 10 + 299, 0.04, 0.02, deg(8)}});
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_NEAR(r.stances[0].x_m, 0.03, 1e-12);
  EXPECT_NEAR(r.stances[0].y_m, 0.015, 1e-12);
  EXPECT_NEAR(r.stances[0].heading_rad, deg(6), 1e-12);
}

TEST(MicroStepFilter, ThresholdsScaleWithBodyHeight) {
  const std::vector<StancePose> s = {{0, 99, 0.0, 0.0, 0.0}, {150, 249, 0.10, 0.0, 0.0}};
  auto tall = filter_micro_steps(s, 1.8, StanceSettings{});  // 12.6 cm: merged
  ASSERT_TRUE(tall.ok());
  EXPECT_EQ(tall->stances.size(), 1u);
}

TEST(MicroStepFilter, BadInputsAreErrors) {
  const StanceSettings settings;
  const std::vector<StancePose> overlapping = {{0, 99, 0, 0, 0}, {99, 150, 0, 0, 0}};
  auto r = filter_micro_steps(overlapping, kBodyHeight, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "stance 1");
  const std::vector<StancePose> backwards = {{10, 5, 0, 0, 0}};
  EXPECT_FALSE(filter_micro_steps(backwards, kBodyHeight, settings).ok());
  const std::vector<StancePose> nan_pose = {{0, 5, NAN, 0, 0}};
  EXPECT_FALSE(filter_micro_steps(nan_pose, kBodyHeight, settings).ok());
  EXPECT_FALSE(filter_micro_steps({}, 0.0, settings).ok());
  auto empty = filter_micro_steps({}, kBodyHeight, settings);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->stances.empty());
}

}  // namespace
}  // namespace holostep::stance
