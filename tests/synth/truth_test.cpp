// Truth consistency: what each scenario promises, checked against the markers themselves.
#include "analysis/synth/take_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/synth/body_model.h"
#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

// The scenarios' specification (scenarios.cpp descriptions): start foot and step count vary.
struct Expected {
  const char* name;
  Foot starting_foot;
  int steps;
  int micro;
};
constexpr Expected kExpected[] = {
    {"turn135-left50", Foot::kLeft, 4, 0},   {"side-step-right", Foot::kRight, 2, 0},
    {"back-step", Foot::kLeft, 3, 0},        {"pivot-turn-180", Foot::kRight, 4, 0},
    {"forward-3-steps", Foot::kRight, 3, 0}, {"micro-adjust-end", Foot::kLeft, 2, 1},
};

// Pelvis pose measured from the markers of one frame (seed layout: M012 left, M013 right).
PlanarPose pelvis_from_markers(const io::Capture& c, std::size_t f) {
  const auto& l = c.markers[12];
  const auto& r = c.markers[13];
  const double rx = r.x(f) - l.x(f), ry = r.y(f) - l.y(f);
  // The body's right is 90 deg clockwise of its heading.
  return {(l.x(f) + r.x(f)) / 2.0, (l.y(f) + r.y(f)) / 2.0, std::atan2(-rx, ry) + kPi / 2};
}

TEST(Scenarios, ListIsCompleteAndUnknownNamesAreErrors) {
  ASSERT_EQ(scenario_list().size(), std::size(kExpected));
  for (const Expected& e : kExpected) EXPECT_TRUE(make_scenario(e.name).ok()) << e.name;
  EXPECT_TRUE(make_scenario(kDefaultScenario).ok());
  const auto bad = make_scenario("moonwalk");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("moonwalk"), std::string::npos);
  EXPECT_NE(bad.error().reason.find("pivot-turn-180"), std::string::npos);
}

TEST(Truth, CountsAndStartingFootFollowTheScenarioSpecification) {
  for (const Expected& e : kExpected) {
    const SyntheticTake take = test::take_or_die(e.name);
    const TakeTruth& t = take.truth;
    EXPECT_EQ(t.starting_foot, e.starting_foot) << e.name;
    EXPECT_EQ(t.step_count, e.steps) << e.name;
    EXPECT_EQ(t.micro_adjustments, e.micro) << e.name;
    EXPECT_EQ(t.stance_count, e.steps + 2) << e.name;
    // Every swing adds one stance; merged stances are exactly the micro-adjustments.
    EXPECT_EQ(t.stances.size(), t.swings.size() + 2) << e.name;
    EXPECT_EQ(merged_stances(t).size(), static_cast<std::size_t>(t.stance_count)) << e.name;
    int merged = 0;
    for (const TruthStance& s : t.stances) merged += s.merged;
    EXPECT_EQ(merged, e.micro) << e.name;
    // The starting foot's initial stance ends first.
    const TruthStance* first[2] = {nullptr, nullptr};
    for (const TruthStance& s : t.stances) {
      auto& slot = first[s.foot == Foot::kLeft ? 0 : 1];
      if (slot == nullptr) slot = &s;
    }
    const Foot first_to_leave = first[0]->end_s < first[1]->end_s ? Foot::kLeft : Foot::kRight;
    EXPECT_EQ(first_to_leave, e.starting_foot) << e.name;
    // Rest of at least 0.6 s at both ends.
    EXPECT_GE(t.swings.front().start_s, 0.6) << e.name;
    EXPECT_GE(t.duration_s - t.swings.back().end_s, 0.6) << e.name;
  }
}

