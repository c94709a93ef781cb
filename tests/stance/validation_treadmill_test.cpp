// Real-data validation of the treadmill compensation on OpenSim's subject01_walk1 (Gait2354): a
// treadmill trial whose stance foot travels with the belt at about 1.1 m/s (SOURCE.md of
// opensim-core-gait). The force contacts come straight from the GRF table's vertical columns with
// this file's own thresholding (not io::plate_contacts), so the check does not share code with
// the analysis or its other validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/io/marker_set.h"
#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/belt_compensation.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/gap_fill.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

constexpr double kLoadN = 20.0;           // above the unloaded level: the foot is on the belt
constexpr double kMinContactS = 0.050;    // shorter loads are noise, not contacts
constexpr double kContainSlackS = 0.020;  // as validation_gait_test.cpp
constexpr double kContactTolS = 0.050;

struct ForceContact {
  Foot foot;
  double start_s, end_s;
};

// Complete contacts (not cut by the start or end of the record) of one vertical force column.
// The unloaded level is the column's 2nd percentile: a walking foot is in swing for a third of
// each cycle, so low percentiles are unloaded samples (the median is a loaded one here). Times are
// read from the table's time column, which is rounded to 4 decimals (1/dt would be 2 % off).
std::vector<ForceContact> force_contacts(const std::vector<float>& fy,
                                         const std::vector<float>& time, Foot foot) {
  std::vector<float> sorted(fy);
  std::sort(sorted.begin(), sorted.end());
  const double unloaded = sorted[sorted.size() / 50];
  std::vector<ForceContact> out;
  std::size_t i = 0;
  while (i < fy.size()) {
    if (!(fy[i] > unloaded + kLoadN)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < fy.size() && fy[j + 1] > unloaded + kLoadN) ++j;
    const bool complete = i > 0 && j + 1 < fy.size();
    if (complete && time[j] - time[i] >= kMinContactS) out.push_back({foot, time[i], time[j]});
    i = j + 1;
  }
  return out;
}

const std::vector<float>* channel(const io::Capture& c, const std::string& label) {
  for (const io::AnalogChannel& ch : c.analogs) {
    if (ch.label == label) return &ch.values;
  }
  return nullptr;
}

// ground_force_vy acts on calcn_r, 1_ground_force_vy on calcn_l (subject01_walk1_grf.xml).
std::vector<ForceContact> read_force_contacts(const std::string& path) {
  auto grf = io::read_mot(path);
  EXPECT_TRUE(grf.ok()) << (grf.ok() ? "" : grf.error().message());
  if (!grf.ok()) return {};
  const auto* time = channel(grf.value(), "time");
  const auto* right = channel(grf.value(), "ground_force_vy");
  const auto* left = channel(grf.value(), "1_ground_force_vy");
  EXPECT_TRUE(time && right && left) << "GRF columns missing in " << path;
  if (!time || !right || !left) return {};
  auto out = force_contacts(*right, *time, Foot::kRight);
  const auto l = force_contacts(*left, *time, Foot::kLeft);
  out.insert(out.end(), l.begin(), l.end());
  return out;
}

// Independent belt velocity: each foot's heel marker displacement over the middle half of its
// complete force contacts (foot flat on the belt, away from strike and push-off), averaged.
void heel_belt_velocity(const io::Capture& cap, const std::vector<ForceContact>& contacts,
                        double& vx, double& vz) {
  vx = vz = 0.0;
  int n = 0;
  for (const ForceContact& c : contacts) {
    const std::string label = c.foot == Foot::kRight ? "R.Heel" : "L.Heel";
    for (const io::Trajectory& t : cap.markers) {
      if (t.label != label) continue;
      const double q = 0.25 * (c.end_s - c.start_s);
      const auto f0 = static_cast<std::size_t>(std::lround((c.start_s + q) * cap.rate_hz));
      const auto f1 = static_cast<std::size_t>(std::lround((c.end_s - q) * cap.rate_hz));
      if (!t.valid(f0) || !t.valid(f1)) continue;
      const double dt = static_cast<double>(f1 - f0) / cap.rate_hz;
      vx += (t.x(f1) - t.x(f0)) / dt;
      vz += (t.z(f1) - t.z(f0)) / dt;
      ++n;
    }
  }
  if (n > 0) {
    vx /= n;
    vz /= n;
  }
}

