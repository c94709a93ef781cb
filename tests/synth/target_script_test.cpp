// `holostep synth --target`: a script to a requested goal pelvis; the generated take's truth
// reaches that goal with the requested starting foot and move count, in both gaits, and what a
// person could not do is refused by the generator with a reason.
#include "analysis/synth/target_script.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/synth/synthetic_take.h"

namespace holostep::synth {
namespace {

struct Case {
  double dx_m, dy_m, gamma_deg;
  Foot first;
  int moves;
  TargetGait gait;
};

TEST(TargetScript, TheTakeReachesTheGoalWithTheRequestedFootAndMoves) {
  const Case cases[] = {{-0.30, 0.20, 90.0, Foot::kLeft, 3, TargetGait::kWalk},
                        {0.00, 0.45, 0.0, Foot::kRight, 2, TargetGait::kWalk},
                        {0.10, -0.35, 180.0, Foot::kRight, 4, TargetGait::kWalk},
                        {-0.45, 0.00, 0.0, Foot::kLeft, 4, TargetGait::kPairs},
                        {0.00, 0.00, -135.0, Foot::kRight, 3, TargetGait::kWalk}};
  for (const Case& c : cases) {
    TargetRequest r;
    r.dx_m = c.dx_m;
    r.dy_m = c.dy_m;
    r.gamma_deg = c.gamma_deg;
    r.first_foot = c.first;
    r.moves = c.moves;
    r.gait = c.gait;
    r.pelvis_start = {0.4, -0.3, deg_to_rad(-60.0)};
    const StepScript script = target_script(r);
    ASSERT_EQ(script.steps.size(), static_cast<std::size_t>(c.moves));
    TakeOptions options;
    options.rate_hz = 120.0;
    auto take = generate_take(script, options);
    ASSERT_TRUE(take.ok()) << take.error().message();
    const TakeTruth& t = take->truth;
    ASSERT_TRUE(t.starting_foot.has_value());
    EXPECT_EQ(*t.starting_foot, c.first);
    EXPECT_EQ(t.step_count, c.moves);
    EXPECT_NEAR(t.displacement_m.x, c.dx_m, 1e-6) << script.name;
    EXPECT_NEAR(t.displacement_m.y, c.dy_m, 1e-6) << script.name;
    EXPECT_NEAR(std::remainder(t.gamma_deg - c.gamma_deg, 360.0), 0.0, 1e-6) << script.name;
  }
}

TEST(TargetScript, GaitsPlaceTheFeetAsDocumented) {
  TargetRequest r;
  r.dx_m = -0.4;
  r.moves = 4;
  r.gait = TargetGait::kPairs;
  const StepScript pairs = target_script(r);
  // Pairs: the second foot joins the first at each half of the way (t = 0.5, 0.5, 1, 1).
  EXPECT_NEAR(pairs.steps[0].target.x_m, -0.2 - 0.1, 1e-12);
  EXPECT_NEAR(pairs.steps[1].target.x_m, -0.2 + 0.1, 1e-12);
  EXPECT_NEAR(pairs.steps[3].target.x_m, -0.4 + 0.1, 1e-12);
  r.gait = TargetGait::kWalk;
  r.dx_m = 0.0;
  r.dy_m = 0.6;
  r.moves = 3;
  const StepScript walk = target_script(r);
  // Walk: t = 1/2, 1, 1.
  EXPECT_NEAR(walk.steps[0].target.y_m, 0.3, 1e-12);
  EXPECT_NEAR(walk.steps[1].target.y_m, 0.6, 1e-12);
  EXPECT_NEAR(walk.steps[2].target.y_m, 0.6, 1e-12);
  EXPECT_EQ(walk.steps[1].foot, Foot::kRight);
  r.gait = TargetGait::kPairs;
  EXPECT_EQ(target_script(r).steps.size(), 4u);  // odd counts round up in pairs
}

TEST(TargetScript, WhatAPersonCannotDoIsRefused) {
  TargetRequest r;
  r.gamma_deg = 180.0;
  r.moves = 2;  // each foot would turn 180 degrees at once
  auto take = generate_take(target_script(r));
  ASSERT_FALSE(take.ok());
  EXPECT_NE(take.error().message().find("max 150"), std::string::npos) << take.error().message();
}

TEST(TargetScript, ParsesThreeNumbers) {
  TargetRequest r;
  EXPECT_TRUE(parse_target("-0.3,0.25,135", r));
  EXPECT_EQ(r.dx_m, -0.3);
  EXPECT_EQ(r.dy_m, 0.25);
  EXPECT_EQ(r.gamma_deg, 135.0);
  EXPECT_FALSE(parse_target("0.3,0.25", r));
  EXPECT_FALSE(parse_target("0.3;0.25;1", r));
  EXPECT_FALSE(parse_target("0.3,0.25,1x", r));
  EXPECT_FALSE(parse_target("nan,0,0", r));
}

}  // namespace
}  // namespace holostep::synth
