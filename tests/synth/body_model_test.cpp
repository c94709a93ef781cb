// The marker body: rigid feet, and marker geometry that measures the truth poses.
#include "analysis/synth/body_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

// Yaw of a ground vector in this project's convention (counter-clockwise from +y).
double yaw_of(double dx, double dy) { return std::atan2(-dx, dy); }

double angle_diff_deg(double a_rad, double b_rad) { return rad_to_deg(wrap_angle(a_rad - b_rad)); }

class EveryLayout : public ::testing::TestWithParam<MarkerLayout> {};

TEST_P(EveryLayout, FootMarkersKeepRigidDistancesThroughSwings) {
  TakeOptions o;
  o.layout = GetParam();
  // The pivot scenario has both pitched steps and flat pivots.
  const SyntheticTake take = test::take_or_die("pivot-turn-180", o);
  const auto& c = take.capture;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const auto idx = foot_marker_indices(o.layout, foot);
    for (std::size_t a = 0; a < idx.size(); ++a) {
      for (std::size_t b = a + 1; b < idx.size(); ++b) {
        const auto& ma = c.markers[idx[a]];
        const auto& mb = c.markers[idx[b]];
        const double d0 = test::marker_distance(ma, mb, 0);
        EXPECT_GT(d0, 0.03);
        double worst = 0.0;
        for (std::size_t f = 0; f < c.frames; ++f) {
          worst = std::max(worst, std::abs(test::marker_distance(ma, mb, f) - d0));
        }
        // Float storage of metre coordinates: a few 1e-7 m.
        EXPECT_LT(worst, 2e-6) << ma.label << "-" << mb.label;
      }
    }
  }
}

TEST_P(EveryLayout, FootMarkersMeasureTheTruthPoseInStance) {
  TakeOptions o;
  o.layout = GetParam();
  const SyntheticTake take = test::take_or_die("turn135-left50", o);
  const auto& c = take.capture;
  const std::size_t back_slot = 0;  // seed: last marker (M003/M009); Plug-in Gait: xHEE first
  for (const TruthStance& s : take.truth.stances) {
    const auto idx = foot_marker_indices(o.layout, s.foot);
    const std::size_t f = (s.start_frame + s.end_frame) / 2;
    double cx = 0.0, cy = 0.0;
    for (std::size_t m : idx) {
      cx += c.markers[m].x(f) / idx.size();
      cy += c.markers[m].y(f) / idx.size();
    }
    EXPECT_NEAR(cx, s.pose.x_m, 1e-6);
    EXPECT_NEAR(cy, s.pose.y_m, 1e-6);
    const std::size_t back = o.layout == MarkerLayout::kPhasespace19 ? idx.back() : idx[back_slot];
    double fx = 0.0, fy = 0.0;
    for (std::size_t m : idx) {
      if (m == back) continue;
      fx += c.markers[m].x(f) / (idx.size() - 1);
      fy += c.markers[m].y(f) / (idx.size() - 1);
    }
    const double yaw = yaw_of(fx - c.markers[back].x(f), fy - c.markers[back].y(f));
    EXPECT_NEAR(angle_diff_deg(yaw, s.pose.heading_rad), 0.0, 1e-4) << to_string(s.foot);
  }
}

TEST_P(EveryLayout, PelvisMarkersMeasureTheTruthPelvis) {
  TakeOptions o;
  o.layout = GetParam();
  const SyntheticTake take = test::take_or_die("side-step-right", o);
  const auto& c = take.capture;
  const auto idx = pelvis_marker_indices(o.layout);
  for (std::size_t f : {std::size_t{0}, c.frames - 1}) {
    const PlanarPose truth = f == 0 ? take.truth.pelvis_initial : take.truth.pelvis_final;
    double cx = 0.0, cy = 0.0;
    for (std::size_t m : idx) {
      cx += c.markers[m].x(f) / idx.size();
      cy += c.markers[m].y(f) / idx.size();
    }
    EXPECT_NEAR(cx, truth.x_m, 1e-6);
    EXPECT_NEAR(cy, truth.y_m, 1e-6);
    // Left -> right pelvis marker: the body's right, 90 deg clockwise of its heading.
    const auto& l = c.markers[idx[0]];
    const auto& r = c.markers[idx[1]];
    const double right_yaw = yaw_of(r.x(f) - l.x(f), r.y(f) - l.y(f));
    EXPECT_NEAR(angle_diff_deg(right_yaw + kPi / 2, truth.heading_rad), 0.0, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Layouts, EveryLayout,
                         ::testing::Values(MarkerLayout::kPhasespace19, MarkerLayout::kPlugInGait),
                         [](const auto& info) {
                           return info.param == MarkerLayout::kPhasespace19 ? "Phasespace19"
                                                                            : "PlugInGait";
                         });

TEST(SeedLayout, NineteenLabelsAndHeadTopForAnEightyBody) {
  const auto labels = marker_labels(MarkerLayout::kPhasespace19);
  ASSERT_EQ(labels.size(), 19u);
  EXPECT_EQ(labels.front(), "M000");
  EXPECT_EQ(labels.back(), "M018");
  const SyntheticTake take = test::take_or_die("back-step");
  const auto& c = take.capture;
  double top = 0.0;
  for (int m = 16; m <= 18; ++m) top = std::max(top, static_cast<double>(c.markers[m].z(0)));
  EXPECT_NEAR(top, 1.75, 1e-6);
  EXPECT_NEAR(take.truth.head_top_m, 1.75, 1e-12);
  // Right-leg markers lie to the right of the left-leg ones relative to the facing.
  const PlanarPose p = take.truth.pelvis_initial;
  const Vec2 right = rotate({1.0, 0.0}, p.heading_rad);
  for (int pair : {0, 3, 4, 5}) {
    const auto& l = c.markers[pair];
    const auto& r = c.markers[6 + pair];
    EXPECT_GT((r.x(0) - l.x(0)) * right.x + (r.y(0) - l.y(0)) * right.y, 0.1) << pair;
  }
  // Heights roughly as in the seed captures: ankle-back 4 cm, shank ~0.3 m, thigh ~0.57 m,
  // pelvis ~1.1 m, trunk ~1.46 m.
  EXPECT_NEAR(c.markers[3].z(0), 0.04, 0.005);
  EXPECT_NEAR(c.markers[4].z(0), 0.29, 0.05);
  EXPECT_NEAR(c.markers[5].z(0), 0.57, 0.05);
  EXPECT_NEAR(c.markers[12].z(0), 1.10, 0.03);
  EXPECT_NEAR(c.markers[14].z(0), 1.46, 0.03);
}

TEST(PlugInGait, LabelsAreTheViconNames) {
  const auto labels = marker_labels(MarkerLayout::kPlugInGait);
  const std::vector<std::string> expected = {"LHEE", "LTOE", "LANK", "RHEE", "RTOE",
                                             "RANK", "LASI", "RASI", "LPSI", "RPSI"};
  EXPECT_EQ(labels, expected);
  EXPECT_EQ(parse_layout("plug-in-gait"), MarkerLayout::kPlugInGait);
  EXPECT_EQ(parse_layout("phasespace19"), MarkerLayout::kPhasespace19);
  EXPECT_FALSE(parse_layout("vicon").has_value());
}

}  // namespace
}  // namespace holostep::synth
