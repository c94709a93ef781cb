// Real-data validation on skeleton captures (BVH): joints have no skin-marker noise, so a detected
// stance can be checked directly against the foot joints. During a stance the foot must hold its
// pose (1 cm, 3 deg) and be on the ground (within 3 cm of its lowest height in the take); the
// footprints must turn as the pelvis turns over the same span; on CMU 131_02 the rest periods
// given in its SOURCE.md must be stance for both feet. Checked for the seed's stance and for its
// pinned part (pinned_interval.h). Measured figures and the diagnosis: docs/validation.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "analysis/io/marker_set.h"
#include "analysis/io/readers.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/body_markers.h"
#include "analysis/stance/calibration_pose.h"
#include "analysis/stance/ground_frame.h"
#include "analysis/stance/pinned_interval.h"
#include "analysis/stance/skeleton_registration.h"
#include "tests/support/shared_data.h"

namespace holostep::stance {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPoseTolM = 0.01;
constexpr double kPoseTolDeg = 3.0;
constexpr double kLowTolM = 0.03;
constexpr double kTurnTolDeg = 15.0;

double wrap_deg(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

bool is_end(const io::Capture& c, int index) {
  return c.skeleton && is_end_site(*c.skeleton, c.markers[static_cast<std::size_t>(index)].label);
}

// Per-frame ground pose and height of one foot from its joints, measured here from the capture:
// position = mean of the foot's joints on the ground plane, heading = back (ankle) joint to the
// mean of the others, unwrapped. End sites are left out: they are rig stubs, not measured points
// (Bandai's Toes_L_End coincides with Toes_L; 131_02's LeftToe_End dips 5.9 cm below the floor).
// Height: each joint's height above its own lowest in the take; the foot is on the ground when
// some joint is at its lowest (the contact rule of point 8), `elevation` = the least of them.
struct FootPath {
  std::vector<double> a, b, heading_deg, elevation, ankle_elevation;
};

FootPath foot_path(const io::Capture& c, const std::vector<int>& all, int back) {
  const GroundAxes ax = ground_axes(c.up);
  std::vector<int> idx;
  for (int i : all) {
    if (!is_end(c, i)) idx.push_back(i);
  }
  auto at = [&](int i, std::size_t f, int axis) {
    return static_cast<double>(c.markers[static_cast<std::size_t>(i)].xyz[3 * f + axis]);
  };
  std::vector<double> lowest(idx.size(), 1e9);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    for (std::size_t f = 0; f < c.frames; ++f)
      lowest[k] = std::min(lowest[k], at(idx[k], f, ax.up));
  }
  FootPath p;
  double prev = 0.0;
  for (std::size_t f = 0; f < c.frames; ++f) {
    double sa = 0.0, sb = 0.0, fa = 0.0, fb = 0.0, elev = 1e9, ankle = 0.0;
    int nf = 0;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const int i = idx[k];
      sa += at(i, f, ax.a);
      sb += at(i, f, ax.b);
      const double e = at(i, f, ax.up) - lowest[k];
      elev = std::min(elev, e);
      if (i == back) {
        ankle = e;
      } else {
        fa += at(i, f, ax.a);
        fb += at(i, f, ax.b);
        ++nf;
      }
    }
    const double n = static_cast<double>(idx.size());
    p.a.push_back(sa / n);
    p.b.push_back(sb / n);
    p.elevation.push_back(elev);
    p.ankle_elevation.push_back(ankle);
    double h = std::atan2(fb / nf - at(back, f, ax.b), fa / nf - at(back, f, ax.a)) * 180.0 / kPi;
    if (f > 0) h = prev + wrap_deg(h - prev);
    prev = h;
    p.heading_deg.push_back(h);
  }
  return p;
}

// Pelvis heading from the hip joints (the hip line, as each folder's SOURCE.md measured it):
// direction of left hip -> right hip, unwrapped; its changes are the pelvis turns.
std::vector<double> hip_line_deg(const io::Capture& c) {
  const char* left[] = {"LeftUpLeg", "LeftHip", "UpperLeg_L"};
  const char* right[] = {"RightUpLeg", "RightHip", "UpperLeg_R"};
  const io::Trajectory* l = nullptr;
  const io::Trajectory* r = nullptr;
  for (const char* n : left) l = l ? l : c.find_marker(n);
  for (const char* n : right) r = r ? r : c.find_marker(n);
  std::vector<double> h;
  if (l == nullptr || r == nullptr) return h;
  const GroundAxes ax = ground_axes(c.up);
  for (std::size_t f = 0; f < c.frames; ++f) {
    const double da = r->xyz[3 * f + ax.a] - l->xyz[3 * f + ax.a];
    const double db = r->xyz[3 * f + ax.b] - l->xyz[3 * f + ax.b];
    double d = std::atan2(db, da) * 180.0 / kPi;
    if (!h.empty()) d = h.back() + wrap_deg(d - h.back());
    h.push_back(d);
  }
  return h;
}

