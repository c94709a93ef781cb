#include "runtime/gltf/rig_names.h"

#include <gtest/gtest.h>

namespace holostep::runtime::gltf {
namespace {

TEST(RigNames, ReadsTheCommonConventions) {
  struct Case {
    const char* name;
    int side;
    LegRole role;
  };
  const Case cases[] = {
      {"mixamorig:LeftUpLeg", 0, LegRole::kHip},
      {"mixamorig:RightLeg", 1, LegRole::kKnee},
      {"mixamorig:LeftFoot", 0, LegRole::kAnkle},
      {"mixamorig:RightToeBase", 1, LegRole::kToe},
      {"thigh_l", 0, LegRole::kHip},
      {"calf_r", 1, LegRole::kKnee},
      {"foot_l", 0, LegRole::kAnkle},
      {"ball_r", 1, LegRole::kToe},
      {"UpperLeg.L", 0, LegRole::kHip},
      {"LowerLeg.R", 1, LegRole::kKnee},
      {"Foot.L", 0, LegRole::kAnkle},
      {"DEF-shin.L", 0, LegRole::kKnee},
      {"leg_joint_L_1", 0, LegRole::kHip},
      {"leg_joint_R_2", 1, LegRole::kKnee},
      {"leg_joint_L_3", 0, LegRole::kAnkle},
      {"leg_joint_R_5", 1, LegRole::kToe},
      {"Bip01 L Thigh", 0, LegRole::kHip},
      {"Bip01 R Calf", 1, LegRole::kKnee},
      {"Bip01 L Toe0", 0, LegRole::kToe},
      {"lfemur", 0, LegRole::kHip},
      {"rtibia", 1, LegRole::kKnee},
      {"ltoes", 0, LegRole::kToe},
      {"J_Bip_L_UpperLeg", 0, LegRole::kHip},
      {"LeftHip", 0, LegRole::kHip},
      {"RightKnee", 1, LegRole::kKnee},
      {"Left_Ankle", 0, LegRole::kAnkle},
      {"Armature|thigh_r", 1, LegRole::kHip},
  };
  for (const Case& c : cases) {
    const NameReading r = read_joint_name(c.name);
    EXPECT_EQ(r.side, c.side) << c.name;
    EXPECT_EQ(r.role, c.role) << c.name;
  }
  // Not leg joints: the pelvis, twist and IK helpers, CMU's hip offset, end sites, arms.
  for (const char* n : {"Hips", "pelvis", "thigh_twist_01_l", "ik_foot_l", "LHipJoint",
                        "LeftToe_End", "DEF-thigh.L.001", "UpperArm.L", "PoleTarget.L", "spine"}) {
    EXPECT_EQ(read_joint_name(n).role, LegRole::kNone) << n;
  }
}

TEST(RigNames, FindsChainsAndThePelvisAsTheHipsCommonAncestor) {
  // CMU-style: Hips -> LHipJoint -> LeftUpLeg -> LeftLeg -> LeftFoot -> LeftToeBase, with an
  // IK helper foot under the root that must not win over the chained one.
  const std::vector<std::string> names = {"Hips",     "LHipJoint",   "LeftUpLeg",    "LeftLeg",
                                          "LeftFoot", "LeftToeBase", "RHipJoint",    "RightUpLeg",
                                          "RightLeg", "RightFoot",   "RightToeBase", "LeftFoot_ik"};
  const std::vector<int> parents = {-1, 0, 1, 2, 3, 4, 0, 6, 7, 8, 9, 0};
  FoundRig rig;
  ASSERT_EQ(find_rig_by_names(names, parents, &rig), "");
  EXPECT_EQ(rig.pelvis, 0);
  EXPECT_EQ(rig.legs[0].hip, 2);
  EXPECT_EQ(rig.legs[0].ankle, 4);
  EXPECT_EQ(rig.legs[0].toe, 5);
  EXPECT_EQ(rig.legs[1].knee, 8);
}

TEST(RigNames, AMissingLegIsNamedWithWhatMatched) {
  const std::vector<std::string> names = {"Hips", "LeftUpLeg", "LeftLeg", "RightUpLeg"};
  const std::vector<int> parents = {-1, 0, 1, 0};
  FoundRig rig;
  const std::string e = find_rig_by_names(names, parents, &rig);
  EXPECT_NE(e.find("no left leg"), std::string::npos) << e;
  EXPECT_NE(e.find("matched only: LeftUpLeg, LeftLeg"), std::string::npos) << e;
}

}  // namespace
}  // namespace holostep::runtime::gltf
