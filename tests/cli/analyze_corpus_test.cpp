// `holostep analyze` on the gait trials of the reader corpora (../shared/data/c3d-vendor-corpus,
// opensim-trc-corpus): files of other writers and marker protocols, matched by the new presets,
// the label rule or the position rule. Each must give alternating stances; where the file has
// force plates, its plate contacts are checked as tests/stance/validation_gait_test.cpp checks the
// dev gait files: every complete contact whose foot is known (events, or the markers over the
// plate) holds exactly one seed stance of that foot (20 ms slack), whose contact interval meets
// the plate's within 50 ms. The counts measured here are pinned (docs/validation.md lists them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/force_plate_contacts.h"
#include "analysis/io/marker_set.h"
#include "analysis/io/readers.h"
#include "analysis/io/writers.h"
#include "tests/cli/cli_run.h"

namespace holostep::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kContainSlackS = 0.020;
constexpr double kContactTolS = 0.050;

struct PlateFigures {
  int contacts = 0;      // complete plate contacts whose foot is known
  int shared = 0;        // ... during which the other foot also stands on the plate
  int one_stance = 0;    // ... holding exactly one seed stance of that foot
  int start_within = 0;  // of those, contact start within kContactTolS of the plate's
  int end_within = 0;
};

// Even-odd rule on the plate's corner polygon, on the ground (the two axes that are not up).
bool over_plate(const io::ForcePlate& plate, io::UpAxis up, const io::Trajectory& t,
                std::size_t f) {
  const int a = up == io::UpAxis::kX ? 1 : up == io::UpAxis::kY ? 2 : 0;
  const int b = up == io::UpAxis::kX ? 2 : up == io::UpAxis::kY ? 0 : 1;
  const std::size_t n = plate.corners.size() / 3;
  const float pa = t.xyz[3 * f + a], pb = t.xyz[3 * f + b];
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const float ia = plate.corners[3 * i + a], ib = plate.corners[3 * i + b];
    const float ja = plate.corners[3 * j + a], jb = plate.corners[3 * j + b];
    if ((ib > pb) != (jb > pb) && pa < (ja - ia) * (pb - ib) / (jb - ib) + ia) inside = !inside;
  }
  return inside;
}

// Whether the other foot stands on the contact's plate too: a seed stance of it overlaps the
// contact by 50 ms or more, with its back marker over the plate in most of the overlap (a plate
// loaded by two feet in turn measures neither foot's contact; gait labs drop such strikes).
bool shared_contact(const io::Capture& cap, const json& take, const io::PlateContact& c) {
  const io::ForcePlate& plate = cap.force_plates[static_cast<std::size_t>(c.plate)];
  auto match = io::match_marker_set(cap);
  if (!match.ok() || plate.corners.size() != 12) return false;
  const std::string other = c.foot == "left" ? "right" : "left";
  const int back = other == "left" ? match->left_back : match->right_back;
  if (back < 0) return false;
  const io::Trajectory& m = cap.markers[static_cast<std::size_t>(back)];
  for (const json& s : take["stances"]) {
    if (s["foot"] != other) continue;
    const double t0 = std::max(s["start_s"].get<double>(), c.start_s);
    const double t1 = std::min(s["end_s"].get<double>(), c.end_s);
    constexpr double kMinOverlapS = 0.050;
    if (t1 - t0 < kMinOverlapS) continue;
    std::size_t seen = 0, over = 0;
    for (auto f = static_cast<std::size_t>(std::lround(t0 * cap.rate_hz));
         f <= static_cast<std::size_t>(std::lround(t1 * cap.rate_hz)) && f < m.frames(); ++f) {
      if (!m.valid(f)) continue;
      ++seen;
      over += over_plate(plate, cap.up, m, f) ? 1 : 0;
    }
    if (seen > 0 && 2 * over > seen) return true;
  }
  return false;
}

PlateFigures plate_figures(const std::string& path, const json& take) {
  PlateFigures g;
  auto cap = io::read_capture(path);
  EXPECT_TRUE(cap.ok()) << (cap.ok() ? "" : cap.error().message());
  if (!cap.ok()) return g;
  for (const io::PlateContact& c : io::plate_contacts(cap.value())) {
    if (!c.complete || c.foot.empty()) continue;
    ++g.contacts;
    if (shared_contact(cap.value(), take, c)) {
      ++g.shared;
      std::printf("  plate %d %-5s %.3f-%.3f s (%s): the other foot stands on it too\n", c.plate,
                  c.foot.c_str(), c.start_s, c.end_s, c.foot_rule.c_str());
      continue;
    }
    std::vector<const json*> inside;
    for (const json& s : take["stances"]) {
      if (s["foot"] != c.foot) continue;
      if (s["start_s"].get<double>() >= c.start_s - kContainSlackS &&
          s["end_s"].get<double>() <= c.end_s + kContainSlackS) {
        inside.push_back(&s);
      }
    }
    std::printf("  plate %d %-5s %.3f-%.3f s (%s): %zu seed stance(s) inside", c.plate,
                c.foot.c_str(), c.start_s, c.end_s, c.foot_rule.c_str(), inside.size());
    if (inside.size() == 1) {
      ++g.one_stance;
      const double ds = (*inside[0])["contact_start_s"].get<double>() - c.start_s;
      const double de = (*inside[0])["contact_end_s"].get<double>() - c.end_s;
      g.start_within += std::abs(ds) <= kContactTolS ? 1 : 0;
      g.end_within += std::abs(de) <= kContactTolS ? 1 : 0;
      std::printf(", contact start error %+.1f ms, end error %+.1f ms", 1e3 * ds, 1e3 * de);
    }
    std::printf("\n");
  }
  return g;
}

