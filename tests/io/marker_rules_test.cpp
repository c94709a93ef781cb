// The marker-set rules behind the presets, on synthetic takes whose truth is known: HoloStep's
// generator (analysis/synth) walks a Plug-in Gait body, and the labels are then renamed into other
// protocols (the label rule must find the same feet and pelvis) or into names that say nothing
// (the position rule must find the feet, their sides and the pelvis from the motion alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "analysis/io/marker_position_rule.h"
#include "analysis/io/marker_set.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"

namespace holostep::io {
namespace {

// LHEE LTOE LANK RHEE RTOE RANK LASI RASI LPSI RPSI, walking `scenario` at 120 Hz.
Capture pig_take(const std::string& scenario, double noise_mm = 0.0) {
  auto script = synth::make_scenario(scenario);
  EXPECT_TRUE(script.ok()) << script.error().message();
  synth::TakeOptions options;
  options.rate_hz = 120.0;
  options.layout = synth::MarkerLayout::kPlugInGait;
  options.noise_mm = noise_mm;
  auto take = synth::generate_take(script.value(), options);
  EXPECT_TRUE(take.ok()) << take.error().message();
  Capture c = std::move(take.value().capture);
  c.source_path = scenario + ".c3d";
  return c;
}

Capture renamed(Capture c, const std::map<std::string, std::string>& names) {
  for (Trajectory& t : c.markers) {
    const auto it = names.find(t.label);
    if (it != names.end()) t.label = it->second;
  }
  return c;
}

std::vector<std::string> labels(const Capture& c, std::vector<int> idx) {
  std::sort(idx.begin(), idx.end());
  return marker_labels(c, idx);
}

// Indices of the original PiG labels in `c` (whose labels were renamed by `names`).
std::vector<std::string> expected(const std::map<std::string, std::string>& names,
                                  const std::vector<std::string>& pig, const Capture& c) {
  std::vector<int> idx;
  for (const std::string& p : pig) {
    const std::string want = names.count(p) ? names.at(p) : p;
    for (std::size_t i = 0; i < c.markers.size(); ++i) {
      if (c.markers[i].label == want) idx.push_back(static_cast<int>(i));
    }
  }
  return labels(c, idx);
}

const std::vector<std::string> kLeft = {"LHEE", "LTOE", "LANK"};
const std::vector<std::string> kRight = {"RHEE", "RTOE", "RANK"};
const std::vector<std::string> kPelvis = {"LASI", "RASI", "LPSI", "RPSI"};

void expect_pig_segments(const Capture& c, const MarkerMatch& m,
                         const std::map<std::string, std::string>& names) {
  EXPECT_EQ(labels(c, m.left_foot), expected(names, kLeft, c));
  EXPECT_EQ(labels(c, m.right_foot), expected(names, kRight, c));
  EXPECT_EQ(labels(c, m.pelvis), expected(names, kPelvis, c));
  ASSERT_GE(m.left_back, 0);
  ASSERT_GE(m.right_back, 0);
  EXPECT_EQ(c.markers[static_cast<std::size_t>(m.left_back)].label,
            names.count("LHEE") ? names.at("LHEE") : "LHEE");
  EXPECT_EQ(c.markers[static_cast<std::size_t>(m.right_back)].label,
            names.count("RHEE") ? names.at("RHEE") : "RHEE");
}

struct Protocol {
  const char* name;
  std::map<std::string, std::string> labels;
};

const std::vector<Protocol>& protocols() {
  static const std::vector<Protocol> p = {
      {"bts",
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
      {"codamotion",
       {{"LHEE", "L.Heel"},
        {"LTOE", "L.Toe"},
        {"LANK", "L.Ankle"},
        {"RHEE", "R.Heel"},
        {"RTOE", "R.Toe"},
        {"RANK", "R.Ankle"},
        {"LASI", "L.ASIS"},
        {"RASI", "R.ASIS"},
        {"LPSI", "L.PSIS"},
        {"RPSI", "R.PSIS"}}},
      {"vicon-prefixed",
       {{"LHEE", "Subj07:LHEE"},
        {"LTOE", "Subj07:LTOE"},
        {"LANK", "Subj07:LANK"},
        {"RHEE", "Subj07:RHEE"},
        {"RTOE", "Subj07:RTOE"},
        {"RANK", "Subj07:RANK"},
        {"LASI", "Subj07:LASI"},
        {"RASI", "Subj07:RASI"},
        {"LPSI", "Subj07:LPSI"},
        {"RPSI", "Subj07:RPSI"}}},
      {"isb-anatomical",
       {{"LHEE", "left calcaneus"},
        {"LTOE", "left second metatarsal head"},
        {"LANK", "left lateral malleolus"},
        {"RHEE", "right calcaneus"},
        {"RTOE", "right second metatarsal head"},
        {"RANK", "right lateral malleolus"},
        {"LASI", "left anterior superior iliac spine"},
        {"RASI", "right anterior superior iliac spine"},
        {"LPSI", "left posterior superior iliac spine"},
        {"RPSI", "right posterior superior iliac spine"}}},
      {"french",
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
      {"qualisys",
       {{"LHEE", "L_FCC"},
        {"LTOE", "L_FM2"},
        {"LANK", "L_FAL"},
        {"RHEE", "R_FCC"},
        {"RTOE", "R_FM2"},
        {"RANK", "R_FAL"},
        {"LASI", "L_IAS"},
        {"RASI", "R_IAS"},
        {"LPSI", "L_IPS"},
        {"RPSI", "R_IPS"}}},
  };
  return p;
}

TEST(MarkerRules, OtherProtocolsFindTheSameFeetAndPelvis) {
  const Capture pig = pig_take("forward-3-steps");
  auto reference = match_marker_set(pig);
  ASSERT_TRUE(reference.ok()) << reference.error().message();
  EXPECT_EQ(reference->preset, "vicon-pig");
  for (const Protocol& p : protocols()) {
    SCOPED_TRACE(p.name);
    const Capture c = renamed(pig, p.labels);
    auto m = match_marker_set(c);
    ASSERT_TRUE(m.ok()) << m.error().message();
    expect_pig_segments(c, *m, p.labels);
    // Whichever rule matched says so for every segment.
    for (const std::string* rule : {&m->rules.left_foot, &m->rules.right_foot, &m->rules.pelvis}) {
      EXPECT_TRUE(rule->rfind("preset ", 0) == 0 || rule->rfind("labels: ", 0) == 0) << *rule;
    }
  }
}

TEST(MarkerRules, TheLabelRuleAloneOnEveryProtocol) {
  const Capture pig = pig_take("forward-3-steps");
  for (const Protocol& p : protocols()) {
    SCOPED_TRACE(p.name);
    const Capture c = renamed(pig, p.labels);
    auto m = match_markers_by_labels(c);
    ASSERT_TRUE(m.ok()) << m.error().message();
    EXPECT_EQ(m->preset, "labels");
    expect_pig_segments(c, *m, p.labels);
    EXPECT_NE(m->rules.left_foot.find("labels: side + landmark tokens ("), std::string::npos)
        << m->rules.left_foot;
  }
}

TEST(MarkerRules, PresetsOfOtherModelsMatchTheirLabels) {
  const Capture pig = pig_take("forward-3-steps");
  const std::vector<std::pair<std::string, Protocol>> cases = {
      {"helen-hayes", protocols()[1]},  // Codamotion's dotted names are Helen Hayes' spelling
      {"qualisys-gait", protocols()[5]},
      {"vicon-pig", protocols()[2]},
  };
  for (const auto& [preset, p] : cases) {
    SCOPED_TRACE(preset);
    const Capture c = renamed(pig, p.labels);
    auto m = match_marker_set(c);
    ASSERT_TRUE(m.ok()) << m.error().message();
    EXPECT_EQ(m->preset, preset);
  }
  // Plug-in Gait is vicon-pig by another name.
  ASSERT_NE(find_marker_preset("plug-in-gait"), nullptr);
  EXPECT_EQ(find_marker_preset("plug-in-gait")->name, "vicon-pig");
  for (const char* name : {"helen-hayes", "qualisys-gait", "qualisys-sports", "visual3d-cast",
                           "opensim-gait2392", "camarc", "isb"}) {
    EXPECT_NE(find_marker_preset(name), nullptr) << name;
  }
}

// Names that say nothing, in a shuffled order.
std::map<std::string, std::string> anonymous() {
  return {{"LHEE", "P7"}, {"LTOE", "P2"}, {"LANK", "P9"}, {"RHEE", "P4"}, {"RTOE", "P10"},
          {"RANK", "P1"}, {"LASI", "P5"}, {"RASI", "P8"}, {"LPSI", "P3"}, {"RPSI", "P6"}};
}

TEST(MarkerRules, PositionFindsFeetSidesAndPelvisOfAnonymousMarkers) {
  // Forward, backward and sideways stepping, the last two where travel would mislead: the feet's
  // own pointing decides forward.
  for (const char* scenario :
       {"forward-3-steps", "back-step", "side-step-right", "turn135-left50"}) {
    for (const double noise_mm : {0.0, 2.0}) {
      SCOPED_TRACE(std::string(scenario) + " noise " + std::to_string(noise_mm));
      const Capture c = renamed(pig_take(scenario, noise_mm), anonymous());
      auto m = match_marker_set(c);
      ASSERT_TRUE(m.ok()) << m.error().message();
      EXPECT_EQ(m->preset, "position");
      expect_pig_segments(c, *m, anonymous());
      EXPECT_EQ(m->rules.left_foot.rfind("position: the lowest markers", 0), 0u)
          << m->rules.left_foot;
      EXPECT_NE(m->rules.pelvis.find("position:"), std::string::npos) << m->rules.pelvis;
    }
  }
}

TEST(MarkerRules, PositionUsesThePelvisSidesWhenLabelsNameThem) {
  // Feet anonymous, pelvis named: the sides come from LASI/RASI, whatever the feet show.
  std::map<std::string, std::string> names = anonymous();
  for (const char* named : {"LASI", "RASI", "LPSI", "RPSI"}) names.erase(named);
  const Capture c = renamed(pig_take("side-step-right"), names);
  auto m = match_marker_set(c);
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->preset, "position");
  expect_pig_segments(c, *m, names);
  EXPECT_NE(m->rules.left_foot.find("named sides"), std::string::npos) << m->rules.left_foot;
  EXPECT_EQ(m->rules.pelvis.rfind("labels:", 0), 0u) << m->rules.pelvis;
}

TEST(MarkerRules, PositionRefusesWhatItCannotTell) {
  const Capture walk = renamed(pig_take("forward-3-steps"), anonymous());
  {  // the declared up axis is not the body's long axis
    Capture c = walk;
    c.up = UpAxis::kY;
    auto m = match_markers_by_position(c, {});
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("the markers spread furthest along z"), std::string::npos)
        << m.error().reason;
  }
  {  // flat feet (no marker of a foot above its others) stepping sideways: no forward at all
    Capture c = renamed(pig_take("side-step-right"), anonymous());
    for (Trajectory& t : c.markers) {
      const bool foot = t.label == "P7" || t.label == "P2" || t.label == "P9" || t.label == "P4" ||
                        t.label == "P10" || t.label == "P1";
      if (!foot) continue;
      for (std::size_t f = 0; f < t.frames(); ++f) t.xyz[3 * f + 2] = 0.03f;
    }
    auto m = match_markers_by_position(c, {});
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("left cannot be told from right"), std::string::npos)
        << m.error().reason;
  }
  {  // one foot only (epfl Left.c3d's kind): no second group
    Capture c = walk;
    c.markers.erase(std::remove_if(c.markers.begin(), c.markers.end(),
                                   [](const Trajectory& t) {
                                     return t.label == "P4" || t.label == "P10" || t.label == "P1";
                                   }),
                    c.markers.end());
    auto m = match_markers_by_position(c, {});
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("two feet are needed"), std::string::npos) << m.error().reason;
  }
}

