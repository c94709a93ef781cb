// Gait captures without a head (issue 18): pelvis and foot markers with BTS labels, no
// POINT:UNITS, the vertical axis inferred, the lab origin off the floor. The body height comes
// from the leg over the floor the feet stand on (body_height.h) and the take says which estimate
// it is; the stances are found. Pinned on HoloStep's own synthetic capture of that kind (known
// body height and stances) and on the shared running trial whose floor lies 0.3 m above its lab
// origin, against the hip joint centres the file itself carries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"
#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep {
namespace {

using nlohmann::json;
using test::run_holostep;

struct Written {
  std::string path;
  synth::TakeTruth truth;
};

// The forward walk of three steps, 100 Hz, BTS labels, Y up, floor at `floor_m`, no units, no
// screen axes, no events: what the vendor corpus's sample28_dynamic.c3d looks like.
Written bts_capture(const std::string& dir, const std::string& name, double floor_m) {
  auto script = synth::make_scenario("forward-3-steps");
  EXPECT_TRUE(script.ok()) << script.error().message();
  synth::TakeOptions o;
  o.rate_hz = 100.0;
  o.noise_mm = 1.0;
  o.layout = synth::MarkerLayout::kBtsGait;
  o.up = io::UpAxis::kY;
  o.floor_m = floor_m;
  o.foot_events = false;
  auto take = synth::generate_take(script.value(), o);
  EXPECT_TRUE(take.ok()) << take.error().message();
  io::C3dWriteOptions w;
  w.point_units = false;
  w.screen_axes = false;
  const std::string path = dir + "/" + name + ".c3d";
  EXPECT_TRUE(io::write_c3d(take->capture, path, w).ok());
  return {path, take->truth};
}

json analyse(const std::string& dir, const std::string& path, const std::string& name,
             std::string* out = nullptr) {
  const test::CliRun run = run_holostep({"analyze", "--out", dir + "/takes", path}, dir);
  EXPECT_EQ(run.status, 0) << run.err;
  if (out != nullptr) *out = run.out;
  return json::parse(test::slurp(dir + "/takes/" + name + ".take.json"));
}

// Every truth stance found, same foot, start and end within 50 ms (the stance's definition and
// the truth's exact fixation differ by the criterion's smoothing).
void expect_truth_stances(const json& take, const synth::TakeTruth& truth) {
  ASSERT_EQ(take["stances"].size(), static_cast<std::size_t>(truth.stance_count));
  EXPECT_EQ(take["step_count"], truth.step_count);
  int matched = 0;
  for (const synth::TruthStance& t : truth.stances) {
    if (t.merged) continue;
    for (const json& s : take["stances"]) {
      const bool same_foot = (s["foot"] == "left") == (t.foot == synth::Foot::kLeft);
      if (same_foot && std::abs(s["start_s"].get<double>() - t.start_s) < 0.05 &&
          std::abs(s["end_s"].get<double>() - t.end_s) < 0.05) {
        ++matched;
        break;
      }
    }
  }
  EXPECT_EQ(matched, truth.stance_count);
}

TEST(HeadlessGait, SyntheticBtsCaptureWithItsFloorOffTheLabOrigin) {
  const std::string dir = test::temp_dir("headless_bts");
  const Written w = bts_capture(dir, "bts_floor", 0.3);
  std::string out;
  const json take = analyse(dir, w.path, "bts_floor", &out);
  // The leg over the floor the feet stand on: the synthetic body's hip joint (Winter's 0.530 of
  // its height, Bell's 0.30 ASIS widths below the ASIS) gives its height back.
  EXPECT_NEAR(take["body_height_m"].get<double>(), w.truth.body_height_m,
              0.01 * w.truth.body_height_m);
  const std::string source = take["body_height_source"];
  EXPECT_NE(source.find("hip joint height over the floor"), std::string::npos) << source;
  const std::size_t at = source.find("the floor the feet stand on is ");
  ASSERT_NE(at, std::string::npos) << source;
  EXPECT_NEAR(std::stod(source.substr(at + 31)), 0.3, 0.005) << source;
  EXPECT_NE(out.find("body height 1.8"), std::string::npos) << out;
  EXPECT_NE(out.find(source), std::string::npos) << out;  // analyze says which estimate
  expect_truth_stances(take, w.truth);
}

TEST(HeadlessGait, SyntheticBtsCaptureOnTheLabFloor) {
  const std::string dir = test::temp_dir("headless_bts0");
  const Written w = bts_capture(dir, "bts_lab", 0.0);
  const json take = analyse(dir, w.path, "bts_lab");
  // The lab floor is the floor: the pelvis markers over it / 0.53, which reads the body tall by
  // as much as the markers sit above the hip joint (ASIS 0.570, sacrum 0.590 of its height).
  const double markers = (2.0 * 0.570 + 0.590) / 3.0;
  EXPECT_NEAR(take["body_height_m"].get<double>(), w.truth.body_height_m * markers / 0.53, 0.02);
  EXPECT_EQ(take["body_height_source"], "leg length (pelvis height / 0.53)");
  expect_truth_stances(take, w.truth);
}

// constraintTest.trc (OpenSim's IK test data: a runner, 44 markers, no head marker the presets
// know, Y up) stands on a floor 0.31 m above its lab origin. Its own hip joint centre markers
// (R_HJC, L_HJC) give the hip height the estimate stands for: over the same floor / 0.53.
TEST(HeadlessGait, RunningTrialWithItsFloorOffTheLabOriginFindsItsStances) {
  HOLOSTEP_SHARED_FILE(path, "opensim-trc-corpus/constraintTest.trc");
  const std::string dir = test::temp_dir("headless_run");
  const json take = analyse(dir, path, "constraintTest");
  const std::string source = take["body_height_source"];
  EXPECT_NE(source.find("hip joint height over the floor"), std::string::npos) << source;
  auto cap = io::read_capture(path);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  // The floor as the take reports it, and the file's hip centres' median height over it.
  const double floor_m = std::stod(source.substr(source.find("stand on is ") + 12));
  std::vector<double> hjc;
  for (const io::Trajectory& t : cap->markers) {
    if (t.label != "R_HJC" && t.label != "L_HJC") continue;
    for (std::size_t f = 0; f < cap->frames; ++f) {
      const float y = t.xyz[3 * f + 1];
      if (std::isfinite(y)) hjc.push_back(y);
    }
  }
  ASSERT_FALSE(hjc.empty());
  std::nth_element(hjc.begin(), hjc.begin() + static_cast<long>(hjc.size() / 2), hjc.end());
  const double from_hjc = (hjc[hjc.size() / 2] - floor_m) / 0.53;
  std::printf("  constraintTest: body height %.3f m, from its hip centre markers %.3f m\n",
              take["body_height_m"].get<double>(), from_hjc);
  EXPECT_NEAR(take["body_height_m"].get<double>(), from_hjc, 0.02 * from_hjc);
  // 10.5 s of running: alternating stances, left and right.
  ASSERT_GE(take["stances"].size(), 28u);
  int left = 0;
  for (const json& s : take["stances"]) left += s["foot"] == "left";
  EXPECT_GE(left, 12);
  EXPECT_GE(static_cast<int>(take["stances"].size()) - left, 12);
}

}  // namespace
}  // namespace holostep
