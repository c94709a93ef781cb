// Contact phases (contacts.h): the heel-marker rule, the virtual heel's rigid placement, the
// per-point strike / off rules on hand-made tracks, and the contacts of whole generated takes
// against the generator's lift-off and landing times.
#include "analysis/stance/contacts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/stance/analyze_take.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"

namespace holostep::stance {
namespace {

constexpr double kPi = 3.14159265358979323846;

MarkerTrack track(const std::string& label, std::size_t frames) {
  MarkerTrack t;
  t.label = label;
  t.xyz.assign(3 * frames, 0.0);
  return t;
}

void set(MarkerTrack& t, std::size_t f, double x, double y, double z) {
  t.xyz[3 * f] = x;
  t.xyz[3 * f + 1] = y;
  t.xyz[3 * f + 2] = z;
}

TEST(HeelMarker, BuiltInHeelLabelsAreHeelsAnklesAndJointsAreNot) {
  for (const char* heel : {"LHEE", "Matt:RHEE", "L.Heel", "RCAL", "lhee"}) {
    EXPECT_TRUE(is_heel_marker(heel)) << heel;
  }
  for (const char* other :
       {"LANK", "Matt:LTOE", "RLMAL", "M003", "LeftFoot", "LeftAnkle", "HEEX"}) {
    EXPECT_FALSE(is_heel_marker(other)) << other;
  }
}

// A two-marker foot (ankle 8 cm up, toe 3 cm up and 12 cm ahead along +y), flat and still.
Segment ankle_toe_foot(std::size_t frames) {
  Segment foot;
  foot.markers = {track("LANK", frames), track("LTOE", frames)};
  foot.back = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    set(foot.markers[0], f, 0.0, 0.0, 0.08);
    set(foot.markers[1], f, 0.0, 0.12, 0.03);
  }
  return foot;
}

TEST(VirtualHeel, SitsBehindTheBackMarkerAtTheSoleMarkersHeight) {
  const Segment foot = ankle_toe_foot(10);
  ContactSettings s;
  s.virtual_heel_behind_m = 0.05;
  const VirtualHeel heel = fit_virtual_heel(foot, GroundAxes{}, 0, 9, s);
  ASSERT_TRUE(heel.present());
  EXPECT_EQ(heel.back, 0);
  EXPECT_EQ(heel.front, 1);
  // Heel at (0, -0.05, 0.03): from the ankle (0, -0.05, -0.05). Axes: u = (0, 0.12, -0.05)/0.13,
  // w = (0, 0.05, 0.12)/0.13. Projections by hand: along = (-0.006 + 0.0025)/0.13, up =
  // -0.0085/0.13.
  EXPECT_NEAR(heel.along_m, -0.0035 / 0.13, 1e-12);
  EXPECT_NEAR(heel.up_m, -0.0085 / 0.13, 1e-12);
}

TEST(VirtualHeel, NoneForAFootWithAHeelMarkerOrWithoutItsMarkersInTheWindow) {
  Segment foot = ankle_toe_foot(10);
  foot.markers.push_back(track("LHEE", 10));
  EXPECT_FALSE(fit_virtual_heel(foot, GroundAxes{}, 0, 9, ContactSettings{}).present());
  Segment blind = ankle_toe_foot(10);
  for (double& v : blind.markers[0].xyz) v = std::nan("");
  EXPECT_FALSE(fit_virtual_heel(blind, GroundAxes{}, 0, 9, ContactSettings{}).present());
}

// A toe-and-ankle foot like sub_labels' (ankle marker 1 cm above the toe marker, 5 cm ahead of
// the heel) lands on its heel toe-up by 20 deg and rotates flat about the heel in 0.05 s. The
// heel does not move, so it has landed from the first frame; the ankle marker is low but moves
// (0.3 m/s down) and the toe is high, so without the virtual heel no strike is seen then.
TEST(ContactFlags, VirtualHeelLandsWhileTheFootStillRotatesOntoIt) {
  const std::size_t frames = 100;
  const double rate = 100.0;
  Segment foot;
  foot.markers = {track("LANK", frames), track("LTOE", frames)};
  foot.back = 0;
  const double hy = -0.05;  // the heel, about which the foot rotates
  const double hz = 0.03;
  for (std::size_t f = 0; f < frames; ++f) {
    const double a = f < 5 ? (20.0 * kPi / 180.0) * (1.0 - static_cast<double>(f) / 5.0) : 0.0;
    const auto place = [&](MarkerTrack& m, double y, double z) {
      set(m, f, 0.0, hy + (y - hy) * std::cos(a) - (z - hz) * std::sin(a),
          hz + (y - hy) * std::sin(a) + (z - hz) * std::cos(a));
    };
    place(foot.markers[0], 0.0, 0.04);
    place(foot.markers[1], 0.10, 0.03);
  }
  ContactSettings s;
  s.smoothing_hz = 0.0;  // exact tracks
  s.virtual_heel_behind_m = 0.05;
  const VirtualHeel heel = fit_virtual_heel(foot, GroundAxes{}, 60, 99, s);
  ASSERT_TRUE(heel.present());
  const ContactFlags with = foot_contact_flags(foot, GroundAxes{}, rate, s, heel);
  const ContactFlags without = foot_contact_flags(foot, GroundAxes{}, rate, s);
  EXPECT_TRUE(with.strike[1]);
  EXPECT_FALSE(without.strike[1]);
  EXPECT_TRUE(without.strike[10]);  // flat and still
}

TEST(ContactFlags, ToeRisingAboveTheOffHeightEndsTheOffFlag) {
  const std::size_t frames = 50;
  Segment foot;
  foot.markers = {track("LTOE", frames), track("LANK", frames)};
  foot.back = 1;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / 100.0;
    // Heel rise: the ankle goes up at 0.5 m/s from t = 0.1 s, the toe from t = 0.2 s.
    set(foot.markers[0], f, 0.0, 0.0, 0.03 + (t > 0.2 ? 0.5 * (t - 0.2) : 0.0));
    set(foot.markers[1], f, 0.0, -0.1, 0.08 + (t > 0.1 ? 0.5 * (t - 0.1) : 0.0));
  }
  ContactSettings s;
  s.smoothing_hz = 0.0;
  s.off_height_m = 0.02;
  const ContactFlags flags = foot_contact_flags(foot, GroundAxes{}, 100.0, s);
  EXPECT_TRUE(flags.off[20]);
  EXPECT_TRUE(flags.off[23]);   // 1.5 cm up
  EXPECT_FALSE(flags.off[25]);  // 2.5 cm up
  EXPECT_FALSE(flags.off[40]);
}

