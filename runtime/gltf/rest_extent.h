// How high the character stands in its rest pose and where its ground is, in the file's world
// units: the lowest and highest vertex of the meshes skinned to the skin (joint world x inverse
// bind x vertex, weighted), and of the meshes hung rigidly below its joints (Quaternius
// RobotExpressive skins only its hands; its body is rigid parts under the joints).
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

namespace holostep::runtime::gltf {

struct RestExtent {
  double lo = 0.0;
  double hi = 0.0;
  int skinned_meshes = 0;  // mesh nodes that contributed
  int rigid_meshes = 0;
};

// `node_world`: every node's world in the rest pose; `joint_world`: the skin's joints' (same
// pose). False with an empty error when no mesh belongs to the character; false with an error
// when a mesh cannot be read.
bool rest_extent(const tinygltf::Model& m, int skin, const std::vector<int>& node_parents,
                 const std::vector<int>& node_joints, const std::vector<glm::dmat4>& node_world,
                 const std::vector<glm::dmat4>& joint_world,
                 const std::vector<glm::dmat4>& inverse_bind, RestExtent* out, std::string* error);

}  // namespace holostep::runtime::gltf