struct Trial {
  const char* file;
  std::size_t min_stances;
  bool plates;
  PlateFigures want;  // pinned from the measurement (docs/validation.md)
};

// The takes: gait trials (walking) with foot markers. (Static trials, upper-limb and robot files,
// time-normalised cycles and the dance are not; inspect covers them. constraintTest.trc, running,
// has its own test below.) {contacts, shared, one stance, start within, end within}.
const std::vector<Trial>& trials() {
  static const std::vector<Trial> t = {
      // Foot triads on the dorsum (label rule): the stance lies in the contact, but the contact
      // layer's first-contact search, tuned for heel and toe markers, starts 95-200 ms early.
      {"c3d-vendor-corpus/sample01_Eb015si.c3d", 6, true, {2, 0, 2, 0, 2}},
      {"c3d-vendor-corpus/sample01_Eb015sr.c3d", 6, true, {2, 0, 2, 0, 2}},
      {"c3d-vendor-corpus/sample06_MACsample.c3d", 3, false, {}},
      // Position rule. The same markers in both files; the type-2 plate (diagonal calibration
      // only) unloads 35 ms later than the type-4 one, so its contact end misses by 77 ms.
      {"c3d-vendor-corpus/sample10_TYPE-2.C3D", 3, true, {1, 0, 1, 1, 0}},
      {"c3d-vendor-corpus/sample10_TYPE-4.C3D", 3, true, {1, 0, 1, 1, 1}},
      {"c3d-vendor-corpus/sample10_type-2a.c3d", 4, true, {2, 0, 2, 2, 2}},
      {"c3d-vendor-corpus/sample10_type-4a.c3d", 4, true, {2, 0, 2, 2, 2}},
      // Position rule; plate 0 carries the right foot, then the left (a shared contact).
      {"c3d-vendor-corpus/sample18_bad_parameter_section.c3d", 8, true, {2, 1, 1, 1, 1}},
      {"c3d-vendor-corpus/sample28_dynamic.C3D", 4, true, {1, 0, 1, 1, 1}},
      {"c3d-vendor-corpus/sample28_type1.C3D", 4, true, {1, 0, 1, 1, 1}},
      {"c3d-vendor-corpus/others_ADemo1_rewrite_c3d_pc_float.c3d", 4, true, {1, 0, 1, 1, 1}},
      {"c3d-vendor-corpus/others_ADemo1_rewrite_c3d_pc_integer.c3d", 4, true, {1, 0, 1, 1, 1}},
      {"c3d-vendor-corpus/others_Gait.c3d", 4, true, {2, 0, 2, 2, 2}},
      {"opensim-trc-corpus/subject01_synthetic_marker_data.trc", 2, false, {}},
  };
  return t;
}

std::string take_path(const std::string& out, const std::string& file) {
  return out + "/" + fs::path(file).stem().string() + ".take.json";
}

// Stances of each foot alternate with the other's (no foot steps twice in a row while the other
// stands) and every stance lies inside its contact interval.
void expect_gait_stances(const json& take, std::size_t min_stances, const std::string& name) {
  const json& stances = take["stances"];
  EXPECT_GE(stances.size(), min_stances) << name;
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const json& s = stances[i];
    EXPECT_LE(s["contact_start_s"].get<double>(), s["start_s"].get<double>() + 1e-9) << name;
    EXPECT_GE(s["contact_end_s"].get<double>(), s["end_s"].get<double>() - 1e-9) << name;
    if (i > 0) {
      EXPECT_NE(s["foot"], stances[i - 1]["foot"]) << name << " stance " << i;
    }
  }
}