// Generated takes: each stance's contact against the generator's landing (strike) and lift-off
// (off). The generator's feet leave and join their stance on min-jerk / sin^2 curves with zero
// velocity and acceleration there, so a rule with height and speed thresholds sees a lift-off late
// and a landing early by the time those curves take to cross them. For the default swing (6 cm
// sin^2 lift bump, 12 deg toe-down then heel-down pitch) the seed layout's toe marker is 2 cm
// (off_height_m) above its stance height after 25.4% of the swing, and every marker is within
// 3 cm (low_height_m) for the last 21-37% of it (solved from body_model.cpp's marker positions).
// So the contact must contain the generator's stance (never end before the lift-off or start
// after the landing, one frame of rounding) and overhang it by at most kSynthOverhang of the
// swing (the 25.4%, plus the 12 Hz smoothing's spread). Pivots keep a point on the floor and are
// skipped, as are micro-adjustments (1 cm lifts stay within the contact bands by design).
constexpr double kSynthOverhang = 0.32;

struct SynthCase {
  std::string scenario;
  double rate_hz;
  synth::MarkerLayout layout;
};

class SyntheticContacts : public testing::TestWithParam<SynthCase> {};

TEST_P(SyntheticContacts, ContactsContainTheGeneratorsStancesAndOverhangThemBoundedly) {
  auto script = synth::make_scenario(GetParam().scenario);
  ASSERT_TRUE(script.ok());
  synth::TakeOptions opt;
  opt.rate_hz = GetParam().rate_hz;
  opt.layout = GetParam().layout;
  auto synthetic = synth::generate_take(script.value(), opt);
  ASSERT_TRUE(synthetic.ok()) << synthetic.error().message();
  AnalyzeTakeJob job;
  job.capture = &synthetic->capture;
  auto take = job.Run();
  ASSERT_TRUE(take.ok()) << take.error().message();
  const double frame_s = 1.0 / GetParam().rate_hz;
  int checked = 0;
  for (const synth::TruthSwing& swing : synthetic->truth.swings) {
    if (swing.kind != synth::StepKind::kStep || swing.micro) continue;
    const Foot foot = swing.foot == synth::Foot::kLeft ? Foot::kLeft : Foot::kRight;
    // The stance this swing leaves and the one it lands in.
    const Stance* before = nullptr;
    const Stance* after = nullptr;
    for (const Stance& s : take->stances) {
      if (s.foot != foot) continue;
      if (s.start_s < swing.start_s) before = &s;
      if (after == nullptr && s.start_s >= swing.start_s) after = &s;
    }
    ASSERT_NE(before, nullptr);
    ASSERT_NE(after, nullptr);
    const double late_off = before->contact_end_s - swing.start_s;
    const double early_strike = swing.end_s - after->contact_start_s;
    const double bound = kSynthOverhang * (swing.end_s - swing.start_s);
    std::printf(
        "  %s %s %.0f Hz %-5s swing %.3f-%.3f s: off %+.1f ms, strike %+.1f ms (%.2f, %.2f of "
        "the swing)\n",
        GetParam().scenario.c_str(), synth::to_string(GetParam().layout), GetParam().rate_hz,
        to_string(foot), swing.start_s, swing.end_s, 1e3 * late_off, -1e3 * early_strike,
        late_off / (swing.end_s - swing.start_s), early_strike / (swing.end_s - swing.start_s));
    EXPECT_GE(late_off, -frame_s) << to_string(foot) << " lift-off " << swing.start_s;
    EXPECT_LE(late_off, bound) << to_string(foot) << " lift-off " << swing.start_s;
    EXPECT_GE(early_strike, -frame_s) << to_string(foot) << " landing " << swing.end_s;
    EXPECT_LE(early_strike, bound) << to_string(foot) << " landing " << swing.end_s;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

std::vector<SynthCase> synth_cases() {
  std::vector<SynthCase> out;
  for (const auto& info : synth::scenario_list()) {
    for (double rate : {480.0, 120.0, 60.0}) {
      out.push_back({info.name, rate, synth::MarkerLayout::kPhasespace19});
    }
    out.push_back({info.name, 120.0, synth::MarkerLayout::kPlugInGait});
  }
  return out;
}

std::string synth_case_name(const testing::TestParamInfo<SynthCase>& info) {
  std::string n = info.param.scenario + "_" + std::to_string(static_cast<int>(info.param.rate_hz)) +
                  "hz_" + synth::to_string(info.param.layout);
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SyntheticContacts, testing::ValuesIn(synth_cases()),
                         synth_case_name);

}  // namespace
}  // namespace holostep::stance
