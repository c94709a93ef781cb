// Skeleton registration, body height from leg bones and the pinned part of a stance, on
// hand-built joints whose poses are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/stance/pinned_interval.h"
#include "analysis/stance/skeleton_body_height.h"
#include "analysis/stance/skeleton_registration.h"

namespace holostep::stance {
namespace {

constexpr double kPi = std::numbers::pi;

// A joint track (Z up: ground axes a = x, b = y) from a per-frame position function.
template <typename F>
MarkerTrack track(const std::string& label, std::size_t frames, F position) {
  MarkerTrack m;
  m.label = label;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::array<double, 3> p = position(f);
    m.xyz.insert(m.xyz.end(), p.begin(), p.end());
  }
  return m;
}

// A foot at (cx, cy) turning by yaw(f): ankle 10 cm behind the centre and 8 cm up, toe 10 cm in
// front and 2 cm up, and a toe end site that coincides with the toe (as in the Bandai rig).
Segment turning_foot(const std::string& side, std::size_t frames, double cx, double cy,
                     double (*yaw)(std::size_t)) {
  auto at = [=](double along, double up) {
    return [=](std::size_t f) {
      return std::array<double, 3>{cx + along * std::cos(yaw(f)), cy + along * std::sin(yaw(f)),
                                   up};
    };
  };
  Segment s;
  s.markers.push_back(track(side + "Ankle", frames, at(-0.10, 0.08)));
  s.markers.push_back(track(side + "Toe", frames, at(0.10, 0.02)));
  s.markers.push_back(track(side + "Toe_End", frames, at(0.10, 0.02)));
  s.back = 0;
  return s;
}

io::Skeleton end_sites_only() {
  io::Skeleton sk;
  sk.end_sites = {"LeftToe_End", "RightToe_End", "Head_End"};
  return sk;
}

double spin(std::size_t f) { return 0.05 * static_cast<double>(f); }  // 0.05 rad per frame
double still(std::size_t) { return 0.3; }

BodyMarkers body_with(Segment left, Segment right, std::size_t frames) {
  BodyMarkers b;
  b.left = std::move(left);
  b.right = std::move(right);
  b.frames = frames;
  b.rate_hz = 30.0;
  b.from_skeleton = true;
  return b;
}

TEST(SkeletonRegistration, FootHeadingIsTheAnkleToToeDirectionUnwrapped) {
  const std::size_t n = 200;  // 10 rad: more than a full turn
  BodyMarkers body = body_with(turning_foot("Left", n, 1.0, 2.0, spin),
                               turning_foot("Right", n, 1.5, 2.0, still), n);
  RegisteredBody reg;
  std::string error;
  ASSERT_TRUE(register_skeleton(body, end_sites_only(), {0, 0, false, false}, reg, error)) << error;
  for (std::size_t f = 0; f < n; ++f) {
    EXPECT_NEAR(reg.left.heading[f], spin(f), 1e-9) << f;  // unwrapped past pi
    // Centre = mean of ankle and toe (the end site would pull it forward by 3.3 cm).
    EXPECT_NEAR(reg.left.a[f], 1.0, 1e-12);
    EXPECT_NEAR(reg.left.b[f], 2.0, 1e-12);
    EXPECT_NEAR(reg.right.heading[f], 0.3, 1e-12);
  }
  EXPECT_NEAR(reg.front_yaw, 0.15, 1e-12);  // feet's mean heading at calibration (frame 0)
}

TEST(SkeletonRegistration, PelvisTurnsWithCollinearHipJoints) {
  const std::size_t n = 50;
  BodyMarkers body = body_with(turning_foot("Left", n, 0.0, 0.1, still),
                               turning_foot("Right", n, 0.0, -0.1, still), n);
  // Root between the hip joints, all three on one line: a 3D fit would be ill-posed about it.
  for (double lateral : {0.0, 0.1, -0.1}) {
    body.pelvis.markers.push_back(track("hip", n, [=](std::size_t f) {
      const double yaw = 0.02 * static_cast<double>(f);
      return std::array<double, 3>{0.5 - lateral * std::sin(yaw), lateral * std::cos(yaw), 0.9};
    }));
  }
  RegisteredBody reg;
  std::string error;
  ASSERT_TRUE(register_skeleton(body, end_sites_only(), {0, 4, false, false}, reg, error)) << error;
  // Heading = front yaw (0.3) + rotation since the calibration window's mean layout (yaw 0.04).
  for (std::size_t f = 0; f < n; ++f) {
    EXPECT_NEAR(reg.pelvis.heading[f], 0.3 + 0.02 * static_cast<double>(f) - 0.04, 1e-9) << f;
    EXPECT_NEAR(reg.pelvis.a[f], 0.5, 1e-12);
    EXPECT_NEAR(reg.pelvis.b[f], 0.0, 1e-12);
  }
  EXPECT_NEAR(reg.origin_a, 0.5, 1e-12);
}

double facing_back_left(std::size_t) { return kPi - 0.01; }    // atan2 gives +3.13
double facing_back_right(std::size_t) { return -kPi + 0.01; }  // and -3.13

// Frames without usable pelvis joints take the feet's midpoint and circular mean heading: for feet
// facing lab 180 deg that is 180 deg, where the plain mean of +3.13 and -3.13 would be 0.
TEST(SkeletonRegistration, FeetStandInForAMissingPelvisFrameByFrame) {
  const std::size_t n = 40;
  BodyMarkers body = body_with(turning_foot("Left", n, 0.0, 0.1, facing_back_left),
                               turning_foot("Right", n, 0.0, -0.1, facing_back_right), n);
  for (double lateral : {0.1, -0.1}) {
    body.pelvis.markers.push_back(track("hip", n, [=](std::size_t f) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (f >= 10 && f < 20) return std::array<double, 3>{nan, nan, nan};
      return std::array<double, 3>{0.0, -lateral, 0.9};  // facing -x: left hip at -y
    }));
  }
  RegisteredBody reg;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(
      register_skeleton(body, end_sites_only(), {0, 4, false, false}, reg, error, &warnings))
      << error;
  for (std::size_t f = 0; f < n; ++f) {
    EXPECT_NEAR(std::cos(reg.pelvis.heading[f]), -1.0, 1e-6) << f;  // facing back throughout
    EXPECT_NEAR(reg.pelvis.a[f], 0.0, 1e-9) << f;
  }
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("10 frames"), std::string::npos) << warnings[0];
  // No pelvis joints at all: every frame from the feet.
  body.pelvis.markers.clear();
  warnings.clear();
  ASSERT_TRUE(
      register_skeleton(body, end_sites_only(), {0, 4, false, false}, reg, error, &warnings));
  EXPECT_NEAR(std::cos(reg.pelvis.heading[25]), -1.0, 1e-6);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("40 frames"), std::string::npos) << warnings[0];
}