TEST(AnalyzeCorpus, GaitTrialsOfOtherWritersFindTheirStancesAndPlateContacts) {
  HOLOSTEP_SHARED_FILE(source, "c3d-vendor-corpus/SOURCE.md");
  const std::string data = fs::path(source).parent_path().parent_path().string();
  const std::string dir = temp_dir("analyze_corpus");
  std::vector<std::string> args{"analyze", "--quiet", "--out", dir + "/out"};
  for (const Trial& t : trials()) args.push_back(data + "/" + t.file);
  const CliRun run = run_holostep(args, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  for (const Trial& t : trials()) {
    SCOPED_TRACE(t.file);
    const std::string path = take_path(dir + "/out", t.file);
    ASSERT_TRUE(fs::exists(path)) << path;
    const json take = json::parse(slurp(path));
    std::printf("%s: %zu stances, preset %s\n", t.file, take["stances"].size(),
                take["preset"].get<std::string>().c_str());
    expect_gait_stances(take, t.min_stances, t.file);
    if (!t.plates) continue;
    const PlateFigures g = plate_figures(data + "/" + t.file, take);
    std::printf("  contacts %d (shared %d), one stance %d, start ok %d, end ok %d\n", g.contacts,
                g.shared, g.one_stance, g.start_within, g.end_within);
    EXPECT_EQ(g.contacts, t.want.contacts);
    EXPECT_EQ(g.shared, t.want.shared);
    // (i) every unshared contact holds one seed stance of its foot.
    EXPECT_EQ(g.one_stance, g.contacts - g.shared);
    EXPECT_EQ(g.one_stance, t.want.one_stance);
    EXPECT_EQ(g.start_within, t.want.start_within);
    EXPECT_EQ(g.end_within, t.want.end_within);
  }
}

// sample18's labels say nothing (P1..P45), but its header events do: LHS, RIC... are strikes and
// RFO, LTO... offs of the foot their first letter names. The position rule's left and right must
// agree with them: the take event of that kind nearest each labelled one is of its foot.
TEST(AnalyzeCorpus, PositionRuleSidesAgreeWithSample18sLabelledEvents) {
  HOLOSTEP_SHARED_FILE(path, "c3d-vendor-corpus/sample18_bad_parameter_section.c3d");
  const std::string dir = temp_dir("analyze_corpus_events");
  const CliRun run = run_holostep({"analyze", "--quiet", "--out", dir, path}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const json take = json::parse(slurp(dir + "/sample18_bad_parameter_section.take.json"));
  EXPECT_EQ(take["preset"], "position");
  auto cap = io::read_capture(path);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  ASSERT_EQ(cap->events.size(), 7u);  // SOURCE.md: 7 header events
  int checked = 0;
  for (const io::Event& e : cap->events) {
    const std::string what = e.label.substr(1);
    const std::string kind = what == "HS" || what == "IC"   ? "foot_strike"
                             : what == "TO" || what == "FO" ? "foot_off"
                                                            : "";
    ASSERT_FALSE(kind.empty()) << e.label;
    const std::string side = e.label[0] == 'L' ? "left" : "right";
    const json* nearest = nullptr;
    for (const json& te : take["events"]) {
      if (te["kind"] != kind) continue;
      if (nearest == nullptr || std::abs(te["time_s"].get<double>() - e.time_s) <
                                    std::abs((*nearest)["time_s"].get<double>() - e.time_s)) {
        nearest = &te;
      }
    }
    ASSERT_NE(nearest, nullptr) << e.label;
    const double dt = (*nearest)["time_s"].get<double>() - e.time_s;
    std::printf("  %s %.3f s: nearest take %s %s at %+.1f ms\n", e.label.c_str(), e.time_s,
                kind.c_str(), (*nearest)["foot"].get<std::string>().c_str(), 1e3 * dt);
    EXPECT_EQ((*nearest)["foot"], side) << e.label << " at " << e.time_s;
    EXPECT_LT(std::abs(dt), 0.1) << e.label;
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

// constraintTest.trc runs overground on a floor 0.3 m above the lab origin: the body height comes
// from the hip joint's height over the floor the feet stand on (headless_gait_test.cpp checks it
// against the file's own hip centres), and analyze finds the alternating stances of 10.5 s of
// running; with the runner's height given it finds the same count.
TEST(AnalyzeCorpus, RunningTrialFindsItsStancesOverItsOwnFloor) {
  HOLOSTEP_SHARED_FILE(path, "opensim-trc-corpus/constraintTest.trc");
  const std::string dir = test::temp_dir("analyze_corpus_run");
  const CliRun run = run_holostep({"analyze", "--quiet", "--out", dir, path}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const json take = json::parse(slurp(dir + "/constraintTest.take.json"));
  EXPECT_EQ(take["preset"], "opensim-gait2392");
  expect_gait_stances(take, 28, "constraintTest");
  const CliRun given =
      run_holostep({"analyze", "--quiet", "--body-height", "1.75", "--out", dir, path}, dir);
  ASSERT_EQ(given.status, 0) << given.err;
  const json fixed = json::parse(slurp(dir + "/constraintTest.take.json"));
  EXPECT_EQ(fixed["body_height_source"], "user");
  expect_gait_stances(fixed, 28, "constraintTest");
}

// The rules end to end on HoloStep's own synthetic walk (Plug-in Gait labels, known truth): the
// same take with its labels renamed into another protocol (a preset of another model, the label
// rule) or into names that say nothing (position rule) picks the same markers in the same order,
// so analyze writes the same stances, to the last digit.
TEST(AnalyzeCorpus, RenamedLabelsGiveTheSameStances) {
  const std::string dir = temp_dir("analyze_corpus_renamed");
  const std::string pig = dir + "/walk.c3d";
  const CliRun synth =
      run_holostep({"synth", "--out", pig, "--scenario", "forward-3-steps", "--layout",
                    "plug-in-gait", "--rate", "120", "--noise-mm", "1"},
                   dir);
  ASSERT_EQ(synth.status, 0) << synth.err;
  auto cap = io::read_c3d(pig);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  const std::map<std::string, std::map<std::string, std::string>> schemes = {
      {"walk_bts",
       {{"LHEE", "l heel"},
        {"LTOE", "l met"},
        {"LANK", "l mall"},
        {"RHEE", "r heel"},
        {"RTOE", "r met"},
        {"RANK", "r mall"},
        {"LASI", "l asis"},
        {"RASI", "r asis"},
        {"LPSI", "l psis"},
        {"RPSI", "r psis"}}},
      {"walk_french",
       {{"LHEE", "G.Talon"},
        {"LTOE", "G.Orteil"},
        {"LANK", "G.Malleole"},
        {"RHEE", "D.Talon"},
        {"RTOE", "D.Orteil"},
        {"RANK", "D.Malleole"},
        {"LASI", "G.EIAS"},
        {"RASI", "D.EIAS"},
        {"LPSI", "G.EIPS"},
        {"RPSI", "D.EIPS"}}},
      {"walk_anonymous",
       {{"LHEE", "P1"},
        {"LTOE", "P2"},
        {"LANK", "P3"},
        {"RHEE", "P4"},
        {"RTOE", "P5"},
        {"RANK", "P6"},
        {"LASI", "P7"},
        {"RASI", "P8"},
        {"LPSI", "P9"},
        {"RPSI", "P10"}}},
  };
  // The reference goes through the same write and read as the renamed copies (metres to the
  // file's mm and back rounds in float).
  std::vector<std::string> files{dir + "/walk_pig.c3d"};
  ASSERT_TRUE(io::write_c3d(cap.value(), files.front()).ok());
  for (const auto& [name, labels] : schemes) {
    io::Capture c = cap.value();
    for (io::Trajectory& t : c.markers) t.label = labels.at(t.label);
    files.push_back(dir);
    files.back().append("/").append(name).append(".c3d");
    ASSERT_TRUE(io::write_c3d(c, files.back()).ok());
  }
  std::vector<std::string> args{"analyze", "--quiet", "--out", dir + "/out"};
  args.insert(args.end(), files.begin(), files.end());
  const CliRun run = run_holostep(args, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const json reference = json::parse(slurp(dir + "/out/walk_pig.take.json"));
  ASSERT_GE(reference["stances"].size(), 4u);
  EXPECT_EQ(reference["preset"], "vicon-pig");
  for (const auto& [name, labels] : schemes) {
    SCOPED_TRACE(name);
    std::string take_file = dir;
    take_file.append("/out/").append(name).append(".take.json");
    const json take = json::parse(slurp(take_file));
    EXPECT_EQ(take["preset"], name == "walk_anonymous" ? "position"
                              : name == "walk_bts"     ? "camarc"
                                                       : "labels");
    if (name != "walk_anonymous") {
      EXPECT_EQ(take["stances"], reference["stances"]);
      EXPECT_EQ(take["events"], reference["events"]);
      continue;
    }
    // No label names a heel here, so the contact layer fits a virtual heel below the back
    // marker (as for the seed's ankle markers) and the contact intervals move by up to 3 frames
    // (25 ms); the stances themselves do not.
    const auto without_contacts = [](json stances) {
      for (json& s : stances) {
        for (const char* key : {"contact_start_s", "contact_end_s"}) s.erase(key);
      }
      return stances;
    };
    EXPECT_EQ(without_contacts(take["stances"]), without_contacts(reference["stances"]));
    ASSERT_EQ(take["events"].size(), reference["events"].size());
    for (std::size_t i = 0; i < take["events"].size(); ++i) {
      EXPECT_NEAR(take["events"][i]["time_s"].get<double>(),
                  reference["events"][i]["time_s"].get<double>(),
                  0.030);  // the gait validation's event tolerance
    }
  }
}

}  // namespace
}  // namespace holostep::test
