// Stance feet are exactly still, swing feet move, pivots keep their pivot point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/synth/body_model.h"
#include "analysis/synth/min_jerk.h"
#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

using test::take_or_die;

TEST(MinJerk, HitsBothEndsExactlyAndIsSymmetric) {
  EXPECT_EQ(min_jerk(0.0), 0.0);
  EXPECT_EQ(min_jerk(1.0), 1.0);
  EXPECT_EQ(min_jerk(-0.5), 0.0);
  EXPECT_EQ(min_jerk(1.5), 1.0);
  EXPECT_DOUBLE_EQ(min_jerk(0.5), 0.5);
  for (double u = 0.05; u < 1.0; u += 0.05) {
    EXPECT_NEAR(min_jerk(u) + min_jerk(1.0 - u), 1.0, 1e-12) << u;
    EXPECT_GT(min_jerk(u + 0.01), min_jerk(u));  // monotonic
  }
  // Zero velocity at the ends: the slope over a tiny interval vanishes like u^2.
  EXPECT_LT(min_jerk(1e-4) / 1e-4, 1e-6);
}

class EveryScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScenario, StanceFeetAreExactlyStill) {
  const SyntheticTake take = take_or_die(GetParam());
  const auto& c = take.capture;
  for (const TruthStance& s : take.truth.stances) {
    ASSERT_LE(s.start_frame, s.end_frame);
    for (std::size_t m : foot_marker_indices(MarkerLayout::kPhasespace19, s.foot)) {
      const io::Trajectory& tr = c.markers[m];
      double worst = 0.0;
      for (std::size_t f = s.start_frame; f <= s.end_frame; ++f) {
        worst = std::max(worst, test::distance3(tr, f, s.start_frame));
      }
      EXPECT_LT(worst, 1e-9) << tr.label << " stance " << s.start_s << ".." << s.end_s;
    }
  }
}

TEST_P(EveryScenario, SwingFeetMoveAndLiftOff) {
  const SyntheticTake take = take_or_die(GetParam());
  const auto& c = take.capture;
  const double rate = c.rate_hz;
  for (const TruthSwing& w : take.truth.swings) {
    const std::size_t lift = test::frame_at(w.start_s, rate);
    const std::size_t land = test::frame_at(w.end_s, rate);
    const std::size_t mid = (lift + land) / 2;
    for (std::size_t m : foot_marker_indices(MarkerLayout::kPhasespace19, w.foot)) {
      const io::Trajectory& tr = c.markers[m];
      // Just inside the swing the marker has already left its stance position.
      EXPECT_GT(test::distance3(tr, lift + 1, lift), 0.0) << tr.label << " at " << w.start_s;
      EXPECT_GT(test::distance3(tr, land - 1, land), 0.0) << tr.label << " at " << w.end_s;
      // Half-way it is well away from both stance positions (unless it is a tiny shuffle) and
      // above its standing height.
      const double away = std::min(test::distance3(tr, mid, lift), test::distance3(tr, mid, land));
      EXPECT_GT(away, w.micro ? 0.004 : 0.02) << tr.label << " mid-swing " << w.start_s;
      EXPECT_GT(tr.z(mid), tr.z(lift)) << tr.label;
    }
  }
}

TEST_P(EveryScenario, FeetNeverCollide) {
  const StepMotion motion = test::motion_or_die(GetParam());
  double closest = 1e9;
  double when = 0.0;
  for (double t = 0.0; t <= motion.duration_s(); t += 1.0 / 480.0) {
    const PlanarPose l = motion.foot(Foot::kLeft, t).ground;
    const PlanarPose r = motion.foot(Foot::kRight, t).ground;
    const double d = std::hypot(l.x_m - r.x_m, l.y_m - r.y_m);
    if (d < closest) {
      closest = d;
      when = t;
    }
  }
  EXPECT_GT(closest, 0.12) << "at " << when << " s";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EveryScenario,
                         ::testing::Values("turn135-left50", "side-step-right", "back-step",
                                           "pivot-turn-180", "forward-3-steps", "micro-adjust-end"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Pivot, HeelStaysPutWhileTheFootTurns) {
  StepScript s;
  s.name = "heel-pivot";
  s.steps = {pivot_on(Foot::kRight, PivotPoint::kHeel, 0.8, 0.5, -60.0)};
  const StepMotion m = StepMotion::resolve(s).value();
  const PlanarPose rest = m.foot(Foot::kRight, 0.0).ground;
  // The heel contact is 0.10 m behind the foot centre.
  auto heel = [](const PlanarPose& p) {
    const Vec2 d = rotate({0.0, -0.10}, p.heading_rad);
    return Vec2{p.x_m + d.x, p.y_m + d.y};
  };
  const Vec2 h0 = heel(rest);
  for (double t = 0.8; t <= 1.3; t += 0.01) {
    const Vec2 h = heel(m.foot(Foot::kRight, t).ground);
    EXPECT_NEAR(h.x, h0.x, 1e-12) << t;
    EXPECT_NEAR(h.y, h0.y, 1e-12) << t;
  }
  const PlanarPose end = m.foot(Foot::kRight, 1.3).ground;
  EXPECT_NEAR(rad_to_deg(end.heading_rad), -60.0, 1e-9);
  // The centre swung round the heel: 2 * 0.10 * sin(30 deg) = 0.10 m.
  EXPECT_NEAR(std::hypot(end.x_m - rest.x_m, end.y_m - rest.y_m), 0.10, 1e-12);
}

}  // namespace
}  // namespace holostep::synth
