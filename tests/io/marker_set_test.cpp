// Marker-set presets and matching, on hand-built captures whose labels copy the real files'.
#include "analysis/io/marker_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "tests/support/shared_data.h"

namespace holostep::io {
namespace {

constexpr std::size_t kFrames = 10;

// A capture with one trajectory per label; labels in `empty` are NaN in every frame.
Capture make_capture(const std::vector<std::string>& labels,
                     const std::set<std::string>& empty = {}) {
  Capture c;
  c.source_path = "hand_built.c3d";
  c.format = "c3d";
  c.rate_hz = 100.0;
  c.frames = kFrames;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Trajectory t;
    t.label = labels[i];
    t.xyz.resize(3 * kFrames);
    for (std::size_t f = 0; f < kFrames; ++f) {
      for (std::size_t k = 0; k < 3; ++k) {
        t.xyz[3 * f + k] = empty.count(labels[i]) != 0 ? std::numeric_limits<float>::quiet_NaN()
                                                       : static_cast<float>(i + 0.01 * f + k);
      }
    }
    c.markers.push_back(std::move(t));
  }
  return c;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == ' ') {
      if (!cur.empty()) {
        out.push_back(cur);
      }
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) {
    out.push_back(cur);
  }
  return out;
}

std::string label_at(const Capture& c, int idx) { return idx < 0 ? "" : c.markers[idx].label; }

// Marker labels of the real captures in ../shared/data (read from their POINT:LABELS / headers).
const char* kEpflLabels =
    "M000 M001 M002 M003 M004 M005 M006 M007 M008 M009 M010 M011 M012 M013 M014 M015 M016 M017 "
    "M018";
const char* kFunctionalWalkLabels =
    "LFHD RFHD LBHD RBHD C7 T10 CLAV STRN LBAK RBAK LSHO LUPA LELB SACR LASI RASI LPSI RPSI LTHI "
    "LKNE LKNEin LTIB LANK LANKin LHEE LTOE RTHI RKNE RKNEin RTIB RANK RANKin RHEE RTOE "
    "LeftHipCenter RightHipCenter PELO PELP LFOO LTOO";
const char* kSubLabels =
    "Matt:C7 Matt:RCLA Matt:LCLA Matt:SACR Matt:RASI Matt:LASI Matt:RTHI Matt:RKAX Matt:RTIB "
    "Matt:RANK Matt:RMAL Matt:RHEE Matt:RTOE Matt:LTHI Matt:LKAX Matt:LTIB Matt:LANK Matt:LMAL "
    "Matt:LHEE Matt:LTOE N RS LS H R B RF RH";
const char* kGait2354Labels =
    "R.ASIS L.ASIS V.Sacral R.Thigh.Upper R.Shank.Upper R.Heel R.Midfoot.Sup R.Midfoot.Lat "
    "R.Toe.Tip L.Heel L.Midfoot.Sup L.Midfoot.Lat L.Toe.Tip Sternum R.Toe.Lat R.Toe.Med L.Toe.Lat "
    "L.Toe.Med R.Temple L.Temple Top.Head";
const char* kWalking2Labels =
    "RTH1 RFHD RTH3 LTH2 LTH3 LTB1 LTB2 LPSI LTH1 RBHD LFHD RPSI T10 LMT2 LBHD C7 RTB1 RTB2 RMT2 "
    "RTB3 LTB3 RMT1 RASI RTH2 LASI LMT1 RCAL STRN CLAV LCAL RLFC RMFC LLFC LMFC RMMAL RLMAL LMMAL "
    "LLMAL LAJC LHJC LKJC RAJC RHJC RKJC";

TEST(MarkerSetTest, PresetNamesAreUniqueAndFindable) {
  std::set<std::string> names;
  for (const auto& p : marker_presets()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_EQ(find_marker_preset(p.name), &p);
    EXPECT_GE(p.left_foot.size(), kMinFootMarkers) << p.name;
    EXPECT_GE(p.right_foot.size(), kMinFootMarkers) << p.name;
    EXPECT_GE(p.pelvis.size(), kMinPelvisMarkers) << p.name;
  }
  for (const char* expected :
       {"phasespace-epfl", "vicon-pig", "opensim-gait2354", "isb", "bvh-skeleton"}) {
    EXPECT_NE(find_marker_preset(expected), nullptr) << expected;
  }
  EXPECT_EQ(find_marker_preset("no-such-preset"), nullptr);
}