TEST(MarkerRules, AutoTriesPresetsThenLabelsThenPositionAndExplainsEach) {
  Capture c = renamed(pig_take("forward-3-steps"), anonymous());
  c.markers.resize(4);  // too few for anything
  auto m = match_marker_set(c);
  ASSERT_FALSE(m.ok());
  const std::string& why = m.error().reason;
  EXPECT_NE(why.find("no marker-set preset fits"), std::string::npos) << why;
  EXPECT_NE(why.find("label rule: left foot has 0 marker(s)"), std::string::npos) << why;
  EXPECT_NE(why.find("feet by position: 4 marker(s)"), std::string::npos) << why;
  // Each rule alone, by name.
  const Capture full = renamed(pig_take("forward-3-steps"), anonymous());
  EXPECT_FALSE(match_marker_set(full, "labels").ok());
  auto by_position = match_marker_set(full, "position");
  ASSERT_TRUE(by_position.ok()) << by_position.error().message();
  EXPECT_EQ(by_position->preset, "position");
}

// The analysis read filter (marker_set_label_filter) decides on a file's whole label list.
TEST(MarkerRules, AutoFilterKeepsWhatTheRuleThatWillMatchNeeds) {
  const LabelFilter keep = marker_set_label_filter("auto");
  const auto selected = [&](const std::vector<std::string>& labels) {
    std::vector<std::string> out;
    const auto flags = keep.select(labels);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (flags[i]) out.push_back(labels[i]);
    }
    return out;
  };
  // A preset fits: exactly its labels, as a label-by-label filter keeps them.
  EXPECT_EQ(
      selected({"LHEE", "LTOE", "LKNE", "RHEE", "RTOE", "RKNE", "LASI", "right calcaneus", "P1"}),
      (std::vector<std::string>{"LHEE", "LTOE", "RHEE", "RTOE", "LASI"}));
  // No preset, the label rule fits: also what it classifies, not the knees or anonymous points.
  EXPECT_EQ(selected({"l heel", "l toe", "l knee", "r heel", "r toe", "r knee", "sacrum", "P1"}),
            (std::vector<std::string>{"l heel", "l toe", "r heel", "r toe", "sacrum"}));
  // Labels that say nothing: every point, for the position rule.
  EXPECT_EQ(selected({"P1", "P2", "P3"}), (std::vector<std::string>{"P1", "P2", "P3"}));
  // A named preset filters label by label, as before.
  const LabelFilter pig = marker_set_label_filter("vicon-pig");
  EXPECT_EQ(pig.select({"P1", "LHEE"}), (std::vector<char>{0, 1}));
}

}  // namespace
}  // namespace holostep::io
