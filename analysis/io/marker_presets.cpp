// The built-in marker sets. Each was checked against the labels of the real captures in
// ../shared/data (see docs/formats.md for which file uses which preset).
#include <string>
#include <vector>

#include "analysis/io/marker_set.h"

namespace holostep::io {
namespace {

// One slot per label: the common case for optical marker sets.
std::vector<MarkerSlot> slots(std::initializer_list<const char*> labels) {
  std::vector<MarkerSlot> out;
  for (const char* l : labels) {
    out.push_back(MarkerSlot{{l}});
  }
  return out;
}

MarkerSet phasespace_epfl() {
  // The seed study: three markers on the front of each foot and one at the back of the ankle.
  MarkerSet s;
  s.name = "phasespace-epfl";
  s.left_foot = slots({"M000", "M001", "M002", "M003"});
  s.right_foot = slots({"M006", "M007", "M008", "M009"});
  s.pelvis = slots({"M012", "M013"});
  s.head = slots({"M016", "M017", "M018"});
  s.left_back = {"M003"};
  s.right_back = {"M009"};
  return s;
}

MarkerSet vicon_pig() {
  // Plug-in Gait. The ankle stands in for the heel as the back marker when the heel marker is
  // missing (btkdata sub_labels.c3d has LHEE/RHEE empty in every frame).
  MarkerSet s;
  s.name = "vicon-pig";
  s.left_foot = slots({"LHEE", "LTOE", "LANK", "LMAL", "LMT5", "LMT1"});
  s.right_foot = slots({"RHEE", "RTOE", "RANK", "RMAL", "RMT5", "RMT1"});
  s.pelvis = slots({"LASI", "RASI", "LPSI", "RPSI", "SACR"});
  s.head = slots({"LFHD", "RFHD", "LBHD", "RBHD"});
  s.left_back = {"LHEE", "LANK", "LMAL"};
  s.right_back = {"RHEE", "RANK", "RMAL"};
  return s;
}

MarkerSet opensim_gait2354() {
  MarkerSet s;
  s.name = "opensim-gait2354";
  s.left_foot =
      slots({"L.Heel", "L.Toe.Tip", "L.Toe.Lat", "L.Toe.Med", "L.Midfoot.Sup", "L.Midfoot.Lat"});
  s.right_foot =
      slots({"R.Heel", "R.Toe.Tip", "R.Toe.Lat", "R.Toe.Med", "R.Midfoot.Sup", "R.Midfoot.Lat"});
  s.pelvis = slots({"R.ASIS", "L.ASIS", "V.Sacral"});
  s.head = slots({"Top.Head", "R.Temple", "L.Temple"});
  s.left_back = {"L.Heel"};
  s.right_back = {"R.Heel"};
  return s;
}

MarkerSet isb() {
  // Calcaneus, metatarsal heads and malleoli (OpenSim's walking2.c3d names). Pelvis and head use
  // the Vicon-style anatomical abbreviations such labs keep; ASIS/PSIS spellings are alternatives.
  MarkerSet s;
  s.name = "isb";
  s.left_foot = slots({"LCAL", "LMT1", "LMT5", "LMT2", "LMMAL", "LLMAL"});
  s.right_foot = slots({"RCAL", "RMT1", "RMT5", "RMT2", "RMMAL", "RLMAL"});
  s.pelvis = {MarkerSlot{{"LASI", "LASIS"}}, MarkerSlot{{"RASI", "RASIS"}},
              MarkerSlot{{"LPSI", "LPSIS"}}, MarkerSlot{{"RPSI", "RPSIS"}},
              MarkerSlot{{"SACR", "SACRUM"}}};
  s.head = slots({"LFHD", "RFHD", "LBHD", "RBHD"});
  s.left_back = {"LCAL", "LLMAL", "LMMAL"};
  s.right_back = {"RCAL", "RLMAL", "RMMAL"};
  return s;
}

MarkerSet bvh_skeleton() {
  // Joint names of the common BVH rigs; each slot lists the variants in order. Mixamo's
  // "mixamorig:" is a prefix and is stripped before matching.
  //   Mixamo / CMU (cgspeed): LeftFoot, LeftToeBase.  CMU (bvh11), 100STYLE: LeftAnkle, LeftToe.
  //   Bandai Namco: Foot_L, Toes_L.  Blender: foot.L, toe.L.
  MarkerSet s;
  s.name = "bvh-skeleton";
  s.left_foot = {MarkerSlot{{"LeftFoot", "LeftAnkle", "Foot_L", "foot.L"}},
                 MarkerSlot{{"LeftToeBase", "LeftToe", "Toes_L", "Toe_L", "toe.L"}}};
  s.right_foot = {MarkerSlot{{"RightFoot", "RightAnkle", "Foot_R", "foot.R"}},
                  MarkerSlot{{"RightToeBase", "RightToe", "Toes_R", "Toe_R", "toe.R"}}};
  // The hip joints give the pelvis a heading of its own (the root alone has only a position).
  s.pelvis = {MarkerSlot{{"Hips", "pelvis"}},
              MarkerSlot{{"LeftUpLeg", "LeftHip", "UpperLeg_L", "thigh.L"}},
              MarkerSlot{{"RightUpLeg", "RightHip", "UpperLeg_R", "thigh.R"}}};
  s.head = {MarkerSlot{{"Head"}}};
  s.left_back = {"LeftFoot", "LeftAnkle", "Foot_L", "foot.L"};
  s.right_back = {"RightFoot", "RightAnkle", "Foot_R", "foot.R"};
  s.include_end_sites = true;
  return s;
}

// The lower-body models of other labs. They come after the presets above, so a file those fit
// keeps its preset (ties go to the earlier one). Each slot lists the spellings the model's
// writers use; the label rule (marker_label_classifier.h) catches other spellings.

MarkerSet helen_hayes() {
  // Helen Hayes (Kadaba 1990, Davis 1991) as Motion Analysis writes it: heel, toe (second
  // metatarsal head), lateral malleolus; ASIS and sacrum. Short (MAC EVa: RHEE, VSAC) and dotted
  // (OrthoTrak: R.Heel, V.Sacral) names.
  MarkerSet s;
  s.name = "helen-hayes";
  s.left_foot = {MarkerSlot{{"LHEE", "L.Heel", "LHEEL"}}, MarkerSlot{{"LTOE", "L.Toe"}},
                 MarkerSlot{{"LANK", "L.Ankle"}}};
  s.right_foot = {MarkerSlot{{"RHEE", "R.Heel", "RHEEL"}}, MarkerSlot{{"RTOE", "R.Toe"}},
                  MarkerSlot{{"RANK", "R.Ankle"}}};
  // The PSIS are not Helen Hayes markers, but labs that add them (Codamotion's ADemo1) give the
  // pelvis its orientation with them.
  s.pelvis = {MarkerSlot{{"LASI", "L.ASIS"}}, MarkerSlot{{"RASI", "R.ASIS"}},
              MarkerSlot{{"SACR", "VSAC", "V.Sacral", "SACRUM"}}, MarkerSlot{{"LPSI", "L.PSIS"}},
              MarkerSlot{{"RPSI", "R.PSIS"}}};
  s.left_back = {"LHEE", "L.Heel", "LHEEL", "LANK", "L.Ankle"};
  s.right_back = {"RHEE", "R.Heel", "RHEEL", "RANK", "R.Ankle"};
  return s;
}

MarkerSet qualisys_gait() {
  // Qualisys' gait models (PAF Gait, the IOR/CAST landmarks): calcaneus FCC, metatarsal heads
  // FM1/FM2/FM5, lateral malleolus FAL, medial malleolus TAM; iliac spines IAS/IPS, sacrum.
  MarkerSet s;
  s.name = "qualisys-gait";
  s.left_foot = slots({"L_FCC", "L_FM1", "L_FM2", "L_FM5", "L_FAL", "L_TAM"});
  s.right_foot = slots({"R_FCC", "R_FM1", "R_FM2", "R_FM5", "R_FAL", "R_TAM"});
  s.pelvis = slots({"L_IAS", "R_IAS", "L_IPS", "R_IPS", "SACR"});
  s.left_back = {"L_FCC", "L_FAL"};
  s.right_back = {"R_FCC", "R_FAL"};
  return s;
}

MarkerSet qualisys_sports() {
  // Qualisys' sports / animation marker set: heel, forefoot (2nd and 5th), outer ankle, toe tip;
  // four waist markers; head.
  MarkerSet s;
  s.name = "qualisys-sports";
  s.left_foot = slots({"LHeelBack", "LForefoot2", "LForefoot5", "LAnkleOut", "LToeTip"});
  s.right_foot = slots({"RHeelBack", "RForefoot2", "RForefoot5", "RAnkleOut", "RToeTip"});
  s.pelvis = slots({"WaistLFront", "WaistRFront", "WaistLBack", "WaistRBack", "WaistBack"});
  s.head = slots({"HeadTop", "HeadFront", "HeadL", "HeadR"});
  s.left_back = {"LHeelBack", "LAnkleOut"};
  s.right_back = {"RHeelBack", "RAnkleOut"};
  return s;
}

MarkerSet visual3d_cast() {
  // Visual3D's CAST model (Cappozzo 1995 as C-Motion's tutorials label it): calcaneus, first,
  // second and fifth metatarsal heads, malleoli, toe; ASIS and PSIS (or IAS/IPS).
  MarkerSet s;
  s.name = "visual3d-cast";
  s.left_foot = {MarkerSlot{{"LCAL", "LHEE"}},  MarkerSlot{{"LMT1", "LMH1"}},
                 MarkerSlot{{"LMT2", "LMH2"}},  MarkerSlot{{"LMT5", "LMH5"}},
                 MarkerSlot{{"LLMAL", "LLAN"}}, MarkerSlot{{"LMMAL", "LMAN"}}};
  s.right_foot = {MarkerSlot{{"RCAL", "RHEE"}},  MarkerSlot{{"RMT1", "RMH1"}},
                  MarkerSlot{{"RMT2", "RMH2"}},  MarkerSlot{{"RMT5", "RMH5"}},
                  MarkerSlot{{"RLMAL", "RLAN"}}, MarkerSlot{{"RMMAL", "RMAN"}}};
  s.pelvis = {MarkerSlot{{"LASI", "LIAS"}}, MarkerSlot{{"RASI", "RIAS"}},
              MarkerSlot{{"LPSI", "LIPS"}}, MarkerSlot{{"RPSI", "RIPS"}}};
  s.left_back = {"LCAL", "LHEE", "LLMAL", "LLAN"};
  s.right_back = {"RCAL", "RHEE", "RLMAL", "RLAN"};
  return s;
}

MarkerSet opensim_gait2392() {
  // OpenSim's gait2392 marker sets: the gait2354 foot markers plus the malleoli and metatarsal
  // heads of its scaling and IK examples (R.Ankle.Lat, R.MT1...; constraintTest.trc writes
  // R.Ankle, R.MT1, R.MT5), and the sacrum as V.Sacral or S2.
  MarkerSet s;
  s.name = "opensim-gait2392";
  s.left_foot = {MarkerSlot{{"L.Heel"}},
                 MarkerSlot{{"L.Toe.Tip"}},
                 MarkerSlot{{"L.Toe.Lat"}},
                 MarkerSlot{{"L.Toe.Med"}},
                 MarkerSlot{{"L.Midfoot.Sup"}},
                 MarkerSlot{{"L.Midfoot.Lat"}},
                 MarkerSlot{{"L.Ankle.Lat", "L.Ankle"}},
                 MarkerSlot{{"L.Ankle.Med"}},
                 MarkerSlot{{"L.MT1"}},
                 MarkerSlot{{"L.MT5"}}};
  s.right_foot = {MarkerSlot{{"R.Heel"}},
                  MarkerSlot{{"R.Toe.Tip"}},
                  MarkerSlot{{"R.Toe.Lat"}},
                  MarkerSlot{{"R.Toe.Med"}},
                  MarkerSlot{{"R.Midfoot.Sup"}},
                  MarkerSlot{{"R.Midfoot.Lat"}},
                  MarkerSlot{{"R.Ankle.Lat", "R.Ankle"}},
                  MarkerSlot{{"R.Ankle.Med"}},
                  MarkerSlot{{"R.MT1"}},
                  MarkerSlot{{"R.MT5"}}};
  s.pelvis = {MarkerSlot{{"R.ASIS"}}, MarkerSlot{{"L.ASIS"}}, MarkerSlot{{"V.Sacral", "S2"}},
              MarkerSlot{{"R.PSIS"}}, MarkerSlot{{"L.PSIS"}}};
  s.head = slots({"Top.Head", "R.Temple", "L.Temple"});
  s.left_back = {"L.Heel", "L.Ankle.Lat", "L.Ankle"};
  s.right_back = {"R.Heel", "R.Ankle.Lat", "R.Ankle"};
  return s;
}

MarkerSet camarc() {
  // CAMARC-style anatomical landmarks as European (BTS) labs label them, spaced lower case or
  // upper case: calcaneus (heel, CA), fifth and first metatarsal heads (met, VM, FM), lateral
  // malleolus (mall, LM); ASIS and sacrum.
  MarkerSet s;
  s.name = "camarc";
  s.left_foot = {MarkerSlot{{"l heel", "l ca", "LCA", "LHEEL"}},
                 MarkerSlot{{"l met", "l vm", "l 5mt", "LVM", "LMET"}},
                 MarkerSlot{{"l mall", "l lm", "LLM", "LMALL"}},
                 MarkerSlot{{"l fm", "l 1mt", "LFM"}}};
  s.right_foot = {MarkerSlot{{"r heel", "r ca", "RCA", "RHEEL"}},
                  MarkerSlot{{"r met", "r vm", "r 5mt", "RVM", "RMET"}},
                  MarkerSlot{{"r mall", "r lm", "RLM", "RMALL"}},
                  MarkerSlot{{"r fm", "r 1mt", "RFM"}}};
  s.pelvis = {MarkerSlot{{"l asis", "LASIS", "LASI"}}, MarkerSlot{{"r asis", "RASIS", "RASI"}},
              MarkerSlot{{"sacrum", "SACR", "S2"}}, MarkerSlot{{"l psis", "LPSIS", "LPSI"}},
              MarkerSlot{{"r psis", "RPSIS", "RPSI"}}};
  s.left_back = {"l heel", "l ca", "LCA", "LHEEL", "l mall", "l lm", "LLM", "LMALL"};
  s.right_back = {"r heel", "r ca", "RCA", "RHEEL", "r mall", "r lm", "RLM", "RMALL"};
  return s;
}

}  // namespace

const std::vector<MarkerSet>& marker_presets() {
  static const std::vector<MarkerSet> presets{
      phasespace_epfl(), vicon_pig(),     opensim_gait2354(), isb(),           bvh_skeleton(),
      helen_hayes(),     qualisys_gait(), qualisys_sports(),  visual3d_cast(), opensim_gait2392(),
      camarc()};
  return presets;
}

const MarkerSet* find_marker_preset(const std::string& name) {
  // Vicon's Plug-in Gait is the vicon-pig preset.
  const std::string& wanted = name == "plug-in-gait" ? std::string("vicon-pig") : name;
  for (const auto& p : marker_presets()) {
    if (p.name == wanted) {
      return &p;
    }
  }
  return nullptr;
}

std::string marker_preset_names() {
  std::string out;
  for (const auto& p : marker_presets()) {
    if (!out.empty()) {
      out += ", ";
    }
    out += p.name;
  }
  return out;
}

}  // namespace holostep::io