TEST(MarkerSetTest, DetectsPhasespaceEpflWithBackMarkers) {
  const Capture c = make_capture(split(kEpflLabels));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "phasespace-epfl");
  EXPECT_EQ(marker_labels(c, m->left_foot),
            (std::vector<std::string>{"M000", "M001", "M002", "M003"}));
  EXPECT_EQ(marker_labels(c, m->right_foot),
            (std::vector<std::string>{"M006", "M007", "M008", "M009"}));
  EXPECT_EQ(marker_labels(c, m->pelvis), (std::vector<std::string>{"M012", "M013"}));
  EXPECT_EQ(marker_labels(c, m->head), (std::vector<std::string>{"M016", "M017", "M018"}));
  EXPECT_EQ(label_at(c, m->left_back), "M003");
  EXPECT_EQ(label_at(c, m->right_back), "M009");
  EXPECT_EQ(m->matched, 13u);
  EXPECT_TRUE(m->prefix.empty());
  EXPECT_TRUE(m->warnings.empty());
}

TEST(MarkerSetTest, DetectsViconPlugInGait) {
  const Capture c = make_capture(split(kFunctionalWalkLabels));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "vicon-pig");
  EXPECT_EQ(marker_labels(c, m->left_foot), (std::vector<std::string>{"LHEE", "LTOE", "LANK"}));
  EXPECT_EQ(marker_labels(c, m->right_foot), (std::vector<std::string>{"RHEE", "RTOE", "RANK"}));
  EXPECT_EQ(marker_labels(c, m->pelvis),
            (std::vector<std::string>{"LASI", "RASI", "LPSI", "RPSI", "SACR"}));
  EXPECT_EQ(marker_labels(c, m->head), (std::vector<std::string>{"LFHD", "RFHD", "LBHD", "RBHD"}));
  EXPECT_EQ(label_at(c, m->left_back), "LHEE");
  EXPECT_EQ(label_at(c, m->right_back), "RHEE");
}

TEST(MarkerSetTest, DetectsOpenSimGait2354) {
  const Capture c = make_capture(split(kGait2354Labels));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "opensim-gait2354");
  EXPECT_EQ(marker_labels(c, m->left_foot),
            (std::vector<std::string>{"L.Heel", "L.Toe.Tip", "L.Toe.Lat", "L.Toe.Med",
                                      "L.Midfoot.Sup", "L.Midfoot.Lat"}));
  EXPECT_EQ(marker_labels(c, m->pelvis),
            (std::vector<std::string>{"R.ASIS", "L.ASIS", "V.Sacral"}));
  EXPECT_EQ(label_at(c, m->right_back), "R.Heel");
  EXPECT_EQ(m->head.size(), 3u);
}

TEST(MarkerSetTest, DetectsIsbOnWalking2Labels) {
  const Capture c = make_capture(split(kWalking2Labels));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "isb");
  EXPECT_EQ(marker_labels(c, m->left_foot),
            (std::vector<std::string>{"LCAL", "LMT1", "LMT2", "LMMAL", "LLMAL"}));
  EXPECT_EQ(marker_labels(c, m->right_foot),
            (std::vector<std::string>{"RCAL", "RMT1", "RMT2", "RMMAL", "RLMAL"}));
  EXPECT_EQ(marker_labels(c, m->pelvis),
            (std::vector<std::string>{"LASI", "RASI", "LPSI", "RPSI"}));
  EXPECT_EQ(label_at(c, m->left_back), "LCAL");
}