TEST(SkeletonRegistration, FootWithoutAJointInFrontIsAnError) {
  const std::size_t n = 10;
  Segment left = turning_foot("Left", n, 0.0, 0.0, still);
  left.markers.resize(1);  // ankle only
  BodyMarkers body = body_with(left, turning_foot("Right", n, 0.0, 0.0, still), n);
  RegisteredBody reg;
  std::string error;
  EXPECT_FALSE(register_skeleton(body, end_sites_only(), {0, 0, false, false}, reg, error));
  EXPECT_NE(error.find("left foot"), std::string::npos) << error;
}

TEST(SkeletonRegistration, EndSiteStandsInWhenTheRigHasNoToeJoint) {
  const std::size_t n = 10;
  Segment left = turning_foot("Left", n, 0.0, 0.0, still);
  left.markers.erase(left.markers.begin() + 1);  // ankle + end site
  BodyMarkers body = body_with(left, turning_foot("Right", n, 0.0, 0.0, still), n);
  RegisteredBody reg;
  std::string error;
  ASSERT_TRUE(register_skeleton(body, end_sites_only(), {0, 0, false, false}, reg, error)) << error;
  EXPECT_NEAR(reg.left.heading[5], 0.3, 1e-12);
}

TEST(SkeletonBodyHeight, LegBonesOverWintersFraction) {
  io::Skeleton sk;
  sk.joint_names = {"Hips",     "LeftHip",   "LeftKnee",  "LeftAnkle",
                    "RightHip", "RightKnee", "RightAnkle"};
  sk.parents = {-1, 0, 1, 2, 0, 4, 5};
  // Left: thigh 0.40 m, shank 0.39 m; right: thigh 0.41 m, shank |(0, -0.24, -0.32)| = 0.40 m.
  sk.offsets = {0, 0,     0, 0.1f, 0, 0,      0, -0.40f, 0,      0,     -0.39f,
                0, -0.1f, 0, 0,    0, -0.41f, 0, 0,      -0.24f, -0.32f};
  BodyMarkers body;
  body.left.markers.push_back(MarkerTrack{"LeftAnkle", {}});
  body.left.back = 0;
  body.right.markers.push_back(MarkerTrack{"RightAnkle", {}});
  body.right.back = 0;
  const BodyHeight h = skeleton_body_height(body, sk, BodyHeightSettings{});
  EXPECT_NEAR(h.metres, (0.79 + 0.81) / 2 / 0.491, 1e-6);
  EXPECT_NE(h.source.find("leg length"), std::string::npos) << h.source;

  BodyHeightSettings user;
  user.body_height_m = 1.7;
  EXPECT_EQ(skeleton_body_height(body, sk, user).metres, 1.7);

  body.left.markers[0].label = "NoSuchJoint";
  body.right.markers[0].label = "NoSuchJoint";
  const BodyHeight none = skeleton_body_height(body, sk, BodyHeightSettings{});
  EXPECT_EQ(none.metres, 0.0);
  EXPECT_NE(none.source.find("--body-height"), std::string::npos) << none.source;
}