struct Hold {
  double pos_m = 0.0, deg = 0.0, elevation_m = 0.0;
};

// Largest distance from the mean pose over frames [f0, f1], and largest elevation.
Hold hold(const FootPath& p, std::size_t f0, std::size_t f1) {
  double ma = 0.0, mb = 0.0, mh = 0.0;
  for (std::size_t f = f0; f <= f1; ++f) {
    ma += p.a[f];
    mb += p.b[f];
    mh += p.heading_deg[f];
  }
  const double n = static_cast<double>(f1 - f0 + 1);
  ma /= n;
  mb /= n;
  mh /= n;
  Hold h;
  for (std::size_t f = f0; f <= f1; ++f) {
    h.pos_m = std::max(h.pos_m, std::hypot(p.a[f] - ma, p.b[f] - mb));
    h.deg = std::max(h.deg, std::abs(p.heading_deg[f] - mh));
    h.elevation_m = std::max(h.elevation_m, p.elevation[f]);
  }
  return h;
}

double mean_over(const std::vector<double>& v, std::size_t f0, std::size_t f1) {
  double s = 0.0;
  for (std::size_t f = f0; f <= f1; ++f) s += v[f];
  return s / static_cast<double>(f1 - f0 + 1);
}

struct Tally {
  int n = 0, pose_ok = 0, low_ok = 0;
  double worst_pos_m = 0.0, worst_deg = 0.0, worst_low_m = 0.0;
  void add(const Hold& h) {
    ++n;
    pose_ok += h.pos_m <= kPoseTolM && h.deg <= kPoseTolDeg ? 1 : 0;
    low_ok += h.elevation_m <= kLowTolM ? 1 : 0;
    worst_pos_m = std::max(worst_pos_m, h.pos_m);
    worst_deg = std::max(worst_deg, h.deg);
    worst_low_m = std::max(worst_low_m, h.elevation_m);
  }
};

struct BvhFigures {
  Tally seed, pinned;
  int pinned_missing = 0;                 // stances with no pinned frame
  double pinned_share = 0.0;              // pinned frames / stance frames
  double turn_error_deg[2] = {0.0, 0.0};  // footprint turn - pelvis turn, per foot
  bool turn_measured[2] = {false, false};
  double turn_error_mean_deg = 0.0;  // the same, feet averaged (the figure the check uses)
  Take take;
  io::Capture capture;
  FootPath left, right;
};

// The analysis's own unfiltered foot tracks (what pinned_interval.h works on).
bool unfiltered_feet(const io::Capture& c, const io::MarkerMatch& match, RegisteredBody& reg) {
  BodyMarkers body;
  std::vector<std::string> warnings;
  std::string error;
  CalibrationWindow cal;
  if (!build_body_markers(c, match, 0, body, warnings, error) ||
      !find_calibration_window(body, CalibrationSettings{}, cal, warnings, error) ||
      !register_skeleton(body, *c.skeleton, cal, reg, error)) {
    ADD_FAILURE() << error;
    return false;
  }
  return true;
}