TEST(ValidationTreadmill, Subject01Walk1) {
  HOLOSTEP_SHARED_FILE(trc, "opensim-core-gait/subject01_walk1.trc");
  HOLOSTEP_SHARED_FILE(mot, "opensim-core-gait/subject01_walk1_grf.mot");
  const auto contacts = read_force_contacts(mot);
  // Two complete contacts: right 0.618-1.408 s and left 1.247-2.017 s (groundtruth-dev.json).
  ASSERT_EQ(contacts.size(), 2u);

  auto cap = io::read_capture(trc);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  AnalyzeTakeJob job;
  job.capture = &cap.value();
  auto run = job.Run();
  ASSERT_TRUE(run.ok()) << run.error().message();
  const Take& take = run.value();
  const auto& w = take.warnings;
  EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string& s) {
    return s.find("treadmill trial") != std::string::npos &&
           s.find("compensated") != std::string::npos;
  }));
  // The residual check after registration finds no belt left in the compensated markers.
  EXPECT_FALSE(std::any_of(w.begin(), w.end(), [](const std::string& s) {
    return s.find("treadmill suspected") != std::string::npos;
  }));

  int one_stance = 0;
  int start_within = 0;
  int end_within = 0;
  double worst_start_s = 0.0;
  for (const ForceContact& c : contacts) {
    std::vector<const Stance*> in;
    for (const Stance& s : take.stances) {
      if (s.foot == c.foot && s.start_s >= c.start_s - kContainSlackS &&
          s.end_s <= c.end_s + kContainSlackS) {
        in.push_back(&s);
      }
    }
    std::printf("  %-5s force %.4f-%.4f s: %zu seed stance(s) inside", to_string(c.foot), c.start_s,
                c.end_s, in.size());
    if (in.size() == 1) {
      ++one_stance;
      const Stance& s = *in.front();
      const double ds = s.contact_start_s - c.start_s;
      const double de = s.contact_end_s - c.end_s;
      start_within += std::abs(ds) <= kContactTolS ? 1 : 0;
      end_within += std::abs(de) <= kContactTolS ? 1 : 0;
      worst_start_s = std::max(worst_start_s, std::abs(ds));
      std::printf(" [%.3f-%.3f s], contact %.3f-%.3f s, start error %+.1f ms, end error %+.1f ms",
                  s.start_s, s.end_s, s.contact_start_s, s.contact_end_s, 1e3 * ds, 1e3 * de);
    }
    std::printf("\n");
  }
  int spanning = 0;  // seed stances overlapping two complete contacts of their foot
  for (const Stance& s : take.stances) {
    const auto n = std::count_if(contacts.begin(), contacts.end(), [&](const ForceContact& c) {
      return c.foot == s.foot && s.start_s <= c.end_s && s.end_s >= c.start_s;
    });
    spanning += n > 1 ? 1 : 0;
  }
  // (i) met: one seed stance inside each complete force contact, none spanning two.
  EXPECT_EQ(one_stance, 2);
  EXPECT_EQ(spanning, 0);
  // (ii) met at both ends. In the belt's frame the heel skims the belt, within 3 mm of its lowest
  // height and descending slower than 0.10 m/s 50-65 ms before the force rises while it still
  // slides forward at about 2 m/s; ContactSettings::strike_skim_speed_mps keeps that glide from
  // counting as the strike (without it the starts were -52 and -63 ms).
  EXPECT_EQ(end_within, 2);
  EXPECT_EQ(start_within, 2);
  std::printf("  worst contact start error %.1f ms\n", 1e3 * worst_start_s);
}

// The take's matched, gap-filled markers, as the analysis builds them before registration.
bool gap_filled_body(const io::Capture& cap, BodyMarkers& body) {
  auto match = io::match_marker_set(cap);
  EXPECT_TRUE(match.ok()) << (match.ok() ? "" : match.error().message());
  if (!match.ok()) return false;
  std::vector<std::string> warnings;
  std::string error;
  const bool ok = build_body_markers(
      cap, match.value(), max_gap_samples(StanceSettings{}, cap.rate_hz), body, warnings, error);
  EXPECT_TRUE(ok) << error;
  return ok;
}

// The belt estimate against the heel markers' own travel during foot-flat. Tolerance 0.05 m/s on
// the velocity vector: the six foot markers give mid-stance belt speeds within 0.02 m/s of each
// other (1.118-1.139 m/s), and the estimate's low-foot frames include strike and push-off where
// the foot rolls on the belt. 0.05 m/s left over drifts a stance foot 4 cm over a 0.8 s stance,
// under a third of the stance threshold (0.0002 per 480 Hz frame x 1.75 m = 0.17 m/s).
TEST(ValidationTreadmill, BeltSpeedFromTheFeet) {
  HOLOSTEP_SHARED_FILE(trc, "opensim-core-gait/subject01_walk1.trc");
  HOLOSTEP_SHARED_FILE(mot, "opensim-core-gait/subject01_walk1_grf.mot");
  auto cap = io::read_capture(trc);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  BodyMarkers body;
  ASSERT_TRUE(gap_filled_body(cap.value(), body));
  const BeltEstimate belt = estimate_belt(body);
  double ref_x = 0.0;
  double ref_z = 0.0;
  heel_belt_velocity(cap.value(), read_force_contacts(mot), ref_x, ref_z);
  std::printf(
      "  belt estimate %.3f m/s (a %.3f, b %.3f; %zu low-foot frames, median speed %.3f, "
      "steadiness %.2f); heels in foot-flat %.3f m/s (x %.3f, z %.3f)\n",
      belt.speed_mps(), belt.a_mps, belt.b_mps, belt.samples, belt.median_speed_mps,
      belt.steadiness, std::hypot(ref_x, ref_z), ref_x, ref_z);
  EXPECT_TRUE(belt.detected);
  // Y up: ground axis a is lab z, b is lab x (ground_frame.h).
  EXPECT_NEAR(belt.a_mps, ref_z, 0.05);
  EXPECT_NEAR(belt.b_mps, ref_x, 0.05);
  EXPECT_NEAR(belt.speed_mps(), 1.1, 0.1);  // SOURCE.md: "about 1.1 m/s"
}

// Overground gait is not a belt: its estimate stays undetected, so compensation leaves it alone.
TEST(ValidationTreadmill, OvergroundGaitHasNoBelt) {
  for (const char* rel : {"opensim-core-gait/walking2.c3d", "btkdata-c3d/FunctionalWalk.c3d"}) {
    HOLOSTEP_SHARED_FILE(path, rel);
    auto cap = io::read_capture(path);
    ASSERT_TRUE(cap.ok()) << cap.error().message();
    BodyMarkers body;
    ASSERT_TRUE(gap_filled_body(cap.value(), body)) << rel;
    const BeltEstimate belt = estimate_belt(body);
    std::printf("  %s: median low-foot speed %.3f m/s, steadiness %.2f over %zu frames\n", rel,
                belt.median_speed_mps, belt.steadiness, belt.samples);
    EXPECT_FALSE(belt.detected) << rel;
    EXPECT_GT(belt.samples, 0u) << rel;
  }
}

}  // namespace
}  // namespace holostep::stance