// A foot track: at rest over frames [first, last], moving at 1 m/s before and after.
struct Track {
  std::vector<double> x, y, h;
  FootTrack foot() const { return {x, y, h}; }
};

Track still_between(std::size_t first, std::size_t last, std::size_t n, double rate) {
  Track t;
  double x = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    if (f > 0 && (f <= first || f > last)) x += 1.0 / rate;
    t.x.push_back(x);
    t.y.push_back(0.0);
    t.h.push_back(0.0);
  }
  return t;
}

TEST(PinnedInterval, IsTheStillPartOfTheStance) {
  const Track t = still_between(40, 79, 120, 120.0);
  const StanceInterval stance{30, 90};  // the seed's stance reaches into the motion
  const auto pin = pinned_intervals(t.foot(), {&stance, 1}, 120.0, 1.8, StanceSettings{});
  ASSERT_EQ(pin.size(), 1u);
  ASSERT_TRUE(pin[0].found);
  // Central differences: frame 40 still sees the step into it, frame 79 the step out of it.
  EXPECT_EQ(pin[0].start_frame, 41u);
  EXPECT_EQ(pin[0].end_frame, 78u);
}

TEST(PinnedInterval, LongestStillRunInsideTheStanceOnly) {
  Track t = still_between(20, 29, 120, 120.0);
  // A second, longer still run 60-99: pinned is that one, clipped to the stance.
  const Track late = still_between(60, 99, 120, 120.0);
  for (std::size_t f = 60; f < 120; ++f) t.x[f] = late.x[f] + 10.0;
  const StanceInterval stances[] = {{10, 95}, {100, 119}};
  const auto pin = pinned_intervals(t.foot(), stances, 120.0, 1.8, StanceSettings{});
  ASSERT_EQ(pin.size(), 2u);
  ASSERT_TRUE(pin[0].found);
  EXPECT_EQ(pin[0].start_frame, 61u);
  EXPECT_EQ(pin[0].end_frame, 95u);
  EXPECT_FALSE(pin[1].found);  // the foot moves throughout the second stance
}

TEST(PinnedInterval, TurningInPlaceIsNotPinned) {
  Track t = still_between(0, 119, 120, 120.0);
  // 90 deg/s about the centre: 0.11 * 1.57 rad/s = 0.17 body heights/s, above 0.096.
  for (std::size_t f = 0; f < 120; ++f) t.h[f] = 0.5 * kPi * static_cast<double>(f) / 120.0;
  const StanceInterval stance{0, 119};
  EXPECT_FALSE(pinned_intervals(t.foot(), {&stance, 1}, 120.0, 1.8, StanceSettings{})[0].found);
}

}  // namespace
}  // namespace holostep::stance
