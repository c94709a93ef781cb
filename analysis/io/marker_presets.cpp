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

}  // namespace

const std::vector<MarkerSet>& marker_presets() {
  static const std::vector<MarkerSet> presets{phasespace_epfl(), vicon_pig(), opensim_gait2354(),
                                              isb(), bvh_skeleton()};
  return presets;
}

const MarkerSet* find_marker_preset(const std::string& name) {
  for (const auto& p : marker_presets()) {
    if (p.name == name) {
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
