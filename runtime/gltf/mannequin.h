// HoloStep's own default character: a skinned mannequin of box limbs on a 23-joint skeleton
// named after Unreal's convention (root, pelvis, spine_01..03, neck_01, head, clavicle_l/r,
// upperarm_l/r, lowerarm_l/r, hand_l/r, thigh_l/r, calf_l/r, foot_l/r, ball_l/r; every node name
// unique). Metres, +Y up, facing +Z, standing on y = 0 in a relaxed A pose with the knees
// slightly forward; one material with metallicFactor 0 (the glTF default of 1 renders black in
// three.js without an environment map). Each box is skinned rigidly to its joint.
#pragma once

#include <tiny_gltf.h>

namespace holostep::runtime::gltf {

inline constexpr float kMannequinHeightM = 1.75f;
inline constexpr int kMannequinJointCount = 23;

tinygltf::Model make_mannequin();

}  // namespace holostep::runtime::gltf
