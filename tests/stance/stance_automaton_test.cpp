#include "analysis/stance/stance_automaton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace holostep::stance {
namespace {

constexpr double kStill = 0.0;    // below the 0.0002 threshold: stance candidate
constexpr double kMoving = 0.01;  // above: swing candidate
constexpr double kGap = NAN;      // foot not tracked

// A criterion made of (value, frames) segments.
std::vector<double> criterion(const std::vector<std::pair<double, std::size_t>>& segments) {
  std::vector<double> c;
  for (const auto& [value, frames] : segments) c.insert(c.end(), frames, value);
  return c;
}

// The expected per-frame states, as (state, frames) segments.
std::vector<FootState> states(const std::vector<std::pair<FootState, std::size_t>>& segments) {
  std::vector<FootState> s;
  for (const auto& [state, frames] : segments) s.insert(s.end(), frames, state);
  return s;
}

constexpr auto kU = FootState::kUnknown;
constexpr auto kSt = FootState::kStance;
constexpr auto kSw = FootState::kSwing;

AutomatonResult run(const std::vector<double>& c, double rate = 480.0) {
  auto r = run_automaton(c, rate, StanceSettings{});
  EXPECT_TRUE(r.ok());
  return r.ok() ? r.value() : AutomatonResult{};
}

TEST(Automaton, SwingToStanceStartsAtFirstFrameOfConfirmedRun) {
  const auto r = run(criterion({{kMoving, 100}, {kStill, 80}, {kMoving, 60}}));
  EXPECT_EQ(r.states, states({{kSw, 100}, {kSt, 80}, {kSw, 60}}));
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_EQ(r.stances[0], (StanceInterval{100, 179}));
}

// Figure 3: a 10-frame swing blip inside a stance is not confirmed: all stance.
TEST(Automaton, ShortSwingBlipExtendsStance) {
  const auto r = run(criterion({{kStill, 100}, {kMoving, 10}, {kStill, 100}}));
  EXPECT_EQ(r.states, states({{kSt, 210}}));
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_EQ(r.stances[0], (StanceInterval{0, 209}));
}

// Figure 3: a 30-frame stance blip inside a swing (< 50) is not confirmed: all swing.
TEST(Automaton, ShortStanceBlipExtendsSwing) {
  const auto r = run(criterion({{kMoving, 100}, {kStill, 30}, {kMoving, 100}}));
  EXPECT_EQ(r.states, states({{kSw, 230}}));
  EXPECT_TRUE(r.stances.empty());
}

TEST(Automaton, ConfirmationLengthsAreInclusiveAt480Hz) {
  // Swing needs 25 frames, stance 50.
  EXPECT_EQ(run(criterion({{kStill, 60}, {kMoving, 25}, {kStill, 60}})).states,
            states({{kSt, 60}, {kSw, 25}, {kSt, 60}}));
  EXPECT_EQ(run(criterion({{kStill, 60}, {kMoving, 24}, {kStill, 60}})).states,
            states({{kSt, 144}}));
  EXPECT_EQ(run(criterion({{kMoving, 60}, {kStill, 50}, {kMoving, 60}})).states,
            states({{kSw, 60}, {kSt, 50}, {kSw, 60}}));
  EXPECT_EQ(run(criterion({{kMoving, 60}, {kStill, 49}, {kMoving, 60}})).states,
            states({{kSw, 169}}));
}

// At 60 Hz the same durations are round(50/8) = 6 and round(25/8) = 3 frames.
TEST(Automaton, ConfirmationScalesWithRateAt60Hz) {
  EXPECT_EQ(run(criterion({{kStill, 10}, {kMoving, 3}, {kStill, 10}}), 60.0).states,
            states({{kSt, 10}, {kSw, 3}, {kSt, 10}}));
  EXPECT_EQ(run(criterion({{kStill, 10}, {kMoving, 2}, {kStill, 10}}), 60.0).states,
            states({{kSt, 22}}));
  EXPECT_EQ(run(criterion({{kMoving, 10}, {kStill, 6}, {kMoving, 10}}), 60.0).states,
            states({{kSw, 10}, {kSt, 6}, {kSw, 10}}));
  EXPECT_EQ(run(criterion({{kMoving, 10}, {kStill, 5}, {kMoving, 10}}), 60.0).states,
            states({{kSw, 25}}));
  EXPECT_EQ(run(criterion({{kMoving, 2}, {kStill, 6}}), 60.0).states, states({{kU, 2}, {kSt, 6}}));
  const auto r = run(criterion({{kMoving, 10}, {kStill, 8}, {kMoving, 1}, {kStill, 8}}), 60.0);
  ASSERT_EQ(r.stances.size(), 1u);
  EXPECT_EQ(r.stances[0], (StanceInterval{10, 26}));
}

TEST(Automaton, UnknownUntilFirstConfirmedRun) {
  // A confirmed run at frame 0 takes its state from frame 0.
  EXPECT_EQ(run(criterion({{kStill, 50}, {kMoving, 30}})).states, states({{kSt, 50}, {kSw, 30}}));
  // A short first run stays Unknown; the state starts with the first confirmed run.
  EXPECT_EQ(run(criterion({{kMoving, 10}, {kStill, 60}})).states, states({{kU, 10}, {kSt, 60}}));
  EXPECT_EQ(run(criterion({{kStill, 30}, {kMoving, 40}})).states, states({{kU, 30}, {kSw, 40}}));
  // Alternating short runs never confirm anything.
  EXPECT_EQ(run(criterion({{kStill, 20}, {kMoving, 10}, {kStill, 20}})).states, states({{kU, 50}}));
  EXPECT_TRUE(run({}).states.empty());
}

TEST(Automaton, MissingCriterionResetsToUnknown) {
  const auto r =
      run(criterion({{kStill, 60}, {kGap, 5}, {kMoving, 10}, {kStill, 60}, {kMoving, 30}}));
  EXPECT_EQ(r.states, states({{kSt, 60}, {kU, 15}, {kSt, 60}, {kSw, 30}}));
  ASSERT_EQ(r.stances.size(), 2u);
  EXPECT_EQ(r.stances[0], (StanceInterval{0, 59}));
  EXPECT_EQ(r.stances[1], (StanceInterval{75, 134}));
}

TEST(Automaton, ThresholdIsStrict) {
  const StanceSettings s;
  std::vector<double> c(60, s.threshold_per480);
  EXPECT_EQ(run(c).states, states({{kSw, 60}}));
  std::vector<double> below(60, std::nextafter(s.threshold_per480, 0.0));
  EXPECT_EQ(run(below).states, states({{kSt, 60}}));
}

TEST(Automaton, ExplicitFramesAndRuns) {
  const auto r = run_automaton_frames(criterion({{1.0, 4}, {-1.0, 2}, {1.0, 4}}), 0.0, 2, 3);
  EXPECT_EQ(r.states, states({{kSw, 4}, {kSt, 2}, {kSw, 4}}));
  EXPECT_EQ(runs_of(r.states, kSw), (std::vector<StanceInterval>{{0, 3}, {6, 9}}));
}

TEST(Automaton, BadRateIsAnError) {
  EXPECT_FALSE(run_automaton(std::vector<double>{0.0}, 0.0, StanceSettings{}).ok());
  EXPECT_FALSE(run_automaton(std::vector<double>{0.0}, NAN, StanceSettings{}).ok());
}

}  // namespace
}  // namespace holostep::stance
