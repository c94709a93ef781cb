// `holostep inspect --json` on every capture in ../shared/data, checked against the facts each
// folder's SOURCE.md states (measured there with independent readers), and its failure handling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_run.h"
#include "tests/support/shared_data.h"

namespace holostep::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool is_capture(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".c3d" || ext == ".trc" || ext == ".mot" || ext == ".sto" || ext == ".bvh";
}

std::vector<std::string> captures_under(const std::string& root) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && is_capture(e.path())) {
      files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Frame count from a C3D header (Intel byte order): words 4 and 5 hold the first and last frame.
long intel_header_frames(const std::string& path) {
  std::string h(10, '\0');
  std::ifstream(path, std::ios::binary).read(h.data(), 10);
  const auto word = [&h](int i) {
    return static_cast<long>(static_cast<unsigned char>(h[i]) |
                             (static_cast<unsigned char>(h[i + 1]) << 8));
  };
  return word(8) - word(6) + 1;
}

std::vector<std::string> labels(const json& arr) { return arr.get<std::vector<std::string>>(); }

// What SOURCE.md says about one file. Empty/negative fields are not stated there.
struct Expected {
  std::string format;
  std::string processor{};  // "" = null (non-C3D)
  double rate_hz = 0;
  long frames = 0;
  long first_frame = -1;                     // -1: not stated
  std::string preset{};                      // "" = no preset expected
  std::vector<std::string> left{}, right{};  // leading labels of each foot
  int events = -1;
  int force_plates = -1;
  std::string up{};  // "" = not checked
};

// c3d.org's Sample01/02/08: foot triads (DIST/LAT FOOT, INSTEP, PROX LAT FOOT), found by the label
// rule since no preset names them.
const std::vector<std::string> kLeftTriad = {"LFT1", "LFT2", "LFT3"};
const std::vector<std::string> kRightTriad = {"RFT1", "RFT2", "RFT3"};

const std::map<std::string, Expected>& expected_files() {
  static const std::map<std::string, Expected> e{
      {"btkdata-c3d/sub_labels.c3d",
       {"c3d",
        "dec",
        60,
        333,
        1,
        "vicon-pig",
        {"Matt:LTOE", "Matt:LANK"},
        {"Matt:RTOE", "Matt:RANK"},
        8,
        2}},
      {"btkdata-c3d/FunctionalWalk.c3d",
       {"c3d",
        "intel",
        120,
        438,
        480,
        "vicon-pig",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        11,
        3}},
      {"btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d",
       {"c3d",
        "intel",
        100,
        315,
        148,
        "vicon-pig",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        12,
        2}},
      {"opensim-core-gait/walking2.c3d",
       {"c3d",
        "intel",
        250,
        1249,
        -1,
        "isb",
        {"LCAL", "LMT1", "LMT2", "LMMAL", "LLMAL"},
        {"RCAL", "RMT1", "RMT2", "RMMAL", "RLMAL"},
        0,
        2}},
      {"opensim-core-gait/subject01_walk1.trc",
       {"trc",
        "",
        60,
        151,
        1,
        "opensim-gait2354",
        {"L.Heel", "L.Toe.Tip", "L.Toe.Lat", "L.Toe.Med", "L.Midfoot.Sup", "L.Midfoot.Lat"},
        {"R.Heel", "R.Toe.Tip", "R.Toe.Lat", "R.Toe.Med", "R.Midfoot.Sup", "R.Midfoot.Lat"}}},
      {"opensim-core-gait/subject01_walk1_grf.mot", {"mot", "", 600, 1501, -1, ""}},
      {"c3d-org-samples/Sample01_Eb015pi.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample01_Eb015pr.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample01_Eb015vi.c3d",
       {"c3d", "dec", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample01_Eb015vr.c3d",
       {"c3d", "dec", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample02_pc_int.c3d",
       {"c3d", "intel", 50, 89, 1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample02_pc_real.c3d",
       {"c3d", "intel", 50, 89, 1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample02_dec_int.c3d",
       {"c3d", "dec", 50, 89, 1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample02_dec_real.c3d",
       {"c3d", "dec", 50, 89, 1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample08_TESTAPI.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample08_TESTBPI.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample08_TESTCPI.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"c3d-org-samples/Sample08_TESTDPI.c3d",
       {"c3d", "intel", 50, 450, -1, "labels", kLeftTriad, kRightTriad}},
      {"100style-transitions/Neutral_TR1.bvh",
       {"bvh",
        "",
        60,
        1200,
        -1,
        "bvh-skeleton",
        {"LeftAnkle", "LeftToe"},
        {"RightAnkle", "RightToe"}}},
      {"cmu-stepping/131_02.bvh",
       {"bvh",
        "",
        120,
        1247,
        -1,
        "bvh-skeleton",
        {"LeftAnkle", "LeftToe"},
        {"RightAnkle", "RightToe"}}},
      {"cmu-stepping/131_03.bvh",
       {"bvh",
        "",
        120,
        1102,
        -1,
        "bvh-skeleton",
        {"LeftAnkle", "LeftToe"},
        {"RightAnkle", "RightToe"}}},
      // c3d-vendor-corpus: processor, rate, frames (first..last), plates and events from its
      // SOURCE.md; the marker set is the rule its labels call for (Helen Hayes' MAC and
      // Codamotion names, BTS' CAMARC landmarks, ISB/French abbreviations through the label
      // rule, labels that say nothing through the position rule).
      {"c3d-vendor-corpus/sample01_Eb015si.c3d",
       {"c3d", "mips", 50, 450, 1, "labels", kLeftTriad, kRightTriad, 3, 2}},
      {"c3d-vendor-corpus/sample01_Eb015sr.c3d",
       {"c3d", "mips", 50, 450, 1, "labels", kLeftTriad, kRightTriad, 3, 2}},
      {"c3d-vendor-corpus/sample06_MACsample.c3d",
       {"c3d", "mips", 60, 180, 1, "helen-hayes", {"LHEE", "LTOE"}, {"RHEE", "RTOE"}, 0, 0}},
      {"c3d-vendor-corpus/sample10_TYPE-2.C3D",
       {"c3d", "dec", 60, 199, 1, "position", {}, {}, 0, 1}},
      {"c3d-vendor-corpus/sample10_TYPE-4.C3D",
       {"c3d", "dec", 60, 199, 1, "position", {}, {}, 0, 1}},
      {"c3d-vendor-corpus/sample10_type-2a.c3d",
       {"c3d",
        "dec",
        60,
        360,
        1,
        "helen-hayes",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        0,
        2}},
      {"c3d-vendor-corpus/sample10_type-4a.c3d",
       {"c3d",
        "dec",
        60,
        360,
        1,
        "helen-hayes",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        0,
        2}},
      // POINT:FRAMES 500, header range and data 499.
      {"c3d-vendor-corpus/sample13_Dance.c3d", {"c3d", "intel", 65.053, 499, 1, "", {}, {}, 0, 0}},
      {"c3d-vendor-corpus/sample15_FP1.C3D", {"c3d", "intel", 60, 480, 1, "", {}, {}, 4, 1}},
      {"c3d-vendor-corpus/sample18_bad_parameter_section.c3d",
       {"c3d", "intel", 120, 332, 1, "position", {}, {}, 7, 2}},
      {"c3d-vendor-corpus/sample20_phasespace_sample.c3d",
       {"c3d", "intel", 30, 701, 1, "", {}, {}, 0, 0}},
      // Only the right leg is marked: no set has two feet.
      {"c3d-vendor-corpus/sample21_sample21.c3d", {"c3d", "dec", 60, 574, 1, "", {}, {}, 0, 2}},
      {"c3d-vendor-corpus/sample22_BKINtechnologies.c3d",
       {"c3d", "intel", 1000, 5065, 1, "", {}, {}, 0, 0}},
      // No POINT:Y_SCREEN, Y up (the markers' spread says so).
      {"c3d-vendor-corpus/sample28_dynamic.C3D",
       {"c3d",
        "intel",
        100,
        296,
        1,
        "camarc",
        {"l met", "l mall"},
        {"r met", "r mall"},
        0,
        1,
        "y"}},
      {"c3d-vendor-corpus/sample28_type1.C3D",
       {"c3d", "intel", 100, 296, 1, "camarc", {"LMET", "LMALL"}, {"RMET", "RMALL"}, 0, 1, "y"}},
      {"c3d-vendor-corpus/others_1123x01EMG.c3d",
       {"c3d", "intel", 1000, 4564, 1, "", {}, {}, 0, 0}},
      {"c3d-vendor-corpus/others_ADemo1_rewrite_c3d_pc_float.c3d",
       {"c3d",
        "intel",
        200,
        512,
        1,
        "helen-hayes",
        {"L.Heel", "L.Toe", "L.Ankle"},
        {"R.Heel", "R.Toe", "R.Ankle"},
        0,
        1,
        "z"}},
      {"c3d-vendor-corpus/others_ADemo1_rewrite_c3d_pc_integer.c3d",
       {"c3d",
        "intel",
        200,
        512,
        1,
        "helen-hayes",
        {"L.Heel", "L.Toe", "L.Ankle"},
        {"R.Heel", "R.Toe", "R.Ankle"},
        0,
        1,
        "z"}},
      {"c3d-vendor-corpus/others_Analysis.c3d", {"c3d", "dec", 100, 101, 1, "", {}, {}, 6, 0}},
      {"c3d-vendor-corpus/others_FunctionalStatic.c3d",
       {"c3d",
        "dec",
        120,
        655,
        16,
        "vicon-pig",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        0,
        3}},
      {"c3d-vendor-corpus/others_Gait.c3d",
       {"c3d",
        "dec",
        100,
        487,
        1,
        "helen-hayes",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        0,
        2}},
      {"c3d-vendor-corpus/others_MyCube.c3d", {"c3d", "intel", 50, 1, 1, "", {}, {}, 0, 0}},
      // ISB-style abbreviations (CAL, HAL, MM/ML, MT1/MT5; French EAS/EPS for the iliac spines).
      {"c3d-vendor-corpus/others_Res16bits.c3d",
       {"c3d", "intel", 100, 100, 1, "labels", {"LCAL", "LHAL"}, {"RCAL", "RHAL"}, 0, 6}},
      {"c3d-vendor-corpus/others_badParameterOffset.c3d",
       {"c3d", "intel", 250, 111, 1, "", {}, {}, 0, 0}},
      {"c3d-vendor-corpus/others_parameterOverflow.c3d",
       {"c3d",
        "dec",
        100,
        101,
        1,
        "vicon-pig",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        6,
        3}},
      {"c3d-vendor-corpus/PiG_Calibration-FlatFoot-One.c3d",
       {"c3d",
        "intel",
        100,
        1,
        140,
        "vicon-pig",
        {"LHEE", "LTOE", "LANK"},
        {"RHEE", "RTOE", "RANK"},
        0,
        2}},
      // opensim-trc-corpus (its SOURCE.md): rows as the files hold them, whatever NumFrames says.
      {"opensim-trc-corpus/subject01_synthetic_marker_data.trc",
       {"trc",
        "",
        60,
        73,
        1,
        "opensim-gait2354",
        {"L.Heel", "L.Toe.Tip"},
        {"R.Heel", "R.Toe.Tip"}}},
      {"opensim-trc-corpus/constraintTest.trc",
       {"trc",
        "",
        200,
        2105,
        1,
        "opensim-gait2392",
        {"L.Heel", "L.Ankle", "L.MT1", "L.MT5"},
        {"R.Heel", "R.Ankle", "R.MT1", "R.MT5"}}},
      {"opensim-trc-corpus/abdbonepin.trc", {"trc", "", 100, 1991, 0, ""}},
      {"opensim-trc-corpus/init100.trc",
       {"trc",
        "",
        120,
        120,
        101,
        "helen-hayes",
        {"L.Heel", "L.Toe", "L.Ankle"},
        {"R.Heel", "R.Toe", "R.Ankle"}}},
      {"opensim-trc-corpus/dataWithEformat.trc", {"trc", "", 119.88012, 5, 1, ""}},
      {"opensim-trc-corpus/dataWithNaNsOfDifferentCases.trc", {"trc", "", 250, 5, 1, ""}},
      {"opensim-trc-corpus/exampleFormat.trc", {"trc", "", 100, 5, 1, ""}},
      {"opensim-trc-corpus/futureOrientationInverseKinematics.trc", {"trc", "", 60, 1202, 1, ""}},
      {"opensim-trc-corpus/runningModel_GRF_data.mot",
       {"mot", "", 1000, 691, -1, "", {}, {}, -1, 2}},
      {"opensim-trc-corpus/leg69_stance_grf.mot", {"mot", "", 600, 601, -1, "", {}, {}, -1, 2}},
  };
  return e;
}

// Files SOURCE.md calls broken beyond repair: refused, with this in the reason.
const std::map<std::string, std::string>& refused_files() {
  static const std::map<std::string, std::string> r{
      {"c3d-vendor-corpus/others_Empty.c3d", "file has 0 bytes"},
  };
  return r;
}

// Bandai Namco BVH files: frames per file from SOURCE.md, 30 Hz, Foot_L/Toes_L.
const std::map<std::string, long>& bandai_frames() {
  static const std::map<std::string, long> f{
      {"dataset-2_walk-turn-left_normal_001.bvh", 102},
      {"dataset-2_walk-turn-right_normal_001.bvh", 100},
      {"dataset-1_walk-left_normal_001.bvh", 135},
      {"dataset-1_walk-right_normal_001.bvh", 135},
      {"dataset-1_walk-back_normal_001.bvh", 31},
      {"dataset-1_walk_normal_001.bvh", 195},
  };
  return f;
}

void expect_leading(const json& feet, const std::vector<std::string>& want, const std::string& f) {
  const auto got = labels(feet);
  ASSERT_GE(got.size(), want.size()) << f;
  EXPECT_EQ(std::vector<std::string>(got.begin(), got.begin() + want.size()), want) << f;
}

void check_known(const std::string& path, const std::string& rel, const json& r) {
  const auto& known = expected_files();
  const auto it = known.find(rel);
  if (it != known.end()) {
    const Expected& e = it->second;
    EXPECT_EQ(r["format"], e.format) << rel;
    if (e.processor.empty()) {
      EXPECT_TRUE(r["processor"].is_null()) << rel;
    } else {
      EXPECT_EQ(r["processor"], e.processor) << rel;
    }
    // The MOT rate comes from a time column rounded to 4 decimals: within 1 %.
    EXPECT_NEAR(r["rate_hz"].get<double>(), e.rate_hz,
                e.rate_hz * (e.format == "mot" ? 0.01 : 1e-3))
        << rel;
    EXPECT_EQ(r["frames"].get<long>(), e.frames) << rel;
    if (e.first_frame >= 0) {
      EXPECT_EQ(r["first_frame"].get<long>(), e.first_frame) << rel;
    }
    if (e.preset.empty()) {
      EXPECT_TRUE(r["preset"].is_null()) << rel << " matched " << r["preset"];
    } else {
      EXPECT_EQ(r["preset"], e.preset) << rel;
      expect_leading(r["feet"]["left"], e.left, rel);
      expect_leading(r["feet"]["right"], e.right, rel);
    }
    if (e.events >= 0) {
      EXPECT_EQ(r["events"].size(), static_cast<std::size_t>(e.events)) << rel;
    }
    if (e.force_plates >= 0) {
      EXPECT_EQ(r["force_plates"].get<int>(), e.force_plates) << rel;
    }
    if (!e.up.empty()) {
      EXPECT_EQ(r["up"], e.up) << rel;
    }
    return;
  }
  const std::string name = fs::path(rel).filename().string();
  if (rel.rfind("bandai-namco-motion-nc/", 0) == 0) {
    EXPECT_EQ(r["format"], "bvh") << rel;
    EXPECT_NEAR(r["rate_hz"].get<double>(), 30.0, 0.01) << rel;
    ASSERT_TRUE(bandai_frames().count(name)) << rel;
    EXPECT_EQ(r["frames"].get<long>(), bandai_frames().at(name)) << rel;
    EXPECT_EQ(r["preset"], "bvh-skeleton") << rel;
    expect_leading(r["feet"]["left"], {"Foot_L", "Toes_L"}, rel);
    expect_leading(r["feet"]["right"], {"Foot_R", "Toes_R"}, rel);
    EXPECT_EQ(labels(r["pelvis"]), (std::vector<std::string>{"Hips", "UpperLeg_L", "UpperLeg_R"}))
        << rel;
    return;
  }
  if (rel.rfind("epfl-stepping-subject12/", 0) == 0) {
    EXPECT_EQ(r["format"], "c3d") << rel;
    EXPECT_EQ(r["processor"], "intel") << rel;
    EXPECT_EQ(r["rate_hz"].get<double>(), 480.0) << rel;
    if (name == "Body.c3d" || name == "Left.c3d" || name == "Right.c3d") {
      EXPECT_EQ(r["frames"].get<long>(), 1) << rel;  // one-frame calibration captures
      return;
    }
    // Trials: 19 markers M000..M018, the seed's layout, no foot gaps. SOURCE.md gives 1,100-2,000
    // frames, but the files hold 807-2,604 (POINT:FRAMES, read independently): check the count
    // against the header's first/last frame words instead.
    EXPECT_EQ(r["markers"].size(), 19u) << rel;
    EXPECT_EQ(r["frames"].get<long>(), intel_header_frames(path)) << rel;
    EXPECT_EQ(r["preset"], "phasespace-epfl") << rel;
    EXPECT_EQ(labels(r["feet"]["left"]), (std::vector<std::string>{"M000", "M001", "M002", "M003"}))
        << rel;
    EXPECT_EQ(labels(r["feet"]["right"]),
              (std::vector<std::string>{"M006", "M007", "M008", "M009"}))
        << rel;
    EXPECT_EQ(labels(r["pelvis"]), (std::vector<std::string>{"M012", "M013"})) << rel;
    EXPECT_EQ(r["feet_back"]["left"], "M003") << rel;
    EXPECT_EQ(r["feet_back"]["right"], "M009") << rel;
    for (const char* m : {"M000", "M001", "M002", "M003", "M006", "M007", "M008", "M009"}) {
      EXPECT_EQ(r["valid_percent"][m].get<double>(), 100.0) << rel << " " << m;
    }
    return;
  }
  ADD_FAILURE() << "no SOURCE.md facts recorded in this test for " << rel;
}

TEST(InspectCliTest, ReportsEveryCaptureInSharedData) {
  HOLOSTEP_SHARED_FILE(root, "btkdata-c3d/SOURCE.md");
  const std::string data = fs::path(root).parent_path().parent_path().string();
  const auto files = captures_under(data);
  ASSERT_GE(files.size(), 200u) << data;
  std::vector<std::string> args{"inspect", "--json"};
  args.insert(args.end(), files.begin(), files.end());
  const CliRun run = run_holostep(args, temp_dir("inspect_all"));
  // Exit status 1: a file was refused (others_Empty.c3d, 0 bytes), the others all read.
  EXPECT_EQ(run.status, refused_files().empty() ? 0 : 1) << run.err;
  const json reports = json::parse(run.out);
  ASSERT_TRUE(reports.is_array());
  ASSERT_EQ(reports.size(), files.size());
  int epfl_trials = 0;
  std::size_t refused = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const json& r = reports[i];
    const std::string rel = fs::relative(files[i], data).string();
    ASSERT_EQ(r["file"], files[i]);
    if (const auto it = refused_files().find(rel); it != refused_files().end()) {
      ASSERT_TRUE(r.contains("error")) << rel << " read, but SOURCE.md says it is broken";
      EXPECT_NE(r["error"].get<std::string>().find(it->second), std::string::npos) << r["error"];
      EXPECT_NE(r["error"].get<std::string>().find(files[i]), std::string::npos) << r["error"];
      ++refused;
      continue;
    }
    ASSERT_FALSE(r.contains("error")) << rel << ": " << r["error"];
    // Schema: every documented key is present.
    for (const char* key :
         {"format", "processor", "rate_hz", "frames", "first_frame", "duration_s", "markers",
          "preset", "feet", "pelvis", "valid_percent", "events", "force_plates", "warnings"}) {
      EXPECT_TRUE(r.contains(key)) << rel << " lacks " << key;
    }
    const double rate = r["rate_hz"].get<double>();
    const double frames = r["frames"].get<double>();
    EXPECT_GT(rate, 0.0) << rel;
    EXPECT_NEAR(r["duration_s"].get<double>(), (frames - 1) / rate, 1e-9) << rel;
    for (const auto& [label, pct] : r["valid_percent"].items()) {
      EXPECT_GE(pct.get<double>(), 0.0) << rel << " " << label;
      EXPECT_LE(pct.get<double>(), 100.0) << rel << " " << label;
    }
    check_known(files[i], rel, r);
    const std::string name = fs::path(rel).filename().string();
    if (rel.rfind("epfl-stepping-subject12/", 0) == 0 && name != "Body.c3d" &&
        r["preset"] == "phasespace-epfl") {
      ++epfl_trials;
    }
  }
  EXPECT_EQ(epfl_trials, 195);  // SOURCE.md: 195 trial captures
  EXPECT_EQ(refused, refused_files().size());
}

TEST(InspectCliTest, SubLabelsDropsEmptyHeelsWithAWarning) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/sub_labels.c3d");
  const CliRun run = run_holostep({"inspect", "--json", path}, temp_dir("inspect_sub"));
  ASSERT_EQ(run.status, 0) << run.err;
  const json r = json::parse(run.out).at(0);
  EXPECT_EQ(r["feet_back"]["left"], "Matt:LANK");
  EXPECT_EQ(r["marker_prefix"], "Matt:");
  std::string warnings;
  for (const auto& w : r["warnings"]) {
    warnings += w.get<std::string>() + "\n";
  }
  for (const char* m : {"Matt:LHEE", "Matt:RHEE", "Matt:LMAL", "Matt:RMAL"}) {
    EXPECT_NE(warnings.find(std::string(m) + ": valid in 0 of 333 frames"), std::string::npos)
        << warnings;
  }
  // SOURCE.md: RANK valid in 267/333 frames, LANK 226/333.
  EXPECT_NEAR(r["valid_percent"]["Matt:RANK"].get<double>(), 100.0 * 267 / 333, 0.01);
  EXPECT_NEAR(r["valid_percent"]["Matt:LANK"].get<double>(), 100.0 * 226 / 333, 0.01);
  // SOURCE.md events: 1.041 LFS ... 3.267 LFO, from frame 1.
  ASSERT_EQ(r["events"].size(), 8u);
  EXPECT_NEAR(r["events"][0]["time_s"].get<double>(), 1.041, 0.001);
  EXPECT_EQ(r["events"][0]["context"], "Left");
  EXPECT_EQ(r["events"][0]["label"], "Foot Strike");
}

TEST(InspectCliTest, CorruptFileIsReportedAndTheOthersStillPrint) {
  HOLOSTEP_SHARED_FILE(good1, "btkdata-c3d/sub_labels.c3d");
  HOLOSTEP_SHARED_FILE(good2, "btkdata-c3d/FunctionalWalk.c3d");
  const std::string dir = temp_dir("inspect_corrupt");
  // The first 2 KB of a real file: a valid header and parameters, no data.
  const std::string truncated = dir + "/truncated.c3d";
  {
    const std::string bytes = slurp(good1);
    std::ofstream(truncated, std::ios::binary).write(bytes.data(), 2048);
  }
  const std::string garbage = dir + "/garbage.c3d";
  std::ofstream(garbage, std::ios::binary) << std::string(1500, '\x7f');

  const CliRun run = run_holostep({"inspect", "--json", good1, truncated, garbage, good2}, dir);
  EXPECT_EQ(run.status, 1);
  const json reports = json::parse(run.out);
  ASSERT_EQ(reports.size(), 4u);
  EXPECT_FALSE(reports[0].contains("error"));
  EXPECT_EQ(reports[0]["frames"], 333);
  for (int i : {1, 2}) {
    ASSERT_TRUE(reports[i].contains("error")) << reports[i];
    const std::string msg = reports[i]["error"].get<std::string>();
    EXPECT_NE(msg.find(reports[i]["file"].get<std::string>()), std::string::npos) << msg;
    EXPECT_GT(msg.size(), reports[i]["file"].get<std::string>().size() + 5) << msg;
  }
  EXPECT_EQ(reports[1]["file"], truncated);
  EXPECT_EQ(reports[2]["file"], garbage);
  EXPECT_FALSE(reports[3].contains("error"));
  EXPECT_EQ(reports[3]["frames"], 438);

  // Text mode: one stderr line per bad file, the good files on stdout.
  const CliRun text = run_holostep({"inspect", good1, garbage, good2}, dir);
  EXPECT_EQ(text.status, 1);
  EXPECT_NE(text.err.find(garbage), std::string::npos) << text.err;
  EXPECT_EQ(std::count(text.err.begin(), text.err.end(), '\n'), 1) << text.err;
  EXPECT_NE(text.out.find(good1), std::string::npos);
  EXPECT_NE(text.out.find(good2), std::string::npos);
  EXPECT_NE(text.out.find("vicon-pig"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find(garbage), std::string::npos);
}

TEST(InspectCliTest, TextReportNamesFootMarkersAndValidity) {
  HOLOSTEP_SHARED_FILE(path, "btkdata-c3d/FunctionalWalk.c3d");
  const CliRun run = run_holostep({"inspect", path}, temp_dir("inspect_text"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("120 Hz, 438 frames from frame 480"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("LHEE (back) 100.0%, LTOE 100.0%, LANK 100.0%"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("force plates  3"), std::string::npos) << run.out;
}

TEST(InspectCliTest, ExplicitMarkerSetOverridesAutoAndFailsWhenItDoesNotFit) {
  HOLOSTEP_SHARED_FILE(epfl, "epfl-stepping-subject12/20.c3d");
  HOLOSTEP_SHARED_FILE(walk, "btkdata-c3d/FunctionalWalk.c3d");
  const std::string dir = temp_dir("inspect_markers");
  const CliRun run = run_holostep({"inspect", "--json", "--markers", "vicon-pig", walk, epfl}, dir);
  EXPECT_EQ(run.status, 1);
  const json reports = json::parse(run.out);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0]["preset"], "vicon-pig");
  EXPECT_FALSE(reports[0].contains("error"));
  ASSERT_TRUE(reports[1].contains("error"));
  EXPECT_NE(reports[1]["error"].get<std::string>().find("left foot has 0 usable marker(s)"),
            std::string::npos)
      << reports[1]["error"];
  EXPECT_EQ(reports[1]["frames"].get<long>() > 0, true);  // the file itself was read

  // A marker-set JSON file: its own name, its labels.
  const std::string set = dir + "/front_only.json";
  std::ofstream(set) << R"({"schema": "holostep.markerset/1", "name": "front-only",
      "left_foot": ["M000", "M001", "M002"], "right_foot": ["M006", "M007", "M008"],
      "pelvis": ["M012"]})";
  const CliRun custom = run_holostep({"inspect", "--json", "--markers", set, epfl}, dir);
  ASSERT_EQ(custom.status, 0) << custom.err;
  const json r = json::parse(custom.out).at(0);
  EXPECT_EQ(r["preset"], "front-only");
  EXPECT_EQ(labels(r["feet"]["left"]), (std::vector<std::string>{"M000", "M001", "M002"}));
  EXPECT_TRUE(r["feet_back"]["left"].is_null());

  // A broken one is reported once, naming the file and the place.
  const std::string bad = dir + "/broken.json";
  std::ofstream(bad) << "{\"schema\": \"holostep.markerset/1\",\n \"left_foot\": [\"M000\",]}";
  const CliRun broken = run_holostep({"inspect", "--markers", bad, epfl}, dir);
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find(bad + ": line 2"), std::string::npos) << broken.err;
  EXPECT_TRUE(broken.out.empty()) << broken.out;

  const CliRun unknown = run_holostep({"inspect", "--markers", "vicon", epfl}, dir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown marker set"), std::string::npos) << unknown.err;
}

// Which rule found each segment, in JSON (segment_rules) and text ("rule" lines): a preset, the
// label rule with the tokens it read, or the position rule.
TEST(InspectCliTest, SaysWhichRuleFoundEachSegment) {
  HOLOSTEP_SHARED_FILE(walk, "btkdata-c3d/FunctionalWalk.c3d");
  HOLOSTEP_SHARED_FILE(bts, "c3d-vendor-corpus/sample28_dynamic.C3D");
  HOLOSTEP_SHARED_FILE(isb, "c3d-vendor-corpus/others_Res16bits.c3d");
  HOLOSTEP_SHARED_FILE(anonymous, "c3d-vendor-corpus/sample18_bad_parameter_section.c3d");
  const std::string dir = temp_dir("inspect_rules");
  const CliRun run = run_holostep({"inspect", "--json", walk, bts, isb, anonymous}, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const json reports = json::parse(run.out);
  ASSERT_EQ(reports.size(), 4u);
  const auto rules = [&](std::size_t i) { return reports[i]["segment_rules"]; };
  EXPECT_EQ(rules(0)["left_foot"], "preset vicon-pig (LHEE, LTOE, LANK)");
  EXPECT_EQ(rules(1)["right_foot"], "preset camarc (r met, r mall)");
  EXPECT_EQ(rules(1)["pelvis"], "preset camarc (l asis, r asis, sacrum)");
  EXPECT_EQ(rules(2)["left_foot"].get<std::string>().rfind(
                "labels: side + landmark tokens (LCAL: l+cal, LHAL: l+hal, LMM: l+mm, LML: l+ml, "
                "LMT1: l+mt, LMT5: l+mt)",
                0),
            0u)
      << rules(2);
  EXPECT_EQ(rules(2)["pelvis"],
            "labels: pelvis landmark tokens (REAS: r+eas, LEAS: l+eas, REPS: "
            "r+eps, LEPS: l+eps)");
  EXPECT_EQ(rules(3)["left_foot"].get<std::string>().rfind("position: the lowest markers", 0), 0u)
      << rules(3);
  EXPECT_EQ(rules(3)["pelvis"].get<std::string>().rfind("position: the lowest group", 0), 0u)
      << rules(3);

  const CliRun text = run_holostep({"inspect", anonymous}, dir);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("  marker set    position\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  rule          left foot: position: the lowest markers"),
            std::string::npos)
      << text.out;

  // One rule alone, by name: the label rule finds nothing in sample18's P1..P45.
  const CliRun labels = run_holostep({"inspect", "--json", "--markers", "labels", anonymous}, dir);
  EXPECT_EQ(labels.status, 1);
  const json r = json::parse(labels.out).at(0);
  ASSERT_TRUE(r.contains("error"));
  EXPECT_NE(r["error"].get<std::string>().find("label rule: left foot has 0 marker(s)"),
            std::string::npos)
      << r["error"];
}

TEST(InspectCliTest, UnknownExtensionIsAFileError) {
  const std::string dir = temp_dir("inspect_ext");
  const std::string odd = dir + "/take.xyz";
  std::ofstream(odd) << "1 2 3\n";
  const CliRun run = run_holostep({"inspect", "--json", odd}, dir);
  EXPECT_EQ(run.status, 1);
  const json r = json::parse(run.out).at(0);
  EXPECT_EQ(r["file"], odd);
  EXPECT_NE(r["error"].get<std::string>().find("unknown capture format"), std::string::npos);
}

}  // namespace
}  // namespace holostep::test