TEST(Truth, StancesTileEachFootsTimeline) {
  for (const Expected& e : kExpected) {
    const TakeTruth t = test::take_or_die(e.name).truth;
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      double end = 0.0;
      bool first = true;
      for (const TruthStance& s : t.stances) {
        if (s.foot != foot) continue;
        if (first) {
          EXPECT_EQ(s.start_s, 0.0);
        } else {
          EXPECT_GT(s.start_s, end) << "a swing separates two stances";
        }
        EXPECT_LT(s.start_s, s.end_s);
        // First and last frames inside the stance, by the sampler's own f / rate.
        EXPECT_GE(s.start_frame / t.rate_hz, s.start_s);
        if (s.start_frame > 0) {
          EXPECT_LT((s.start_frame - 1) / t.rate_hz, s.start_s);
        }
        EXPECT_LE(s.end_frame / t.rate_hz, s.end_s);
        if (s.end_frame + 1 < t.frames) {
          EXPECT_GT((s.end_frame + 1) / t.rate_hz, s.end_s);
        }
        end = s.end_s;
        first = false;
      }
      EXPECT_EQ(end, t.duration_s);
    }
  }
}

TEST(Truth, GammaAndDisplacementMatchThePelvisMarkers) {
  for (const Expected& e : kExpected) {
    const SyntheticTake take = test::take_or_die(e.name);
    const TakeTruth& t = take.truth;
    const PlanarPose a = pelvis_from_markers(take.capture, 0);
    const PlanarPose b = pelvis_from_markers(take.capture, take.capture.frames - 1);
    const double measured_gamma = rad_to_deg(wrap_angle(b.heading_rad - a.heading_rad));
    EXPECT_NEAR(rad_to_deg(wrap_angle(deg_to_rad(measured_gamma - t.gamma_deg))), 0.0, 1e-3)
        << e.name;
    EXPECT_GT(t.gamma_deg, -180.0);
    EXPECT_LE(t.gamma_deg, 180.0);
    const Vec2 d = rotate({b.x_m - a.x_m, b.y_m - a.y_m}, -a.heading_rad);
    EXPECT_NEAR(d.x, t.displacement_m.x, 1e-5) << e.name;
    EXPECT_NEAR(d.y, t.displacement_m.y, 1e-5) << e.name;
    // The pelvis ends on the support frame of the final feet (micro-adjustments included).
    PlanarPose feet[2];
    for (const TruthStance& s : t.stances) feet[s.foot == Foot::kLeft ? 0 : 1] = s.pose;
    const PlanarPose support = support_frame(feet[0], feet[1]);
    EXPECT_NEAR(support.x_m, t.pelvis_final.x_m, 1e-9) << e.name;
    EXPECT_NEAR(support.y_m, t.pelvis_final.y_m, 1e-9) << e.name;
  }
}

TEST(Truth, NamedScenariosEndWhereTheirNamesSay) {
  const TakeTruth turn = test::take_or_die("turn135-left50").truth;
  EXPECT_NEAR(turn.displacement_m.x, -0.5, 1e-6);  // 0.5 m to the left
  EXPECT_NEAR(turn.displacement_m.y, 0.0, 1e-6);
  EXPECT_NEAR(turn.gamma_deg, 135.0, 1e-9);
  const TakeTruth half = test::take_or_die("pivot-turn-180").truth;
  EXPECT_EQ(half.gamma_deg, 180.0);  // (-180, 180] names a half turn +180
  EXPECT_NEAR(half.turn_deg, -180.0, 1e-9);
  const TakeTruth side = test::take_or_die("side-step-right").truth;
  EXPECT_NEAR(side.displacement_m.x, 0.3, 1e-9);
  EXPECT_NEAR(side.displacement_m.y, 0.0, 1e-9);
  EXPECT_NEAR(side.gamma_deg, 0.0, 1e-9);
  const TakeTruth back = test::take_or_die("back-step").truth;
  EXPECT_NEAR(back.displacement_m.y, -0.55, 1e-9);
  const TakeTruth fwd = test::take_or_die("forward-3-steps").truth;
  EXPECT_NEAR(fwd.displacement_m.y, 0.65, 1e-9);
  // The shuffle is a micro-adjustment by the brief's definition and its stance is merged.
  const TakeTruth micro = test::take_or_die("micro-adjust-end").truth;
  ASSERT_FALSE(micro.swings.empty());
  EXPECT_TRUE(micro.swings.back().micro);
  EXPECT_LT(micro.swings.back().distance_m, 0.03);
  EXPECT_LT(std::abs(micro.swings.back().turn_deg), 5.0);
  EXPECT_TRUE(micro.stances.back().merged);
}