BvhFigures measure(const std::string& path, const std::string& name) {
  BvhFigures g;
  auto cap = io::read_capture(path);
  EXPECT_TRUE(cap.ok()) << (cap.ok() ? "" : cap.error().message());
  if (!cap.ok()) return g;
  g.capture = std::move(cap.value());
  EXPECT_TRUE(g.capture.skeleton.has_value());
  if (!g.capture.skeleton) return g;
  AnalyzeTakeJob job;
  job.capture = &g.capture;
  auto run = job.Run();
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().message());
  if (!run.ok()) return g;
  g.take = std::move(run.value());
  EXPECT_EQ(g.take.analysed_first_frame, 0u);  // BVH joints are never lost
  auto match = io::match_marker_set(g.capture);
  EXPECT_TRUE(match.ok());
  if (!match.ok()) return g;
  g.left = foot_path(g.capture, match->left_foot, match->left_back);
  g.right = foot_path(g.capture, match->right_foot, match->right_back);
  RegisteredBody reg;
  if (!unfiltered_feet(g.capture, *match, reg)) return g;

  std::printf(
      "%s: %zu frames at %.0f Hz, body height %.3f m (%s), %zu stances, %d steps, "
      "starting foot %s, gamma %.1f\n",
      name.c_str(), g.capture.frames, g.capture.rate_hz, g.take.body_height_m,
      g.take.body_height_source.c_str(), g.take.stances.size(), g.take.step_count,
      g.take.starting_foot ? to_string(*g.take.starting_foot) : "-", g.take.gamma_deg);
  std::size_t stance_frames = 0;
  std::size_t pinned_frames = 0;
  for (const Stance& s : g.take.stances) {
    const bool left = s.foot == Foot::kLeft;
    const FootPath& p = left ? g.left : g.right;
    const PoseTrack& t = left ? reg.left : reg.right;
    const std::size_t f0 = s.start_frame;
    const std::size_t f1 = std::min(s.end_frame, g.capture.frames - 1);
    const Hold seed = hold(p, f0, f1);
    g.seed.add(seed);
    const StanceInterval iv{f0, f1};
    const PinnedInterval pin =
        pinned_intervals(FootTrack{t.a, t.b, t.heading}, {&iv, 1}, g.capture.rate_hz,
                         g.take.body_height_m, StanceSettings{})[0];
    stance_frames += f1 - f0 + 1;
    std::string pin_text = "no pinned frame";
    if (pin.found) {
      const Hold ph = hold(p, pin.start_frame, pin.end_frame);
      g.pinned.add(ph);
      pinned_frames += pin.end_frame - pin.start_frame + 1;
      char buf[160];
      std::snprintf(buf, sizeof buf, "pinned %zu-%zu: %.1f mm / %.1f deg / %.1f mm%s",
                    pin.start_frame, pin.end_frame, 1e3 * ph.pos_m, ph.deg, 1e3 * ph.elevation_m,
                    ph.pos_m <= kPoseTolM && ph.deg <= kPoseTolDeg && ph.elevation_m <= kLowTolM
                        ? ""
                        : " [!]");
      pin_text = buf;
    } else {
      ++g.pinned_missing;
    }
    std::printf(
        "  %-5s %4zu-%4zu: moves %5.1f mm / %4.1f deg, elevation %5.1f mm (ankle %5.1f)%s%s;"
        " %s\n",
        to_string(s.foot), f0, f1, 1e3 * seed.pos_m, seed.deg, 1e3 * seed.elevation_m,
        1e3 * hold(FootPath{p.a, p.b, p.heading_deg, p.ankle_elevation, {}}, f0, f1).elevation_m,
        seed.pos_m <= kPoseTolM && seed.deg <= kPoseTolDeg ? "" : " [pose]",
        seed.elevation_m <= kLowTolM ? "" : " [height]", pin_text.c_str());
  }
  g.pinned_share = stance_frames > 0 ? static_cast<double>(pinned_frames) / stance_frames : 0.0;

  // Footprint turn per foot (the take's stance headings, consecutive changes wrapped) against the
  // hip-line turn over the same span: mean over that foot's first stance to mean over its last.
  // A take that starts or ends mid-walk has its first and last footprints away from the take's
  // ends, so gamma (first to last frame) is not what the footprints can add up to.
  const std::vector<double> hips = hip_line_deg(g.capture);
  EXPECT_FALSE(hips.empty());
  double foot_turn[2] = {0.0, 0.0};
  for (int k = 0; k < 2 && !hips.empty(); ++k) {
    const Stance* first = nullptr;
    const Stance* prev = nullptr;
    for (const Stance& s : g.take.stances) {
      if ((s.foot == Foot::kLeft) != (k == 0)) continue;
      if (prev) foot_turn[k] += wrap_deg((s.pose.heading_rad - prev->pose.heading_rad) * 180 / kPi);
      if (!first) first = &s;
      prev = &s;
    }
    if (first == nullptr || first == prev) continue;
    const double pelvis = mean_over(hips, prev->start_frame, prev->end_frame) -
                          mean_over(hips, first->start_frame, first->end_frame);
    g.turn_measured[k] = true;
    g.turn_error_deg[k] = foot_turn[k] - pelvis;
    std::printf("  %s footprints turn %.1f deg, pelvis over the same span %.1f: error %.1f\n",
                k == 0 ? "left" : "right", foot_turn[k], pelvis, g.turn_error_deg[k]);
  }
  // Feet averaged, as the seed-trial check (docs/validation.md): at rest the body faces the mean of
  // its feet, and a foot's toe-out may differ between the first and last rest (131_02: 30 deg).
  const int measured = (g.turn_measured[0] ? 1 : 0) + (g.turn_measured[1] ? 1 : 0);
  if (measured > 0) {
    g.turn_error_mean_deg = ((g.turn_measured[0] ? g.turn_error_deg[0] : 0.0) +
                             (g.turn_measured[1] ? g.turn_error_deg[1] : 0.0)) /
                            measured;
  }
  std::printf("  footprint turn - pelvis turn over the same spans, feet averaged: %.1f deg\n",
              g.turn_error_mean_deg);
  std::printf(
      "  seed stance: pose ok %d / %d (worst %.1f mm, %.1f deg), on ground %d / %d "
      "(worst %.1f mm); pinned: pose ok %d / %d (worst %.1f mm, %.1f deg), on ground "
      "%d / %d (worst %.1f mm), %d stances without, %.0f%% of stance frames; footprints "
      "(feet averaged) - gamma %.1f deg\n",
      g.seed.pose_ok, g.seed.n, 1e3 * g.seed.worst_pos_m, g.seed.worst_deg, g.seed.low_ok, g.seed.n,
      1e3 * g.seed.worst_low_m, g.pinned.pose_ok, g.pinned.n, 1e3 * g.pinned.worst_pos_m,
      g.pinned.worst_deg, g.pinned.low_ok, g.pinned.n, 1e3 * g.pinned.worst_low_m, g.pinned_missing,
      100.0 * g.pinned_share, wrap_deg(0.5 * (foot_turn[0] + foot_turn[1]) - g.take.gamma_deg));
  return g;
}

