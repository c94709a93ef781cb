// Real-data validation on the seed's own stepping trials (epfl-stepping-subject12): every trial is
// a rest-to-rest repositioning (SOURCE.md), so the analysis must find both feet down at both ends,
// its footprints must turn by the pelvis re-orientation, and repeated trials of one design entry
// should be stepped alike. Floors sit just below the measured figures (docs/validation.md) so that
// a regression fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Trial {
  std::string file;
  int target_index = 0;
  int attempt = 1;
  double theta_deg = 0.0;  // design orientation: lab heading at the start (0 = +X)
  bool ok = false;
  std::string error;
  Take take;
};

double wrap_deg(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

// The footprints' own account of the re-orientation: per foot, the sum of wrapped heading changes
// between its consecutive stances; the two feet averaged.
double footprint_turn_deg(const Take& t) {
  double sum = 0.0;
  int feet = 0;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    std::optional<double> prev;
    double turn = 0.0;
    for (const Stance& s : t.stances) {
      if (s.foot != foot) continue;
      const double h = s.pose.heading_rad * 180.0 / kPi;
      if (prev) turn += wrap_deg(h - *prev);
      prev = h;
    }
    if (prev) {
      sum += turn;
      ++feet;
    }
  }
  return feet > 0 ? sum / feet : 0.0;
}

// All trials read and analysed once per test binary run (the tests below share them).
const std::vector<Trial>& trials(const std::string& folder) {
  static std::vector<Trial> cache;
  static bool loaded = false;
  if (loaded) return cache;
  loaded = true;
  std::ifstream csv(folder + "/trials.csv");
  std::string line;
  std::getline(csv, line);  // header: file,target_index,target_x_cm,target_y_cm,theta,attempt
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() < 6) continue;
    Trial tr;
    tr.file = f[0];
    tr.target_index = std::stoi(f[1]);
    tr.attempt = std::stoi(f[5]);
    tr.theta_deg = std::stod(f[4]);
    auto cap = io::read_capture(folder + "/" + tr.file);
    if (!cap.ok()) {
      tr.error = cap.error().message();
    } else {
      AnalyzeTakeJob job;
      job.capture = &cap.value();
      auto take = job.Run();
      if (take.ok()) {
        tr.ok = true;
        tr.take = std::move(take.value());
      } else {
        tr.error = take.error().message();
      }
    }
    cache.push_back(std::move(tr));
  }
  return cache;
}

TEST(ValidationEpfl, EveryTrialAnalysesAndStartsAndEndsAtRest) {
  HOLOSTEP_SHARED_FILE(folder, "epfl-stepping-subject12");
  const auto& all = trials(folder);
  ASSERT_EQ(all.size(), 195u) << "trials.csv lists 195 trials";
  int at_rest = 0;
  for (const Trial& t : all) {
    EXPECT_TRUE(t.ok) << t.file << ": " << t.error;
    if (!t.ok) continue;
    if (t.take.starts_at_rest && t.take.ends_at_rest) {
      ++at_rest;
    } else {
      std::printf("  not rest-to-rest: %s starts_at_rest=%d ends_at_rest=%d\n", t.file.c_str(),
                  t.take.starts_at_rest, t.take.ends_at_rest);
    }
  }
  std::printf("rest-to-rest: %d / %zu\n", at_rest, all.size());
  EXPECT_GE(at_rest, 187);  // measured 188 / 195
}

TEST(ValidationEpfl, FootprintHeadingChangesAddUpToGamma) {
  HOLOSTEP_SHARED_FILE(folder, "epfl-stepping-subject12");
  const auto& all = trials(folder);
  int within = 0;
  int analysed = 0;
  for (const Trial& t : all) {
    if (!t.ok) continue;
    ++analysed;
    const double feet = footprint_turn_deg(t.take);
    const double err = wrap_deg(feet - t.take.gamma_deg);
    if (std::abs(err) <= 15.0) {
      ++within;
    } else {
      std::printf("  outlier %s: footprints %.1f deg, gamma %.1f deg, error %.1f deg\n",
                  t.file.c_str(), feet, t.take.gamma_deg, err);
    }
  }
  std::printf("footprint turn within 15 deg of gamma: %d / %d\n", within, analysed);
  EXPECT_GE(within, 194);  // measured 195 / 195
}

// Independent of the analysis: every trial starts facing target_theta_deg (lab heading, 0 = +X)
// and ends facing +Y (SOURCE.md), so the re-orientation is 90 - theta. Both the pelvis (gamma) and
// the footprints are checked against it.
TEST(ValidationEpfl, ReorientationMatchesTheDesign) {
  HOLOSTEP_SHARED_FILE(folder, "epfl-stepping-subject12");
  const auto& all = trials(folder);
  int gamma_ok = 0;
  int feet_ok = 0;
  int analysed = 0;
  for (const Trial& t : all) {
    if (!t.ok) continue;
    ++analysed;
    const double design = wrap_deg(90.0 - t.theta_deg);
    const double eg = wrap_deg(t.take.gamma_deg - design);
    const double ef = wrap_deg(footprint_turn_deg(t.take) - design);
    gamma_ok += std::abs(eg) <= 15.0 ? 1 : 0;
    feet_ok += std::abs(ef) <= 15.0 ? 1 : 0;
    if (std::abs(eg) > 15.0 || std::abs(ef) > 15.0) {
      std::printf(
          "  %s design %.0f deg: gamma error %.1f, footprint error %.1f, calibration %zu-%zu\n",
          t.file.c_str(), design, eg, ef, t.take.calibration_first, t.take.calibration_last);
    }
  }
  std::printf("within 15 deg of the design: gamma %d / %d, footprints %d / %d\n", gamma_ok,
              analysed, feet_ok, analysed);
  EXPECT_GE(gamma_ok, 193);  // measured 194 / 195
  EXPECT_GE(feet_ok, 194);   // measured 195 / 195
}

TEST(ValidationEpfl, RepeatedTrialsAgree) {
  HOLOSTEP_SHARED_FILE(folder, "epfl-stepping-subject12");
  const auto& all = trials(folder);
  std::map<int, const Trial*> first;
  for (const Trial& t : all) {
    if (t.attempt == 1 && t.ok) first[t.target_index] = &t;
  }
  int pairs = 0;
  int same_foot = 0;
  int same_steps = 0;
  for (const Trial& t : all) {
    if (t.attempt != 2 || !t.ok) continue;
    auto it = first.find(t.target_index);
    if (it == first.end()) continue;
    const Take& a = it->second->take;
    const Take& b = t.take;
    ++pairs;
    const bool foot = a.starting_foot.has_value() && a.starting_foot == b.starting_foot;
    const bool steps = a.step_count == b.step_count;
    same_foot += foot ? 1 : 0;
    same_steps += steps ? 1 : 0;
    std::printf("  entry %3d: %s %s %d steps | %s %s %d steps%s%s\n", t.target_index,
                it->second->file.c_str(), a.starting_foot ? to_string(*a.starting_foot) : "-",
                a.step_count, t.file.c_str(), b.starting_foot ? to_string(*b.starting_foot) : "-",
                b.step_count, foot ? "" : "  [foot differs]", steps ? "" : "  [steps differ]");
  }
  std::printf("repeated pairs %d: same starting foot %d, same step count %d\n", pairs, same_foot,
              same_steps);
  ASSERT_GT(pairs, 0);
  EXPECT_GT(2 * same_foot, pairs);   // measured 14 / 16
  EXPECT_GT(2 * same_steps, pairs);  // measured 13 / 16
}

}  // namespace
}  // namespace holostep::stance