TEST(MarkerSetTest, DetectsBvhSkeletonNamingVariants) {
  struct Case {
    const char* labels;
    std::vector<std::string> left, right;
    std::vector<std::string> pelvis;  // root, then the hip joints that give it a heading
    const char* prefix;
  };
  const std::vector<Case> cases{
      // CMU (bvh11) and 100STYLE
      {"Hips LHipJoint LeftHip LeftKnee LeftAnkle LeftToe RHipJoint RightHip RightKnee RightAnkle "
       "RightToe Chest Neck Head",
       {"LeftAnkle", "LeftToe"},
       {"RightAnkle", "RightToe"},
       {"Hips", "LeftHip", "RightHip"},
       ""},
      // Mixamo: rig prefix stripped
      {"mixamorig:Hips mixamorig:Spine mixamorig:Head mixamorig:LeftUpLeg mixamorig:LeftLeg "
       "mixamorig:LeftFoot mixamorig:LeftToeBase mixamorig:RightUpLeg mixamorig:RightLeg "
       "mixamorig:RightFoot mixamorig:RightToeBase",
       {"mixamorig:LeftFoot", "mixamorig:LeftToeBase"},
       {"mixamorig:RightFoot", "mixamorig:RightToeBase"},
       {"mixamorig:Hips", "mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"},
       "mixamorig:"},
      // Bandai Namco
      {"joint_Root Hips Spine Chest Neck Head UpperLeg_L LowerLeg_L Foot_L Toes_L UpperLeg_R "
       "LowerLeg_R Foot_R Toes_R",
       {"Foot_L", "Toes_L"},
       {"Foot_R", "Toes_R"},
       {"Hips", "UpperLeg_L", "UpperLeg_R"},
       ""},
      // Blender, lower case
      {"pelvis spine head thigh.L shin.L foot.L toe.L thigh.R shin.R foot.R toe.R",
       {"foot.L", "toe.L"},
       {"foot.R", "toe.R"},
       {"pelvis", "thigh.L", "thigh.R"},
       ""},
  };
  for (const auto& tc : cases) {
    const Capture c = make_capture(split(tc.labels));
    auto m = match_marker_set(c);
    ASSERT_TRUE(m) << tc.labels << ": " << m.error().message();
    EXPECT_EQ(m->preset, "bvh-skeleton") << tc.labels;
    EXPECT_EQ(marker_labels(c, m->left_foot), tc.left) << tc.labels;
    EXPECT_EQ(marker_labels(c, m->right_foot), tc.right) << tc.labels;
    EXPECT_EQ(marker_labels(c, m->pelvis), tc.pelvis) << tc.labels;
    EXPECT_EQ(label_at(c, m->left_back), tc.left[0]) << tc.labels;
    EXPECT_EQ(m->prefix, tc.prefix) << tc.labels;
    EXPECT_EQ(m->head.size(), 1u) << tc.labels;
  }
}

TEST(MarkerSetTest, SkeletonFootTakesTheToeEndSite) {
  Capture c =
      make_capture(split("Hips LeftAnkle LeftToe LeftToe_End RightAnkle RightToe "
                         "RightToe_End Head Head_End"));
  Skeleton sk;
  sk.joint_names = {"Hips",     "LeftAnkle",    "LeftToe", "LeftToe_End", "RightAnkle",
                    "RightToe", "RightToe_End", "Head",    "Head_End"};
  sk.parents = {-1, 0, 1, 2, 0, 4, 5, 0, 7};
  sk.end_sites = {"LeftToe_End", "RightToe_End", "Head_End"};
  c.skeleton = sk;
  auto m = match_marker_set(c, "bvh-skeleton");
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(marker_labels(c, m->left_foot),
            (std::vector<std::string>{"LeftAnkle", "LeftToe", "LeftToe_End"}));
  EXPECT_EQ(marker_labels(c, m->right_foot),
            (std::vector<std::string>{"RightAnkle", "RightToe", "RightToe_End"}));
  EXPECT_EQ(marker_labels(c, m->head), (std::vector<std::string>{"Head", "Head_End"}));
}

TEST(MarkerSetTest, StripsSubjectPrefixAndDropsMarkersValidInNoFrame) {
  // sub_labels.c3d: Matt:LHEE/RHEE/LMAL/RMAL are valid in 0 frames, so the feet come from TOE and
  // ANK, and the ankle becomes the back marker.
  const Capture c =
      make_capture(split(kSubLabels), {"Matt:LHEE", "Matt:RHEE", "Matt:LMAL", "Matt:RMAL"});
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "vicon-pig");
  EXPECT_EQ(m->prefix, "Matt:");
  EXPECT_EQ(marker_labels(c, m->left_foot), (std::vector<std::string>{"Matt:LTOE", "Matt:LANK"}));
  EXPECT_EQ(marker_labels(c, m->right_foot), (std::vector<std::string>{"Matt:RTOE", "Matt:RANK"}));
  EXPECT_EQ(marker_labels(c, m->pelvis),
            (std::vector<std::string>{"Matt:LASI", "Matt:RASI", "Matt:SACR"}));
  EXPECT_EQ(label_at(c, m->left_back), "Matt:LANK");
  EXPECT_EQ(label_at(c, m->right_back), "Matt:RANK");
  ASSERT_EQ(m->warnings.size(), 4u);
  std::string all;
  for (const auto& w : m->warnings) {
    all += w + "\n";
  }
  for (const char* dropped : {"Matt:LHEE", "Matt:RHEE", "Matt:LMAL", "Matt:RMAL"}) {
    EXPECT_NE(all.find(std::string(dropped) + ": valid in 0 of 10 frames"), std::string::npos)
        << all;
  }
}