// Per take, each count is either kAll (the tolerance holds for every stance: met) or a measured
// floor where it is NOT MET (docs/validation.md says why), so that a regression fails.
constexpr int kAll = -1;

struct BvhCase {
  const char* rel;
  const char* name;
  int seed_pose_ok;  // seed stances within 1 cm / 3 deg of their mean pose
  int seed_low_ok;   // seed stances within 3 cm of the lowest height
  int pinned_pose_ok;
  int pinned_low_ok;
  bool turn_met;  // footprint turn within 15 deg of the pelvis turn (false: NOT MET, printed)
};

void expect_count(const char* what, int ok, int n, int expected) {
  if (expected == kAll) {
    EXPECT_EQ(ok, n) << what;
  } else {
    EXPECT_GE(ok, expected) << what << " (measured floor)";
  }
}

class ValidationBvh : public testing::TestWithParam<BvhCase> {};

TEST_P(ValidationBvh, StancesHoldTheFootOnTheGround) {
  HOLOSTEP_SHARED_FILE(path, GetParam().rel);
  const BvhCase& c = GetParam();
  const BvhFigures g = measure(path, c.name);
  ASSERT_GT(g.seed.n, 0);
  expect_count("seed stance pose", g.seed.pose_ok, g.seed.n, c.seed_pose_ok);
  expect_count("seed stance height", g.seed.low_ok, g.seed.n, c.seed_low_ok);
  expect_count("pinned pose", g.pinned.pose_ok, g.pinned.n, c.pinned_pose_ok);
  expect_count("pinned height", g.pinned.low_ok, g.pinned.n, c.pinned_low_ok);
  // Most stances have a pinned part (at least four in five; measured 4 of 22 without on 131_02's
  // glide, 3 of 38 on Neutral_TR1, none on Bandai), and it is most of the stance on normal walks.
  EXPECT_LE(5 * g.pinned_missing, g.seed.n);
  EXPECT_GT(g.pinned_share, 0.4);
}

TEST_P(ValidationBvh, FootprintsTurnWithThePelvis) {
  HOLOSTEP_SHARED_FILE(path, GetParam().rel);
  const BvhFigures g = measure(path, GetParam().name);
  ASSERT_TRUE(g.turn_measured[0] || g.turn_measured[1]);
  if (GetParam().turn_met) {
    EXPECT_LE(std::abs(g.turn_error_mean_deg), kTurnTolDeg);
  } else {
    EXPECT_GT(std::abs(g.turn_error_mean_deg), kTurnTolDeg) << "now met: update the docs";
  }
}

std::string bvh_case_name(const testing::TestParamInfo<BvhCase>& info) {
  std::string n = info.param.name;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    Takes, ValidationBvh,
    testing::Values(BvhCase{"cmu-stepping/131_02.bvh", "131_02", 4, 8, kAll, kAll, true},
                    BvhCase{"100style-transitions/Neutral_TR1.bvh", "Neutral_TR1", 8, 29, 32, kAll,
                            false},
                    BvhCase{"bandai-namco-motion-nc/dataset-1_walk-back_normal_001.bvh",
                            "bandai_walk_back", 0, kAll, kAll, kAll, true},
                    BvhCase{"bandai-namco-motion-nc/dataset-1_walk-left_normal_001.bvh",
                            "bandai_walk_left", 2, kAll, kAll, kAll, true},
                    BvhCase{"bandai-namco-motion-nc/dataset-1_walk-right_normal_001.bvh",
                            "bandai_walk_right", 1, kAll, kAll, kAll, true},
                    BvhCase{"bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh", "bandai_walk",
                            0, kAll, kAll, kAll, true},
                    BvhCase{"bandai-namco-motion-nc/dataset-2_walk-turn-left_normal_001.bvh",
                            "bandai_turn_left", 3, kAll, kAll, kAll, true},
                    BvhCase{"bandai-namco-motion-nc/dataset-2_walk-turn-right_normal_001.bvh",
                            "bandai_turn_right", 0, kAll, kAll, kAll, true}),
    bvh_case_name);

