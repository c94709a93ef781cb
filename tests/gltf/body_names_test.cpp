#include "runtime/gltf/body_names.h"

#include <gtest/gtest.h>

namespace holostep::runtime::gltf {
namespace {

TEST(BodyNames, ReadsTheCommonConventions) {
  struct Case {
    const char* name;
    int side;
    BodyRole role;
  };
  const Case cases[] = {
      {"mixamorig:LeftShoulder", 0, BodyRole::kClavicle},
      {"mixamorig:LeftArm", 0, BodyRole::kUpperArm},
      {"mixamorig:RightForeArm", 1, BodyRole::kLowerArm},
      {"mixamorig:RightHand", 1, BodyRole::kHand},
      {"mixamorig:Neck", -1, BodyRole::kNeck},
      {"mixamorig:Head", -1, BodyRole::kHead},
      {"clavicle_l", 0, BodyRole::kClavicle},
      {"upperarm_r", 1, BodyRole::kUpperArm},
      {"lowerarm_l", 0, BodyRole::kLowerArm},
      {"hand_r", 1, BodyRole::kHand},
      {"neck_01", -1, BodyRole::kNeck},
      {"head", -1, BodyRole::kHead},
      {"Shoulder.L", 0, BodyRole::kClavicle},
      {"UpperArm.R", 1, BodyRole::kUpperArm},
      {"LowerArm.L", 0, BodyRole::kLowerArm},
      {"Hand.R", 1, BodyRole::kHand},
      {"DEF-upper_arm.L", 0, BodyRole::kUpperArm},
      {"DEF-forearm.R", 1, BodyRole::kLowerArm},
      {"upper_arm.L", 0, BodyRole::kUpperArm},
      {"lower_arm.R", 1, BodyRole::kLowerArm},
      {"arm_joint_L_1", 0, BodyRole::kUpperArm},
      {"arm_joint_R_2", 1, BodyRole::kLowerArm},
      {"arm_joint_L_3", 0, BodyRole::kHand},
      {"neck_joint_1", -1, BodyRole::kNeck},
      {"neck_joint_2", -1, BodyRole::kHead},
      {"J_Bip_L_UpperArm", 0, BodyRole::kUpperArm},
      {"J_Bip_R_LowerArm", 1, BodyRole::kLowerArm},
      {"J_Bip_L_Shoulder", 0, BodyRole::kClavicle},
      {"J_Bip_C_Neck", -1, BodyRole::kNeck},
      {"J_Bip_C_Head", -1, BodyRole::kHead},
      {"Bip01 L UpperArm", 0, BodyRole::kUpperArm},
      {"Bip01 R Forearm", 1, BodyRole::kLowerArm},
      {"Bip01 L Clavicle", 0, BodyRole::kClavicle},
      {"lhumerus", 0, BodyRole::kUpperArm},
      {"rradius", 1, BodyRole::kLowerArm},
      {"lwrist", 0, BodyRole::kHand},
  };
  for (const Case& c : cases) {
    const BodyNameReading r = read_body_name(c.name);
    EXPECT_EQ(r.side, c.side) << c.name;
    EXPECT_EQ(r.role, c.role) << c.name;
  }
  // Not body parts: twist / IK / helper joints, end sites, fingers, eyes, legs, the spine.
  for (const char* n : {"upperarm_twist_01_l", "lowerarm_twist_01_r", "ik_hand_l", "ik_hand_gun",
                        "mixamorig:HeadTop_End", "Head_end", "mixamorig:LeftHandIndex1",
                        "mixamorig:LeftEye", "DEF-upper_arm.L.001", "MCH-upper_arm_ik.L", "thigh_l",
                        "LeftUpLeg", "Spine2", "PoleTarget.L", "Palm2.L", "left_head"}) {
    EXPECT_EQ(read_body_name(n).role, BodyRole::kNone) << n;
  }
}

TEST(BodyNames, FindsArmsNeckHeadAndTheSpineBetween) {
  // Mixamo-shaped: Hips -> Spine -> Spine1 -> Spine2 -> {Neck -> Head -> HeadTop_End,
  // LeftShoulder -> LeftArm -> LeftForeArm -> LeftHand -> LeftHandIndex1, Right...}, legs.
  const std::vector<std::string> names = {"Hips",
                                          "Spine",
                                          "Spine1",
                                          "Spine2",
                                          "Neck",
                                          "Head",
                                          "HeadTop_End",
                                          "LeftShoulder",
                                          "LeftArm",
                                          "LeftForeArm",
                                          "LeftHand",
                                          "LeftHandIndex1",
                                          "RightShoulder",
                                          "RightArm",
                                          "RightForeArm",
                                          "RightHand",
                                          "LeftUpLeg",
                                          "LeftLeg",
                                          "LeftFoot",
                                          "RightUpLeg",
                                          "RightLeg",
                                          "RightFoot",
                                          "upperarm_twist_01_l"};
  const std::vector<int> parents = {-1, 0,  1,  2,  3, 4,  5,  3, 7,  8,  9, 10,
                                    3,  12, 13, 14, 0, 16, 17, 0, 19, 20, 8};
  const std::array<LegJoints, 2> legs = {LegJoints{16, 17, 18, -1}, LegJoints{19, 20, 21, -1}};
  const BodyJoints b = find_body_by_names(names, parents, 0, legs);
  EXPECT_EQ(b.arms[0].clavicle, 7);
  EXPECT_EQ(b.arms[0].upper, 8);
  EXPECT_EQ(b.arms[0].lower, 9);
  EXPECT_EQ(b.arms[0].hand, 10);
  EXPECT_EQ(b.arms[1].clavicle, 12);
  EXPECT_EQ(b.arms[1].hand, 15);
  EXPECT_EQ(b.neck, 4);
  EXPECT_EQ(b.head, 5);
  EXPECT_EQ(b.spine, (std::vector<int>{1, 2, 3}));
}

TEST(BodyNames, APartThatIsNotThereStaysMissing) {
  // A robot without hands or clavicles and without a neck: the spine runs to the head.
  const std::vector<std::string> names = {"Body",       "Torso",      "Head",       "UpperArm.L",
                                          "LowerArm.L", "UpperArm.R", "UpperLeg.L", "LowerLeg.L",
                                          "Foot.L",     "UpperLeg.R", "LowerLeg.R", "Foot.R"};
  const std::vector<int> parents = {-1, 0, 1, 1, 3, 1, 0, 6, 7, 0, 9, 10};
  const std::array<LegJoints, 2> legs = {LegJoints{6, 7, 8, -1}, LegJoints{9, 10, 11, -1}};
  const BodyJoints b = find_body_by_names(names, parents, 0, legs);
  EXPECT_EQ(b.arms[0].upper, 3);
  EXPECT_EQ(b.arms[0].lower, 4);
  EXPECT_EQ(b.arms[0].hand, -1);
  EXPECT_EQ(b.arms[0].clavicle, -1);
  EXPECT_EQ(b.arms[1].upper, 5);
  EXPECT_EQ(b.arms[1].lower, -1);
  EXPECT_EQ(b.neck, -1);
  EXPECT_EQ(b.head, 2);
  EXPECT_EQ(b.spine, (std::vector<int>{1}));
}

}  // namespace
}  // namespace holostep::runtime::gltf
