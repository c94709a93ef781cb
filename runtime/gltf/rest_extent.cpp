#include "runtime/gltf/rest_extent.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/vec4.hpp>

#include "runtime/gltf/gltf_accessor.h"

namespace holostep::runtime::gltf {
namespace {

// A mesh node below a joint without a skin of its own moves rigidly with that joint.
bool rigid_under_joint(const std::vector<int>& parents, const std::vector<int>& node_joints,
                       int node) {
  int steps = 0;
  for (int p = parents[static_cast<std::size_t>(node)];
       p >= 0 && steps <= static_cast<int>(parents.size());
       p = parents[static_cast<std::size_t>(p)], ++steps) {
    if (node_joints[static_cast<std::size_t>(p)] >= 0) return true;
  }
  return false;
}

bool rigid_mesh_extent(const tinygltf::Model& m, int mesh, const glm::dmat4& world, RestExtent* e,
                       std::string* error) {
  for (const tinygltf::Primitive& prim : m.meshes[static_cast<std::size_t>(mesh)].primitives) {
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) continue;
    std::vector<float> p;
    const std::string err = read_floats(m, pos->second, 3, &p);
    if (!err.empty()) {
      *error = "mesh " + std::to_string(mesh) + ": " + err;
      return false;
    }
    for (std::size_t v = 0; v + 2 < p.size(); v += 3) {
      const double y = (world * glm::dvec4(p[v], p[v + 1], p[v + 2], 1.0)).y;
      if (!std::isfinite(y)) continue;
      e->lo = std::min(e->lo, y);
      e->hi = std::max(e->hi, y);
    }
  }
  return true;
}

}  // namespace

bool rest_extent(const tinygltf::Model& m, int skin, const std::vector<int>& node_parents,
                 const std::vector<int>& node_joints, const std::vector<glm::dmat4>& node_world,
                 const std::vector<glm::dmat4>& joint_world,
                 const std::vector<glm::dmat4>& inverse_bind, RestExtent* out, std::string* error) {
  bool any = false;
  RestExtent e;
  e.lo = std::numeric_limits<double>::infinity();
  e.hi = -std::numeric_limits<double>::infinity();
  for (std::size_t ni = 0; ni < m.nodes.size(); ++ni) {
    const tinygltf::Node& node = m.nodes[ni];
    if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= m.meshes.size()) continue;
    if (node.skin < 0) {
      if (rigid_under_joint(node_parents, node_joints, static_cast<int>(ni))) {
        std::string err;
        if (!rigid_mesh_extent(m, node.mesh, node_world[ni], &e, &err)) {
          *error = err;
          return false;
        }
        ++e.rigid_meshes;
        any = true;
      }
      continue;
    }
    if (node.skin != skin) continue;
    ++e.skinned_meshes;
    for (const tinygltf::Primitive& prim :
         m.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      const auto pos = prim.attributes.find("POSITION");
      const auto joints = prim.attributes.find("JOINTS_0");
      const auto weights = prim.attributes.find("WEIGHTS_0");
      if (pos == prim.attributes.end() || joints == prim.attributes.end() ||
          weights == prim.attributes.end()) {
        continue;
      }
      std::vector<float> p;
      std::vector<float> w;
      std::vector<std::uint32_t> j;
      std::string err = read_floats(m, pos->second, 3, &p);
      if (err.empty()) err = read_floats(m, weights->second, 4, &w);
      if (err.empty()) err = read_uints(m, joints->second, 4, &j);
      if (err.empty() && (w.size() != p.size() / 3 * 4 || j.size() != w.size())) {
        err = "POSITION, JOINTS_0 and WEIGHTS_0 have different counts";
      }
      if (!err.empty()) {
        *error = "mesh " + std::to_string(node.mesh) + ": " + err;
        return false;
      }
      for (std::size_t v = 0; v < p.size() / 3; ++v) {
        const glm::dvec4 x(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1.0);
        glm::dvec4 world(0.0);
        double total = 0.0;
        for (int k = 0; k < 4; ++k) {
          const std::uint32_t ji = j[4 * v + static_cast<std::size_t>(k)];
          const double wk = w[4 * v + static_cast<std::size_t>(k)];
          if (wk == 0.0) continue;
          if (ji >= joint_world.size()) {
            *error = "mesh " + std::to_string(node.mesh) + ": a vertex names joint " +
                     std::to_string(ji) + " of a " + std::to_string(joint_world.size()) +
                     "-joint skin";
            return false;
          }
          world += wk * (joint_world[ji] * (inverse_bind[ji] * x));
          total += wk;
        }
        if (!(total > 0.0) || !std::isfinite(world.y)) continue;
        const double y = world.y / total;
        e.lo = std::min(e.lo, y);
        e.hi = std::max(e.hi, y);
        any = true;
      }
    }
  }
  *out = e;
  return any;
}

}  // namespace holostep::runtime::gltf