// 131_02 (SOURCE.md): rest at frames 0-38 and 1191-1246 (120 Hz).
TEST(ValidationBvhCmu, RestPeriodsAreStanceAndStartingFootLeavesFirst) {
  HOLOSTEP_SHARED_FILE(path, "cmu-stepping/131_02.bvh");
  const BvhFigures g = measure(path, "131_02");
  ASSERT_GT(g.seed.n, 0);
  const std::size_t last = g.capture.frames - 1;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const Stance* first = nullptr;
    const Stance* final_stance = nullptr;
    for (const Stance& s : g.take.stances) {
      if (s.foot != foot) continue;
      if (first == nullptr) first = &s;
      final_stance = &s;
    }
    ASSERT_NE(first, nullptr);
    std::printf("  %s: first stance %zu-%zu, last stance %zu-%zu\n", to_string(foot),
                first->start_frame, first->end_frame, final_stance->start_frame,
                final_stance->end_frame);
    EXPECT_EQ(first->start_frame, 0u) << to_string(foot);
    EXPECT_GE(first->end_frame, 38u) << to_string(foot);
    EXPECT_LE(final_stance->start_frame, 1191u) << to_string(foot);
    EXPECT_EQ(final_stance->end_frame, last) << to_string(foot);
  }
  // First foot to leave the rest: first frame after the rest window where the foot is more than
  // 2 cm from its rest position.
  auto leaves = [](const FootPath& p) {
    double ra = 0.0, rb = 0.0;
    for (std::size_t f = 0; f <= 38; ++f) {
      ra += p.a[f] / 39.0;
      rb += p.b[f] / 39.0;
    }
    for (std::size_t f = 0; f < p.a.size(); ++f) {
      if (std::hypot(p.a[f] - ra, p.b[f] - rb) > 0.02) return f;
    }
    return p.a.size();
  };
  const std::size_t fl = leaves(g.left);
  const std::size_t fr = leaves(g.right);
  std::printf("  left foot leaves rest at frame %zu, right at %zu; take starting foot %s\n", fl, fr,
              g.take.starting_foot ? to_string(*g.take.starting_foot) : "-");
  ASSERT_TRUE(g.take.starting_foot.has_value());
  EXPECT_EQ(*g.take.starting_foot, fl < fr ? Foot::kLeft : Foot::kRight);
}

// γ against the hip-line heading change that each folder's SOURCE.md measured independently
// (its own parser and forward kinematics): the pelvis heading comes from the hip joints.
TEST(ValidationBvhGamma, MatchesTheHeadingChangeInSourceMd) {
  struct Expected {
    const char* rel;
    double gamma_deg;
  };
  const Expected cases[] = {
      {"cmu-stepping/131_02.bvh", 17.0},
      {"bandai-namco-motion-nc/dataset-2_walk-turn-left_normal_001.bvh", 103.6},
      {"bandai-namco-motion-nc/dataset-2_walk-turn-right_normal_001.bvh", -95.1},
      {"bandai-namco-motion-nc/dataset-1_walk-left_normal_001.bvh", 2.0},
      {"bandai-namco-motion-nc/dataset-1_walk-right_normal_001.bvh", -2.4},
      {"bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh", 2.1},
      {"bandai-namco-motion-nc/dataset-1_walk-back_normal_001.bvh", 0.0},
  };
  for (const Expected& e : cases) {
    HOLOSTEP_SHARED_FILE(path, e.rel);
    auto capture = io::read_capture(path);
    ASSERT_TRUE(capture.ok()) << capture.error().message();
    AnalyzeTakeJob job;
    job.capture = &capture.value();
    auto take = job.Run();
    ASSERT_TRUE(take.ok()) << take.error().message();
    // SOURCE.md takes first and last frame; the take averages over its rest windows: a few degrees.
    EXPECT_NEAR(take->gamma_deg, e.gamma_deg, 3.0) << e.rel;
  }
}

}  // namespace
}  // namespace holostep::stance
