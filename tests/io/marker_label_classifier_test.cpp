// The label rule's reading of single labels: side and landmark tokens in the spellings of the
// protocols the corpora hold (BTS, Codamotion, Vicon with subject prefixes, ISB-style anatomical
// names, Qualisys, OpenSim, French labs, c3d.org's foot triads), and what it must not take for a
// foot or pelvis marker (PiG model outputs, joint centres, knees, bare side letters).
#include "analysis/io/marker_label_classifier.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace holostep::io {
namespace {

struct Case {
  const char* label;
  LabelSide side;
  Landmark landmark;
};

TEST(MarkerLabelClassifier, TokensSplitAtSeparatorsDigitsAndCamelCase) {
  EXPECT_EQ(marker_label_tokens("Subj01:L.Heel"), (std::vector<std::string>{"l", "heel"}));
  EXPECT_EQ(marker_label_tokens("r asis"), (std::vector<std::string>{"r", "asis"}));
  EXPECT_EQ(marker_label_tokens("RMT1"), (std::vector<std::string>{"rmt", "1"}));
  EXPECT_EQ(marker_label_tokens("LHeelBack"), (std::vector<std::string>{"lheel", "back"}));
  EXPECT_EQ(marker_label_tokens("latAnkle"), (std::vector<std::string>{"lat", "ankle"}));
  EXPECT_EQ(marker_label_tokens("L_FCC"), (std::vector<std::string>{"l", "fcc"}));
  EXPECT_EQ(marker_label_tokens("Point   12"), (std::vector<std::string>{"point", "12"}));
}

TEST(MarkerLabelClassifier, FootAndPelvisLandmarksOfEachProtocol) {
  const Case cases[] = {
      // Vicon Plug-in Gait and Helen Hayes, with and without a subject prefix.
      {"LHEE", LabelSide::kLeft, Landmark::kHeel},
      {"Matt:RTOE", LabelSide::kRight, Landmark::kToe},
      {"LANK", LabelSide::kLeft, Landmark::kAnkle},
      {"RASI", LabelSide::kRight, Landmark::kPelvis},
      {"VSAC", LabelSide::kNone, Landmark::kPelvis},
      // BTS (sample28_dynamic): spaced lower case.
      {"r mall", LabelSide::kRight, Landmark::kAnkle},
      {"l met", LabelSide::kLeft, Landmark::kMetatarsal},
      {"l heel", LabelSide::kLeft, Landmark::kHeel},
      {"r asis", LabelSide::kRight, Landmark::kPelvis},
      {"sacrum", LabelSide::kNone, Landmark::kPelvis},
      // Codamotion (ADemo1): dotted.
      {"L.Heel", LabelSide::kLeft, Landmark::kHeel},
      {"R.Toe", LabelSide::kRight, Landmark::kToe},
      {"L.Sac.Wand", LabelSide::kLeft, Landmark::kPelvis},
      // OpenSim.
      {"R.Toe.Tip", LabelSide::kRight, Landmark::kToe},
      {"L.Midfoot.Sup", LabelSide::kLeft, Landmark::kMidfoot},
      {"R.MT5", LabelSide::kRight, Landmark::kMetatarsal},
      {"S2", LabelSide::kNone, Landmark::kPelvis},
      {"V.Sacral", LabelSide::kNone, Landmark::kPelvis},
      {"rASIS", LabelSide::kRight, Landmark::kPelvis},
      // ISB / CAST anatomical names (walking2.c3d, Res16bits.c3d).
      {"LCAL", LabelSide::kLeft, Landmark::kHeel},
      {"RMMAL", LabelSide::kRight, Landmark::kAnkle},
      {"LLMAL", LabelSide::kLeft, Landmark::kAnkle},
      {"RMM", LabelSide::kRight, Landmark::kAnkle},
      {"LML", LabelSide::kLeft, Landmark::kAnkle},
      {"RHAL", LabelSide::kRight, Landmark::kToe},
      {"REAS", LabelSide::kRight, Landmark::kPelvis},
      {"LEPS", LabelSide::kLeft, Landmark::kPelvis},
      {"left calcaneus", LabelSide::kLeft, Landmark::kHeel},
      {"right first metatarsal head", LabelSide::kRight, Landmark::kMetatarsal},
      {"left anterior superior iliac spine", LabelSide::kLeft, Landmark::kPelvis},
      // Qualisys.
      {"L_FCC", LabelSide::kLeft, Landmark::kHeel},
      {"R_FM1", LabelSide::kRight, Landmark::kMetatarsal},
      {"L_FAL", LabelSide::kLeft, Landmark::kAnkle},
      {"R_IAS", LabelSide::kRight, Landmark::kPelvis},
      {"LHeelBack", LabelSide::kLeft, Landmark::kHeel},
      {"RForefoot5", LabelSide::kRight, Landmark::kMetatarsal},
      {"WaistLFront", LabelSide::kNone, Landmark::kPelvis},
      // French labs: G(auche) / D(roite).
      {"G.Talon", LabelSide::kLeft, Landmark::kHeel},
      {"TalonD", LabelSide::kRight, Landmark::kHeel},
      {"D_Malleole", LabelSide::kRight, Landmark::kAnkle},
      {"gauche orteil", LabelSide::kLeft, Landmark::kToe},
      // c3d.org Sample01/02: foot triads and pelvis clusters.
      {"RFT1", LabelSide::kRight, Landmark::kFoot},
      {"LFT3", LabelSide::kLeft, Landmark::kFoot},
      {"PV2", LabelSide::kNone, Landmark::kPelvis},
      {"RPV1", LabelSide::kRight, Landmark::kPelvis},
      // Head.
      {"LFHD", LabelSide::kLeft, Landmark::kHead},
      {"Top.Head", LabelSide::kNone, Landmark::kHead},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    const LabelClass k = classify_marker_label(c.label);
    EXPECT_EQ(k.landmark, c.landmark) << to_string(k.landmark);
    EXPECT_EQ(k.side, c.side) << to_string(k.side);
  }
}

TEST(MarkerLabelClassifier, WhatIsNotAFootOrPelvisMarker) {
  for (const char* label :
       {// Plug-in Gait model outputs stored as points (foot, toe, pelvis segment axes).
        "LFOO", "LFOA", "RTOO", "RTOP", "PELO", "PELA", "HEDO",
        // Joint centres and computed points.
        "LeftHipCenter", "R_HJC", "LAJC", "LHipAngles", "CentreOfMass",
        // Other segments.
        "LKNE", "RTHI", "RTIB", "RSHA", "r knee 1", "r bar 2", "L.Knee", "R.Shank.Front", "RSK2",
        "C7", "STRN", "LKNEin", "LANKin", "Right_Hand",
        // Labels that say nothing.
        "P12", "*3", "Point    7", "Channel101", "M000", "PT03", "RA", "H", "R"}) {
    EXPECT_EQ(classify_marker_label(label).landmark, Landmark::kNone) << label;
  }
}

TEST(MarkerLabelClassifier, ConflictingSideTokensGiveNoSide) {
  const LabelClass k = classify_marker_label("L.Heel right");
  EXPECT_EQ(k.landmark, Landmark::kHeel);
  EXPECT_EQ(k.side, LabelSide::kNone);
}

TEST(MarkerLabelClassifier, ReportsTheDecidingTokens) {
  const LabelClass k = classify_marker_label("Subj:LMT1");
  EXPECT_EQ(k.side_token, "l");
  EXPECT_EQ(k.landmark_token, "mt");
  const LabelClass s2 = classify_marker_label("S2");
  EXPECT_EQ(s2.landmark_token, "s2");
}

}  // namespace
}  // namespace holostep::io