TEST(MarkerSetTest, MatchingIgnoresCase) {
  const Capture c = make_capture(split("lhee ltoe rhee rtoe lasi"));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "vicon-pig");
  EXPECT_EQ(marker_labels(c, m->left_foot), (std::vector<std::string>{"lhee", "ltoe"}));
}

TEST(MarkerSetTest, AutoPrefersThePresetMatchingMostMarkers) {
  // Both vicon-pig (2 + 2 + 1) and isb (3 + 3 + 1, sharing LASI) fit; isb finds more.
  const Capture c = make_capture(split("LHEE LTOE RHEE RTOE LASI LCAL LMT2 LLMAL RCAL RMT2 RLMAL"));
  auto m = match_marker_set(c);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "isb");
  EXPECT_EQ(m->matched, 7u);
  // The explicit choice overrides the score.
  auto forced = match_marker_set(c, "vicon-pig");
  ASSERT_TRUE(forced) << forced.error().message();
  EXPECT_EQ(forced->preset, "vicon-pig");
  EXPECT_EQ(forced->matched, 5u);
}

TEST(MarkerSetTest, FootWithOneValidMarkerIsAnErrorNamingTheFoot) {
  const Capture c = make_capture(split("LHEE LTOE RHEE RTOE LASI"), {"LTOE"});
  auto m = match_marker_set(c, "vicon-pig");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().file, "hand_built.c3d");
  const std::string msg = m.error().message();
  EXPECT_NE(msg.find("left foot has 1 usable marker(s) (LHEE), needs 2"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("right foot"), std::string::npos) << msg;
}

TEST(MarkerSetTest, MissingPelvisIsAnError) {
  const Capture c = make_capture(split("LHEE LTOE RHEE RTOE"));
  auto m = match_marker_set(c, "vicon-pig");
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().reason.find("pelvis has 0 usable marker(s) (none), needs 1"),
            std::string::npos)
      << m.error().message();
}

TEST(MarkerSetTest, AutoWithNoFittingPresetNamesFileAndCloseCandidates) {
  // Calibration captures such as epfl Left.c3d hold one foot only.
  const Capture c = make_capture(split("M000 M001 M002 M003"));
  auto m = match_marker_set(c);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().file, "hand_built.c3d");
  EXPECT_NE(m.error().reason.find("no marker-set preset fits"), std::string::npos);
  EXPECT_NE(m.error().reason.find("phasespace-epfl: right foot has 0"), std::string::npos)
      << m.error().reason;
  // Presets that found nothing are not listed.
  EXPECT_EQ(m.error().reason.find("opensim-gait2354:"), std::string::npos) << m.error().reason;
}

TEST(MarkerSetTest, UnknownPresetNameIsAnError) {
  const Capture c = make_capture(split(kEpflLabels));
  auto m = match_marker_set(c, "vicon");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().file, "vicon");
  EXPECT_NE(m.error().reason.find("unknown marker set"), std::string::npos);
  EXPECT_NE(m.error().reason.find("phasespace-epfl"), std::string::npos);
}

const char* kGoodJson = R"({
  "schema": "holostep.markerset/1",
  "name": "my-lab",
  "left_foot": ["LTOE", "LANK", ["LHEE", "LMAL"]],
  "right_foot": ["RTOE", "RANK"],
  "pelvis": ["SACR"],
  "left_back": "LANK"
})";

TEST(MarkerSetJsonTest, GoodFileOverridesPresets) {
  const Capture c = make_capture(split(kFunctionalWalkLabels));
  auto set = parse_marker_set_json(kGoodJson, "my-lab.json");
  ASSERT_TRUE(set) << set.error().message();
  EXPECT_EQ(set->name, "my-lab");
  ASSERT_EQ(set->left_foot.size(), 3u);
  EXPECT_EQ(set->left_foot[2].labels, (std::vector<std::string>{"LHEE", "LMAL"}));
  auto m = apply_marker_set(c, *set);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "my-lab");
  EXPECT_EQ(marker_labels(c, m->left_foot), (std::vector<std::string>{"LTOE", "LANK", "LHEE"}));
  EXPECT_EQ(marker_labels(c, m->right_foot), (std::vector<std::string>{"RTOE", "RANK"}));
  EXPECT_EQ(marker_labels(c, m->pelvis), (std::vector<std::string>{"SACR"}));
  EXPECT_TRUE(m->head.empty());
  EXPECT_EQ(label_at(c, m->left_back), "LANK");
  EXPECT_EQ(m->right_back, -1);
}