TEST(Script, AmbiguousTooFastOrCollidingStepsAreErrorsNamingTheStep) {
  StepScript s;
  s.name = "bad";
  // 8 cm and 3 deg: neither a micro-adjustment nor a clear step for the analysis.
  s.steps = {step_to(Foot::kLeft, 0.8, 0.5, -0.1, 0.08, 3.0)};
  auto r = StepMotion::resolve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "step 1");
  EXPECT_NE(r.error().reason.find("ambiguous"), std::string::npos);
  EXPECT_NE(r.error().message().find("bad"), std::string::npos);

  s.steps = {step_to(Foot::kLeft, 0.3, 0.5, -0.1, 0.3, 0.0)};  // no initial rest
  r = StepMotion::resolve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "step 1");

  s.steps = {step_to(Foot::kLeft, 0.8, 0.5, -0.1, 0.3, 0.0),
             step_to(Foot::kRight, 1.32, 0.5, 0.1, 0.6, 0.0)};  // lifts 20 ms after landing
  r = StepMotion::resolve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "step 2");

  s.steps = {step_to(Foot::kLeft, 0.8, 0.5, 0.1, 0.08, 20.0)};  // onto the right foot
  r = StepMotion::resolve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("other foot"), std::string::npos);

  s.steps = {step_to(Foot::kLeft, 0.8, 0.5, -0.1, 0.3, 0.0),
             step_to(Foot::kLeft, 1.45, 0.5, -0.1, 0.6, 0.0)};  // the left foot stands 0.15 s
  r = StepMotion::resolve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "step 2");
  EXPECT_NE(r.error().reason.find("stands only"), std::string::npos);
}

TEST(Truth, FinalRestMeanIsThePelvisMarkersMeanOverTheLastCommonRest) {
  for (const Expected& e : kExpected) {
    const SyntheticTake take = test::take_or_die(e.name);
    const TakeTruth& t = take.truth;
    double x = 0.0, y = 0.0, h = 0.0;
    std::size_t n = 0;
    const double h0 = pelvis_from_markers(take.capture, 0).heading_rad;
    for (std::size_t f = 0; f < take.capture.frames; ++f) {
      if (f / t.rate_hz < t.final_rest_start_s) continue;
      const PlanarPose p = pelvis_from_markers(take.capture, f);
      x += p.x_m;
      y += p.y_m;
      h += h0 + wrap_angle(p.heading_rad - h0 - deg_to_rad(t.turn_deg)) + deg_to_rad(t.turn_deg);
      ++n;
    }
    ASSERT_GT(n, 0.6 * t.rate_hz) << e.name;
    EXPECT_NEAR(x / n, t.pelvis_final_rest_mean.x_m, 1e-5) << e.name;
    EXPECT_NEAR(y / n, t.pelvis_final_rest_mean.y_m, 1e-5) << e.name;
    // Marker headings live on atan2's branch; compare modulo a full turn.
    EXPECT_NEAR(wrap_angle(h / n - t.pelvis_final_rest_mean.heading_rad), 0.0, 1e-4) << e.name;
    // The window starts at the last landing that is not a micro-adjustment.
    double last_landing = 0.0;
    for (const TruthSwing& w : t.swings) {
      if (!w.micro) last_landing = std::max(last_landing, w.end_s);
    }
    EXPECT_EQ(t.final_rest_start_s, last_landing) << e.name;
    // Lagging pelvis: the mean re-orientation falls short of gamma, never overshoots it.
    EXPECT_LE(std::abs(t.gamma_final_rest_mean_deg), std::abs(t.gamma_deg) + 1e-9) << e.name;
  }
}

TEST(Truth, StandingStillHasTwoStancesNoStepsAndNoStartingFoot) {
  StepScript s;
  s.name = "stand";
  const SyntheticTake take = test::take_or_die(s);
  EXPECT_EQ(take.truth.stances.size(), 2u);
  EXPECT_EQ(take.truth.step_count, 0);
  EXPECT_FALSE(take.truth.starting_foot.has_value());
  EXPECT_GE(take.truth.duration_s, 1.2);
  EXPECT_EQ(take.truth.gamma_deg, 0.0);
}

}  // namespace
}  // namespace holostep::synth