TEST(MarkerSetJsonTest, LoadsFromFileThroughMatch) {
  const std::string dir = test::temp_dir("markerset");
  const std::string path = dir + "/my-lab.json";
  std::ofstream(path) << kGoodJson;
  // Prefixed captures match a bare-label file too.
  const Capture c =
      make_capture(split(kSubLabels), {"Matt:LHEE", "Matt:RHEE", "Matt:LMAL", "Matt:RMAL"});
  auto m = match_marker_set(c, path);
  ASSERT_TRUE(m) << m.error().message();
  EXPECT_EQ(m->preset, "my-lab");
  EXPECT_EQ(m->prefix, "Matt:");
  EXPECT_EQ(marker_labels(c, m->left_foot), (std::vector<std::string>{"Matt:LTOE", "Matt:LANK"}));
  // LHEE and its alternative LMAL exist but are empty: dropped with a warning, not an error.
  EXPECT_EQ(m->warnings.size(), 2u);
}

TEST(MarkerSetJsonTest, UnknownLabelNamesTheJsonFileAndTheLabel) {
  const Capture c = make_capture(split(kFunctionalWalkLabels));
  auto set = parse_marker_set_json(R"({"schema": "holostep.markerset/1",
    "left_foot": ["LTOE", "LHEX"], "right_foot": ["RTOE", "RANK"], "pelvis": ["SACR"]})",
                                   "typo.json");
  ASSERT_TRUE(set) << set.error().message();
  auto m = apply_marker_set(c, *set);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().file, "typo.json");
  EXPECT_EQ(m.error().where, "left_foot[1]");
  EXPECT_NE(m.error().reason.find("'LHEX' is not in hand_built.c3d"), std::string::npos)
      << m.error().message();
}

TEST(MarkerSetJsonTest, BadFilesGiveClearErrors) {
  struct Case {
    const char* text;
    const char* where;
    const char* reason_part;
  };
  const std::vector<Case> cases{
      {"{\n  \"schema\": \"holostep.markerset/1\",\n  \"left_foot\": [\"A\" \"B\"]\n}",
       "line 3, column 23", "invalid JSON"},
      {"[1, 2]", "", "top level must be a JSON object"},
      {R"({"left_foot": ["A", "B"], "right_foot": ["C", "D"], "pelvis": ["E"]})", "key \"schema\"",
       "holostep.markerset/1"},
      {R"({"schema": "holostep.markerset/2", "left_foot": ["A", "B"], "right_foot": ["C", "D"],
           "pelvis": ["E"]})",
       "key \"schema\"", "holostep.markerset/1"},
      {R"({"schema": "holostep.markerset/1", "left_fot": ["A", "B"]})", "key \"left_fot\"",
       "unknown key"},
      {R"({"schema": "holostep.markerset/1", "right_foot": ["C", "D"], "pelvis": ["E"]})",
       "key \"left_foot\"", "missing"},
      {R"({"schema": "holostep.markerset/1", "left_foot": ["A"], "right_foot": ["C", "D"],
           "pelvis": ["E"]})",
       "key \"left_foot\"", "lists 1 marker(s); at least 2"},
      {R"({"schema": "holostep.markerset/1", "left_foot": ["A", 3], "right_foot": ["C", "D"],
           "pelvis": ["E"]})",
       "left_foot[1]", "label string"},
      {R"({"schema": "holostep.markerset/1", "left_foot": ["A", "B"], "right_foot": ["C", "D"],
           "pelvis": []})",
       "key \"pelvis\"", "at least 1"},
      {R"({"schema": "holostep.markerset/1", "left_foot": ["A", "B"], "right_foot": ["C", "D"],
           "pelvis": ["E"], "left_back": "C"})",
       "key \"left_back\"", "'C' is not one of the left_foot labels"},
  };
  for (const auto& tc : cases) {
    auto set = parse_marker_set_json(tc.text, "bad.json");
    ASSERT_FALSE(set) << tc.text;
    EXPECT_EQ(set.error().file, "bad.json") << tc.text;
    EXPECT_EQ(set.error().where, tc.where) << tc.text;
    EXPECT_NE(set.error().reason.find(tc.reason_part), std::string::npos)
        << tc.text << "\n-> " << set.error().message();
  }
}

TEST(MarkerSetJsonTest, MissingFileIsAnError) {
  const Capture c = make_capture(split(kEpflLabels));
  auto m = match_marker_set(c, "/nonexistent/dir/set.json");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().file, "/nonexistent/dir/set.json");
  EXPECT_NE(m.error().reason.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace holostep::io
